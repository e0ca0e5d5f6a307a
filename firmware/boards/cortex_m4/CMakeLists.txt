# Cortex-M4 test image for qemu-system-arm -M mps2-an386: replays a recorded host run through
# IolController<float> (replay_main.cpp). Built only with toolchains/arm-none-eabi-cortex-m4.cmake.
include(ExternalProject)

# --- Host generator of the replay data: nested host build with the build machine's compiler --------------
set(SKID_HOST_TOOLS_DIR ${CMAKE_CURRENT_BINARY_DIR}/host_tools)
set(SKID_REPLAY_RECORDER ${SKID_HOST_TOOLS_DIR}/sim_host/apps/skid-replay-recorder)
ExternalProject_Add(skid_m4_host_tools
  SOURCE_DIR ${PROJECT_SOURCE_DIR}
  BINARY_DIR ${SKID_HOST_TOOLS_DIR}
  CMAKE_ARGS -DCMAKE_BUILD_TYPE=Release -DSKID_BUILD_TESTS=OFF -DSKID_BUILD_BENCH=OFF
  CMAKE_GENERATOR Ninja
  BUILD_COMMAND ${CMAKE_COMMAND} --build ${SKID_HOST_TOOLS_DIR} --target skid-replay-recorder
  BUILD_BYPRODUCTS ${SKID_REPLAY_RECORDER}
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON)  # the nested build decides itself whether the generator is out of date

set(SKID_REPLAY_SAMPLES 340 CACHE STRING "Samples of the paper-poly run replayed by the Cortex-M4 image (divides its 170000 substeps)")
set(SKID_REPLAY_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/poly_replay_data.hpp)
add_custom_command(
  OUTPUT ${SKID_REPLAY_HEADER}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND ${SKID_REPLAY_RECORDER} ${PROJECT_SOURCE_DIR}/scenarios/paper-poly.yaml ${SKID_REPLAY_HEADER} ${SKID_REPLAY_SAMPLES}
  DEPENDS ${SKID_REPLAY_RECORDER} skid_m4_host_tools
  COMMENT "Recording the paper-poly run for the Cortex-M4 replay"
  VERBATIM)
add_custom_target(skid_m4_replay_data DEPENDS ${SKID_REPLAY_HEADER})

# --- Link settings of every image: start-up code, linker script, no heap ----------------------------------
set(SKID_M4_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)
# Every allocation entry point is wrapped to an undefined __wrap_<name>: a reference to any of them, from
# our code or from a library member it pulls in, fails the link with "undefined reference to `__wrap_...'".
# (32-bit size_t: operator new is _Znwj.) There is also no _sbrk and no heap region.
set(SKID_FORBIDDEN_HEAP_SYMBOLS
  malloc calloc realloc free memalign aligned_alloc posix_memalign valloc
  _malloc_r _calloc_r _realloc_r _free_r _memalign_r _sbrk _sbrk_r
  _Znwj _Znaj _ZnwjRKSt9nothrow_t _ZnajRKSt9nothrow_t
  _ZnwjSt11align_val_t _ZnajSt11align_val_t _ZnwjSt11align_val_tRKSt9nothrow_t _ZnajSt11align_val_tRKSt9nothrow_t)
list(TRANSFORM SKID_FORBIDDEN_HEAP_SYMBOLS PREPEND "LINKER:--wrap=" OUTPUT_VARIABLE _skid_wrap_options)

add_library(skid_m4_startup OBJECT startup.cpp)
target_include_directories(skid_m4_startup PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skid_m4_startup PRIVATE skid_warnings skid_firmware_flags)

add_library(skid_m4_image_options INTERFACE)
target_link_options(skid_m4_image_options INTERFACE
  -nostartfiles -T${SKID_M4_LINKER_SCRIPT} ${_skid_wrap_options} LINKER:--fatal-warnings)

function(skid_m4_image name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:skid_m4_startup>)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${SKID_M4_LINKER_SCRIPT})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE skid_m4_image_options skid_warnings skid_firmware_flags)
  target_link_options(${name} PRIVATE LINKER:-Map=$<TARGET_FILE_DIR:${name}>/${name}.map)
endfunction()

# --- The replay image and its test -------------------------------------------------------------------------
skid_m4_image(skid-m4-replay replay_main.cpp)
target_include_directories(skid-m4-replay PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(skid-m4-replay PRIVATE skid_core)
add_dependencies(skid-m4-replay skid_m4_replay_data)
target_sources(skid-m4-replay PRIVATE ${SKID_REPLAY_HEADER})

find_program(SKID_QEMU_SYSTEM_ARM qemu-system-arm REQUIRED)
# -icount shift=0: deterministic virtual clock, 1 ns per instruction (instruction_counter.hpp).
set(SKID_M4_QEMU_COMMAND ${SKID_QEMU_SYSTEM_ARM} -M mps2-an386 -cpu cortex-m4 -nographic -monitor none
    -semihosting-config enable=on,target=native -icount shift=0 -kernel)
add_test(NAME m4_replay_iol_float COMMAND ${SKID_M4_QEMU_COMMAND} $<TARGET_FILE:skid-m4-replay>)
set_tests_properties(m4_replay_iol_float PROPERTIES TIMEOUT 120 LABELS "cortex-m4;qemu"
  PASS_REGULAR_EXPRESSION "RESULT: PASS" FAIL_REGULAR_EXPRESSION "RESULT: FAIL;FAULT;ASSERT")

# --- No-heap link probes: built by the tests, not by `all` ------------------------------------------------
foreach(_probe MALLOC NEW NONE)
  string(TOLOWER ${_probe} _p)
  skid_m4_image(m4_heap_probe_${_p} heap_probe.cpp)
  target_compile_definitions(m4_heap_probe_${_p} PRIVATE SKID_HEAP_PROBE_${_probe})
  set_target_properties(m4_heap_probe_${_p} PROPERTIES EXCLUDE_FROM_ALL ON)
  add_test(NAME m4_no_heap_${_p}
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target m4_heap_probe_${_p})
  set_tests_properties(m4_no_heap_${_p} PROPERTIES LABELS "cortex-m4;link" RUN_SERIAL ON)
endforeach()
set_tests_properties(m4_no_heap_malloc PROPERTIES PASS_REGULAR_EXPRESSION "undefined reference to `__wrap_malloc'")
set_tests_properties(m4_no_heap_new PROPERTIES PASS_REGULAR_EXPRESSION "undefined reference to `__wrap__Znwj'")
# Positive control: the same link without heap use succeeds, so the probes fail for the heap alone.
set_tests_properties(m4_no_heap_none PROPERTIES FAIL_REGULAR_EXPRESSION "undefined reference")

# --- Sizes, stack and instructions per control step ----------------------------------------------------------
string(JOIN " " _skid_qemu_command_line ${SKID_M4_QEMU_COMMAND})
find_program(SKID_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
# The core is one static library per layer with sources (firmware/CMakeLists.txt); skid_core is their interface.
get_property(_skid_layers GLOBAL PROPERTY SKID_CORE_LAYERS)
set(_skid_core_archives "")
foreach(_entry ${_skid_layers})
  string(REGEX REPLACE "=.*" "" _layer "${_entry}")
  get_target_property(_type skid_${_layer} TYPE)
  if(_type STREQUAL "STATIC_LIBRARY")
    list(APPEND _skid_core_archives $<TARGET_FILE:skid_${_layer}>)
  endif()
endforeach()
add_custom_target(mcu-report
  COMMAND ${SKID_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/mcu-report
    --build-dir ${CMAKE_BINARY_DIR} --image $<TARGET_FILE:skid-m4-replay> --core ${_skid_core_archives}
    --root skid_mcu_control_step --qemu ${_skid_qemu_command_line}
  DEPENDS skid-m4-replay skid_core
  USES_TERMINAL VERBATIM
  COMMENT "Cortex-M4 sizes, stack and instructions per control step")
