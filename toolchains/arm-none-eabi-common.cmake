# Shared part of the bare-metal Cortex-M toolchain files (arm-none-eabi-cortex-m4.cmake, -cortex-m3.cmake):
# Debian's gcc-arm-none-eabi, newlib-nano, libstdc++-arm-none-eabi-newlib. Builds firmware/ and the hal/
# interfaces only, plus the test images of firmware/boards/mps2 (qemu-system-arm, ARM MPS2 boards).
# The including file sets SKID_MCU (cortex-m4 | cortex-m3), SKID_MCU_FLAGS and SKID_QEMU_MACHINE first.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_OBJCOPY arm-none-eabi-objcopy CACHE FILEPATH "")
set(CMAKE_SIZE arm-none-eabi-size CACHE FILEPATH "")
# No OS to run a test executable: check the compilers by building a static library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# -fstack-usage -fcallgraph-info=su: per-function stack frames and call graphs for tools/mcu-report.
set(CMAKE_C_FLAGS_INIT "${SKID_MCU_FLAGS} -ffunction-sections -fdata-sections -fstack-usage -fcallgraph-info=su")
# -fno-threadsafe-statics: no guard-variable locking (single core, no RTOS);
set(CMAKE_CXX_FLAGS_INIT
    "${SKID_MCU_FLAGS} -ffunction-sections -fdata-sections -fstack-usage -fcallgraph-info=su -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_ASM_FLAGS_INIT "${SKID_MCU_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${SKID_MCU_FLAGS} --specs=nano.specs -Wl,--gc-sections")

# Libraries only from the toolchain's prefix; Eigen (header-only, architecture-independent) from /usr.
set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

# Project options for this target (the presets set them too): core only, no host side, no host tests.
set(SKID_BUILD_HOST OFF CACHE BOOL "Build the host side (simulator, scenario parser, Linux HAL, apps)")
set(SKID_BUILD_TESTS OFF CACHE BOOL "Build the CppUTest unit tests")
set(SKID_BUILD_BENCH OFF CACHE BOOL "Build the benchmarks (Google Benchmark)")
