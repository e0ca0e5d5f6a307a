/* Linker script of the test images for the ARM MPS2 board with the AN386 (Cortex-M4F) or AN385 (Cortex-M3)
 * FPGA image, as emulated by qemu-system-arm -M mps2-an386 / mps2-an385. Both share the memory map
 * (AN385, AN386 application notes):
 *   0x00000000 ZBT SSRAM1, 4 MiB: vector table and code (plays the role of flash; the CPU fetches the
 *              initial SP and the reset vector from address 0)
 *   0x20000000 ZBT SSRAM2/3, 4 MiB: data, bss, stack
 * No heap: there is no heap region and no `end`/_sbrk, and the link wraps every allocation entry point
 * to an undefined symbol (CMakeLists.txt), so anything that pulls in malloc or operator new fails to link.
 */
ENTRY(Reset_Handler)

MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

/* Main stack size; the control step needs far less (tools/mcu-report). */
__stack_size__ = DEFINED(__stack_size__) ? __stack_size__ : 16K;

SECTIONS
{
  .vectors : ALIGN(4)
  {
    KEEP(*(.vectors))
  } > FLASH

  .text : ALIGN(4)
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    KEEP(*(.init))
    KEEP(*(.fini))
  } > FLASH

  /* Unwind index of libgcc/libm objects (the image itself is built without exceptions). */
  .ARM.exidx : ALIGN(4)
  {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > FLASH

  .preinit_array : ALIGN(4)
  {
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
  } > FLASH

  .init_array : ALIGN(4)
  {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  .data : ALIGN(8)
  {
    __data_start__ = .;
    *(.data .data.*)
    . = ALIGN(8);
    __data_end__ = .;
  } > RAM AT > FLASH
  __data_load__ = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(8)
  {
    __bss_start__ = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(8);
    __bss_end__ = .;
  } > RAM

  .stack (NOLOAD) : ALIGN(8)
  {
    __stack_limit__ = .;
    . += __stack_size__;
    . = ALIGN(8);
    __stack_top__ = .;
  } > RAM

  /DISCARD/ : { *(.ARM.attributes.discard) }
}
