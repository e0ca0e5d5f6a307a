# Test images for the ARM MPS2 boards under qemu-system-arm, for the MCU of the toolchain file:
#   cortex-m4 (toolchains/arm-none-eabi-cortex-m4.cmake, -M mps2-an386): the float IOL replay
#     (float_replay_main.cpp) and the fixed-point IOL + DFL replay (fixed_replay_main.cpp);
#   cortex-m3 (toolchains/arm-none-eabi-cortex-m3.cmake, -M mps2-an385, no FPU): the fixed-point replay.
# Start-up code, linker script, semihosting, the no-heap link and the report are the same for both.
include(ExternalProject)

if(NOT SKID_MCU MATCHES "^cortex-m[34]$")
  message(FATAL_ERROR "firmware/boards/mps2: SKID_MCU must be cortex-m4 or cortex-m3 (set by the toolchain file)")
endif()
string(REGEX REPLACE "^cortex-(m[34])$" "\\1" SKID_MCU_TAG ${SKID_MCU})  # m4 | m3: prefix of the tests

# --- Host generator of the replay data: a host build with the build machine's compiler --------------------
# SKID_HOST_TOOLS_BUILD_DIR names a host build tree of this source to build the generator in (the Cortex-M
# presets name build/host, which tools/run-tests has built just before: the generator is then up to date and
# costs nothing); where that tree is not configured, a private nested host build under this build tree.
set(SKID_HOST_TOOLS_BUILD_DIR "" CACHE PATH
    "Host build tree (configured, Ninja) to build skid-replay-recorder in; empty or unconfigured: a nested one")
if(SKID_HOST_TOOLS_BUILD_DIR AND EXISTS ${SKID_HOST_TOOLS_BUILD_DIR}/CMakeCache.txt)
  set(SKID_HOST_TOOLS_DIR ${SKID_HOST_TOOLS_BUILD_DIR})
  set(_skid_host_tools_configure CONFIGURE_COMMAND "")
  message(STATUS "Replay data generator: built in the host tree ${SKID_HOST_TOOLS_DIR}")
else()
  set(SKID_HOST_TOOLS_DIR ${CMAKE_CURRENT_BINARY_DIR}/host_tools)
  set(_skid_host_tools_configure
      CMAKE_ARGS -DCMAKE_BUILD_TYPE=Release -DSKID_BUILD_TESTS=OFF -DSKID_BUILD_BENCH=OFF CMAKE_GENERATOR Ninja)
endif()
set(SKID_REPLAY_RECORDER ${SKID_HOST_TOOLS_DIR}/sim_host/apps/skid-replay-recorder)
ExternalProject_Add(skid_mps2_host_tools
  SOURCE_DIR ${PROJECT_SOURCE_DIR}
  BINARY_DIR ${SKID_HOST_TOOLS_DIR}
  ${_skid_host_tools_configure}
  BUILD_COMMAND ${CMAKE_COMMAND} --build ${SKID_HOST_TOOLS_DIR} --target skid-replay-recorder
  BUILD_BYPRODUCTS ${SKID_REPLAY_RECORDER}
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON)  # the host build decides itself whether the generator is out of date

set(SKID_REPLAY_SAMPLES 340 CACHE STRING "Samples of the paper-poly run replayed by the MPS2 images (divides its 170000 substeps)")
set(SKID_REPLAY_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/poly_replay_data.hpp)
set(SKID_FIXED_REPLAY_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/fixed_replay_data.hpp)
add_custom_command(
  OUTPUT ${SKID_REPLAY_HEADER} ${SKID_FIXED_REPLAY_HEADER}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND ${SKID_REPLAY_RECORDER} ${PROJECT_SOURCE_DIR}/scenarios/paper-poly.yaml ${SKID_REPLAY_HEADER}
          ${SKID_REPLAY_SAMPLES} ${SKID_FIXED_REPLAY_HEADER}
  DEPENDS ${SKID_REPLAY_RECORDER} skid_mps2_host_tools
  COMMENT "Recording the paper-poly run (float and fixed-point replay data)"
  VERBATIM)
add_custom_target(skid_mps2_replay_data DEPENDS ${SKID_REPLAY_HEADER} ${SKID_FIXED_REPLAY_HEADER})

# --- Link settings of every image: start-up code, linker script, no heap ----------------------------------
set(SKID_MPS2_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld)
# Every allocation entry point is wrapped to an undefined __wrap_<name>: a reference to any of them, from
# our code or from a library member it pulls in, fails the link with "undefined reference to `__wrap_...'".
# (32-bit size_t: operator new is _Znwj.) There is also no _sbrk and no heap region.
set(SKID_FORBIDDEN_HEAP_SYMBOLS
  malloc calloc realloc free memalign aligned_alloc posix_memalign valloc
  _malloc_r _calloc_r _realloc_r _free_r _memalign_r _sbrk _sbrk_r
  _Znwj _Znaj _ZnwjRKSt9nothrow_t _ZnajRKSt9nothrow_t
  _ZnwjSt11align_val_t _ZnajSt11align_val_t _ZnwjSt11align_val_tRKSt9nothrow_t _ZnajSt11align_val_tRKSt9nothrow_t)
list(TRANSFORM SKID_FORBIDDEN_HEAP_SYMBOLS PREPEND "LINKER:--wrap=" OUTPUT_VARIABLE _skid_wrap_options)

add_library(skid_mps2_startup OBJECT startup.cpp)
target_include_directories(skid_mps2_startup PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skid_mps2_startup PRIVATE skid_warnings skid_firmware_flags)

add_library(skid_mps2_image_options INTERFACE)
target_link_options(skid_mps2_image_options INTERFACE
  -nostartfiles -T${SKID_MPS2_LINKER_SCRIPT} ${_skid_wrap_options} LINKER:--fatal-warnings)

function(skid_mps2_image name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:skid_mps2_startup>)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${SKID_MPS2_LINKER_SCRIPT})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE skid_mps2_image_options skid_warnings skid_firmware_flags)
  target_link_options(${name} PRIVATE LINKER:-Map=$<TARGET_FILE_DIR:${name}>/${name}.map)
endfunction()

find_program(SKID_QEMU_SYSTEM_ARM qemu-system-arm REQUIRED)
# -icount shift=0: deterministic virtual clock, 1 ns per instruction (instruction_counter.hpp).
set(SKID_MPS2_QEMU_COMMAND ${SKID_QEMU_SYSTEM_ARM} -M ${SKID_QEMU_MACHINE} -cpu ${SKID_MCU} -nographic -monitor none
    -semihosting-config enable=on,target=native -icount shift=0 -kernel)

# skid_mps2_replay(IMAGE SOURCE TEST): an image replaying the recorded data, and its qemu test.
function(skid_mps2_replay image source test)
  skid_mps2_image(${image} ${source})
  target_include_directories(${image} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
  target_link_libraries(${image} PRIVATE skid_core)
  add_dependencies(${image} skid_mps2_replay_data)
  target_sources(${image} PRIVATE ${SKID_REPLAY_HEADER} ${SKID_FIXED_REPLAY_HEADER})
  add_test(NAME ${test} COMMAND ${SKID_MPS2_QEMU_COMMAND} $<TARGET_FILE:${image}>)
  set_tests_properties(${test} PROPERTIES TIMEOUT 300 LABELS "${SKID_MCU};qemu"
    PASS_REGULAR_EXPRESSION "RESULT: PASS" FAIL_REGULAR_EXPRESSION "RESULT: FAIL;FAULT;ASSERT")
endfunction()

# --- The replay images and their tests ----------------------------------------------------------------------
# Fixed point, bit-identical to the host, on every MCU; the float replay where there is an FPU.
skid_mps2_replay(skid-${SKID_MCU_TAG}-replay-fixed fixed_replay_main.cpp ${SKID_MCU_TAG}_replay_fixed_bit_exact)
set(_skid_report_images $<TARGET_FILE:skid-${SKID_MCU_TAG}-replay-fixed>)
set(_skid_report_roots "skid_mcu_fixed_iol_step@IolController,skid_mcu_fixed_dfl_step@DflController")
set(_skid_report_depends skid-${SKID_MCU_TAG}-replay-fixed)
if(SKID_MCU STREQUAL "cortex-m4")
  skid_mps2_replay(skid-m4-replay float_replay_main.cpp m4_replay_iol_float)
  list(PREPEND _skid_report_images $<TARGET_FILE:skid-m4-replay>)
  list(PREPEND _skid_report_roots "skid_mcu_control_step")
  list(APPEND _skid_report_depends skid-m4-replay)
endif()

# --- No-heap link probes: built by the tests, not by `all` ------------------------------------------------
foreach(_probe MALLOC NEW NONE)
  string(TOLOWER ${_probe} _p)
  skid_mps2_image(${SKID_MCU_TAG}_heap_probe_${_p} heap_probe.cpp)
  target_compile_definitions(${SKID_MCU_TAG}_heap_probe_${_p} PRIVATE SKID_HEAP_PROBE_${_probe})
  set_target_properties(${SKID_MCU_TAG}_heap_probe_${_p} PROPERTIES EXCLUDE_FROM_ALL ON)
  add_test(NAME ${SKID_MCU_TAG}_no_heap_${_p}
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${SKID_MCU_TAG}_heap_probe_${_p})
  set_tests_properties(${SKID_MCU_TAG}_no_heap_${_p} PROPERTIES LABELS "${SKID_MCU};link" RUN_SERIAL ON)
endforeach()
set_tests_properties(${SKID_MCU_TAG}_no_heap_malloc PROPERTIES PASS_REGULAR_EXPRESSION "undefined reference to `__wrap_malloc'")
set_tests_properties(${SKID_MCU_TAG}_no_heap_new PROPERTIES PASS_REGULAR_EXPRESSION "undefined reference to `__wrap__Znwj'")
# Positive control: the same link without heap use succeeds, so the probes fail for the heap alone.
set_tests_properties(${SKID_MCU_TAG}_no_heap_none PROPERTIES FAIL_REGULAR_EXPRESSION "undefined reference")

# --- Sizes, stack and instructions per control step ----------------------------------------------------------
string(JOIN " " _skid_qemu_command_line ${SKID_MPS2_QEMU_COMMAND})
find_program(SKID_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
# The core's layer libraries that have sources (firmware/CMakeLists.txt; skid_core is their interface).
get_property(_skid_layer_entries GLOBAL PROPERTY SKID_CORE_LAYERS)
set(_skid_core_layers)
foreach(_entry ${_skid_layer_entries})
  string(REGEX REPLACE "=.*" "" _layer "${_entry}")
  get_target_property(_type skid_${_layer} TYPE)
  if(_type STREQUAL "STATIC_LIBRARY")
    list(APPEND _skid_core_layers skid_${_layer})
  endif()
endforeach()
set(_skid_report_args)
foreach(_l ${_skid_core_layers})
  list(APPEND _skid_report_args --core $<TARGET_FILE:${_l}>)
endforeach()
list(LENGTH _skid_report_images _n)
math(EXPR _last "${_n} - 1")
foreach(_i RANGE ${_last})
  list(GET _skid_report_images ${_i} _img)
  list(GET _skid_report_roots ${_i} _roots)
  list(APPEND _skid_report_args --image ${_img} --root ${_roots})
endforeach()
add_custom_target(mcu-report
  COMMAND ${SKID_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/mcu-report --mcu ${SKID_MCU}
    --build-dir ${CMAKE_BINARY_DIR} ${_skid_report_args} --qemu ${_skid_qemu_command_line}
  DEPENDS ${_skid_report_depends} ${_skid_core_layers}
  USES_TERMINAL VERBATIM
  COMMENT "${SKID_MCU}: sizes, stack and instructions per control step")
