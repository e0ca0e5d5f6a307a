# Bare-metal build of the portable core for a Cortex-M3 microcontroller (no floating-point unit: float and
# double are software routines, the controllers run in the fixed-point Q31.32); test image for
# qemu-system-arm -M mps2-an385 (firmware/boards/mps2).
set(SKID_MCU cortex-m3)
set(SKID_MCU_FLAGS "-mcpu=cortex-m3 -mthumb -mfloat-abi=soft")
set(SKID_QEMU_MACHINE mps2-an385)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
set(SKID_TARGET_CORTEX_M3 ON)
