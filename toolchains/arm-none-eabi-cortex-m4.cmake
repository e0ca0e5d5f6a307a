# Bare-metal build of the portable core for a Cortex-M4F microcontroller (single-precision FPU); test image
# for qemu-system-arm -M mps2-an386 (firmware/boards/mps2).
set(SKID_MCU cortex-m4)
set(SKID_MCU_FLAGS "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(SKID_QEMU_MACHINE mps2-an386)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
set(SKID_TARGET_CORTEX_M4 ON)
