// Start-up code of the MPS2 test images (Cortex-M4F on AN386, Cortex-M3 on AN385): vector table, reset handler, fault handlers and the few
// C/C++ run-time hooks a freestanding image needs. Linked with -nostartfiles (no crt0): the reset
// handler below is the entry point.
#include <cstddef>
#include <cstdint>
#include <new>

#include "semihosting.hpp"
#include "text_line.hpp"

extern "C" {
// Linker-script symbols (mps2.ld).
extern std::uint32_t __stack_top__;
extern std::uint32_t __data_start__, __data_end__, __data_load__;
extern std::uint32_t __bss_start__, __bss_end__;
using InitFunction = void (*)();
extern InitFunction __preinit_array_start[], __preinit_array_end[];
extern InitFunction __init_array_start[], __init_array_end[];

int image_main() asm("main");  // main() itself may not be called in ISO C++
[[noreturn]] void Reset_Handler();
[[noreturn]] void Fault_Handler();
}

namespace {

volatile std::uint32_t& reg(std::uintptr_t address) { return *reinterpret_cast<volatile std::uint32_t*>(address); }

#if defined(__ARM_FP)
constexpr std::uintptr_t kScbCpacr = 0xE000ED88;  // Coprocessor Access Control Register (ARMv7-M ARM, B3.2.20)
constexpr std::uint32_t kCp10Cp11Full = 0xFu << 20;  // CP10, CP11 (the FPU): full access
#endif
constexpr std::uintptr_t kScbCfsr = 0xE000ED28;   // Configurable Fault Status Register
constexpr std::uintptr_t kScbIcsr = 0xE000ED04;   // Interrupt Control and State Register (VECTACTIVE in 8:0)

union VectorEntry {
  void (*handler)();
  const void* stack_top;
};

}  // namespace

// ARMv7-M vector table: initial main stack pointer, reset, then the system exceptions (NMI .. SysTick).
// The image enables no interrupt, so every other entry is the fault reporter.
extern "C" __attribute__((section(".vectors"), used)) const VectorEntry g_vector_table[16] = {
    {.stack_top = &__stack_top__},
    {.handler = Reset_Handler},
    {.handler = Fault_Handler},  // NMI
    {.handler = Fault_Handler},  // HardFault
    {.handler = Fault_Handler},  // MemManage
    {.handler = Fault_Handler},  // BusFault
    {.handler = Fault_Handler},  // UsageFault
    {.handler = nullptr},
    {.handler = nullptr},
    {.handler = nullptr},
    {.handler = nullptr},
    {.handler = Fault_Handler},  // SVCall
    {.handler = Fault_Handler},  // DebugMonitor
    {.handler = nullptr},
    {.handler = Fault_Handler},  // PendSV
    {.handler = Fault_Handler},  // SysTick (polled, never enabled as an interrupt)
};

extern "C" [[noreturn]] void Reset_Handler() {
#if defined(__ARM_FP)
  // The FPU first: with -mfloat-abi=hard any later code may use it. (A Cortex-M3 has none.)
  reg(kScbCpacr) = reg(kScbCpacr) | kCp10Cp11Full;
  asm volatile("dsb\n\tisb" ::: "memory");
#endif

  // .data from its load address in flash, .bss zeroed (volatile: no call to memcpy/memset before init).
  const volatile std::uint32_t* src = &__data_load__;
  for (volatile std::uint32_t* dst = &__data_start__; dst < &__data_end__;) *dst++ = *src++;
  for (volatile std::uint32_t* dst = &__bss_start__; dst < &__bss_end__;) *dst++ = 0u;

  // Static constructors.
  for (InitFunction* f = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
  for (InitFunction* f = __init_array_start; f < __init_array_end; ++f) (*f)();

  skid::board::semihosting::exit(image_main());
}

extern "C" [[noreturn]] void Fault_Handler() {
  skid::board::TextLine line;
  line << "FAULT: exception " << static_cast<std::uint32_t>(reg(kScbIcsr) & 0x1FFu) << ", CFSR 0x";
  const std::uint32_t cfsr = reg(kScbCfsr);
  char hex[9];
  for (int i = 0; i < 8; ++i) hex[i] = "0123456789abcdef"[(cfsr >> (28 - 4 * i)) & 0xFu];
  hex[8] = '\0';
  line << hex;
  line.flush();
  skid::board::semihosting::exit(3);
}

// Run-time hooks. None of them allocates.
extern "C" {
void* __dso_handle = nullptr;

// Static destructors are never run (the image ends through semihosting); -fno-use-cxa-atexit keeps
// the compiler from registering them, this covers library code that would.
int __cxa_atexit(void (*)(void*), void*, void*) { return 0; }

[[noreturn]] void __cxa_pure_virtual() {
  skid::board::semihosting::write0("FAULT: pure virtual call\n");
  skid::board::semihosting::exit(4);
}

// newlib's assert() handler would format with fiprintf (which allocates); report and stop instead.
[[noreturn]] void __assert_func(const char* file, int line_no, const char* /*func*/, const char* expr) {
  skid::board::TextLine line;
  line << "ASSERT: " << file << ":" << line_no << ": " << expr;
  line.flush();
  skid::board::semihosting::exit(5);
}

[[noreturn]] void abort() {
  skid::board::semihosting::write0("FAULT: abort\n");
  skid::board::semihosting::exit(6);
}
}

// The deleting destructors of polymorphic classes reference operator delete even where no object is
// ever allocated. Nothing can be allocated in this image (operator new does not link), so a delete
// is unreachable; it stops the image should it ever run.
void operator delete(void*) noexcept { skid::board::semihosting::exit(7); }
void operator delete(void*, std::size_t) noexcept { skid::board::semihosting::exit(7); }
void operator delete(void*, std::align_val_t) noexcept { skid::board::semihosting::exit(7); }
void operator delete(void*, std::size_t, std::align_val_t) noexcept { skid::board::semihosting::exit(7); }
