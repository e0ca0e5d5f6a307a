cmake_minimum_required(VERSION 3.25)
project(skid_steer_tracking VERSION 0.1.0 LANGUAGES C CXX)

# Options. The bare-metal build (toolchains/arm-none-eabi-cortex-m4.cmake) builds the portable core only.
option(SKID_BUILD_HOST "Build the host side (simulator, scenario parser, Linux HAL, apps)" ON)
# The simulator and its tools (sim_host: plant, emulated robot, scenarios, skid-sim, skid-plant) are host tools;
# the aarch64 preset builds the firmware for the robot's computer without them.
option(SKID_BUILD_SIM "Build the simulator, the emulated robot and their apps (sim_host; needs SKID_BUILD_HOST)" ON)
option(SKID_BUILD_TESTS "Build the CppUTest unit tests" ON)
option(SKID_BUILD_BENCH "Build the benchmarks (Google Benchmark)" ON)
option(SKID_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SKID_BUILD_FUZZ "Build the libFuzzer targets and their CTest entries (clang; the fuzz preset)" OFF)
option(SKID_BUILD_BAREMETAL_IMAGE "Build the Cortex-M4 test image and its qemu tests (arm-none-eabi toolchain only)" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(cmake/warnings.cmake)
include(cmake/lto.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Build-time checks (tools/check-layers) where the build machine has python3.
find_package(Python3 COMPONENTS Interpreter QUIET)

# Tests are registered by tests/ (host, aarch64 under qemu-user) and by firmware/boards/mps2 (the
# bare-metal image under qemu-system-arm), so CTest is enabled in every configuration.
enable_testing()

if(SKID_SANITIZE)
  # -fno-sanitize=vptr: UBSan's vptr check needs RTTI, and the portable core is built without it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

if(SKID_BUILD_FUZZ)
  # libFuzzer (docs/fuzzing.md): every object is instrumented for coverage; the fuzz targets link the
  # fuzzer's main (tests/fuzz). The sanitizers come from SKID_SANITIZE, which the fuzz preset sets.
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SKID_BUILD_FUZZ needs clang (libFuzzer); configure with the fuzz preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(SKID_BUILD_HOST)
  # Configuration files (the Linux board's robot file loader, the simulator's scenarios).
  find_package(yaml-cpp QUIET)
  if(NOT yaml-cpp_FOUND)
    message(FATAL_ERROR
      "yaml-cpp not found for ${CMAKE_SYSTEM_PROCESSOR}. On the host: apt-get install libyaml-cpp-dev. "
      "NOTE for cross builds: libyaml-cpp-dev:amd64 and libyaml-cpp-dev:arm64 cannot be installed together "
      "(the package is not Multi-Arch: same; installing one removes the other). The aarch64 build must take the "
      "arm64 package from a sysroot extracted with dpkg-deb -x (tools/install-cross-deps), not from apt-get install.")
  endif()
endif()

add_subdirectory(hal)       # interface headers always; Linux implementation when SKID_BUILD_HOST
add_subdirectory(firmware)  # portable core (+ board entry points)

if(SKID_BUILD_HOST AND SKID_BUILD_SIM)
  add_subdirectory(sim_host)
endif()

if(SKID_BUILD_TESTS)
  add_subdirectory(tests)
endif()

if(SKID_BUILD_FUZZ AND SKID_BUILD_HOST AND SKID_BUILD_SIM)
  add_subdirectory(tests/fuzz)
endif()

if(SKID_BUILD_BENCH AND SKID_BUILD_HOST AND SKID_BUILD_SIM AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(bench)
endif()
