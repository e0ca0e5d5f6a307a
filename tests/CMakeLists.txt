# Unit tests: one CppUTest executable per area, each registered with CTest. Test sources mirror the
# source tree (firmware/model/friction.hpp <-> tests/firmware/model/friction_test.cpp).
# Debian's CppUTest CMake package computes a wrong prefix (/usr/lib/include); its pkg-config file is right.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPPUTEST REQUIRED IMPORTED_TARGET cpputest)

# The tests' main (tests/main.cpp), compiled once per preset for each leak-detection choice and linked into every
# CppUTest executable: skid_test_main with CppUTest's per-test leak detector, skid_test_main_no_leak_detection
# without it (SKID_TEST_NO_LEAK_DETECTION: executables that parse YAML, whose process-lifetime caches it would
# report as leaks).
function(skid_test_cpputest_flags target)
  target_link_libraries(${target} PRIVATE PkgConfig::CPPUTEST skid_warnings)
  if(SKID_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # CppUTest's new/delete overloads clash with clang's ASan runtime, so CppUTest turns its per-test leak
    # detector off under it (with a #warning); LeakSanitizer checks the whole process at exit instead.
    target_compile_definitions(${target} PRIVATE CPPUTEST_MEM_LEAK_DETECTION_DISABLED)
  endif()
endfunction()
add_library(skid_test_main OBJECT ${PROJECT_SOURCE_DIR}/tests/main.cpp)
skid_test_cpputest_flags(skid_test_main)
add_library(skid_test_main_no_leak_detection OBJECT ${PROJECT_SOURCE_DIR}/tests/main.cpp)
skid_test_cpputest_flags(skid_test_main_no_leak_detection)
target_compile_definitions(skid_test_main_no_leak_detection PRIVATE SKID_TEST_NO_LEAK_DETECTION)

# skid_test_executable(NAME SOURCES... [LIBS ...] [NO_LEAK_DETECTION]): a CppUTest executable with the tests'
# main, registered by the caller (skid_add_test below, or a vcan test that CTest runs only inside
# tools/with-vcan).
function(skid_test_executable name)
  cmake_parse_arguments(T "NO_LEAK_DETECTION" "" "SOURCES;LIBS" ${ARGN})
  set(_main skid_test_main)
  if(T_NO_LEAK_DETECTION)
    set(_main skid_test_main_no_leak_detection)
  endif()
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:${_main}>)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${T_LIBS})
  skid_test_cpputest_flags(${name})
endfunction()

# skid_add_test(NAME SOURCES... [LIBS ...] [LABELS ...] [PARTS ...] [NO_LEAK_DETECTION])
# PARTS: one CTest entry NAME.PART per part, running the tests whose name contains PART (CppUTest's -n), so
# that a long executable's tests run side by side; together the parts name every test of the executable (a
# preset may leave a part out, saying why).
function(skid_add_test name)
  cmake_parse_arguments(T "NO_LEAK_DETECTION" "" "SOURCES;LIBS;LABELS;PARTS" ${ARGN})
  set(_no_leak "")
  if(T_NO_LEAK_DETECTION)
    set(_no_leak NO_LEAK_DETECTION)
  endif()
  skid_test_executable(${name} SOURCES ${T_SOURCES} LIBS ${T_LIBS} ${_no_leak})
  set(_entries ${name})
  if(T_PARTS)
    set(_entries "")
    foreach(_part ${T_PARTS})
      add_test(NAME ${name}.${_part} COMMAND ${name} -v -n ${_part})
      list(APPEND _entries ${name}.${_part})
    endforeach()
  else()
    add_test(NAME ${name} COMMAND ${name} -v)
  endif()
  if(T_LABELS)
    set_tests_properties(${_entries} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

# The closed-loop scenario runs and sweeps are host tests (label no-qemu-user): under the aarch64 preset's
# qemu-user they took most of CI's time, so a cross build with an emulator does not build them either.
if(CMAKE_CROSSCOMPILING_EMULATOR)
  set(SKID_HOST_ONLY_TESTS OFF)
else()
  set(SKID_HOST_ONLY_TESTS ON)
endif()

foreach(_dir firmware hal sim_host tools docs)
  if(_dir STREQUAL "sim_host" AND NOT SKID_BUILD_SIM)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()

# The core's layering (tools/check-layers; the build runs it too).
if(SKID_CHECK_LAYERS_COMMAND)
  add_test(NAME core_layering COMMAND ${SKID_CHECK_LAYERS_COMMAND})
  set_tests_properties(core_layering PROPERTIES LABELS "firmware;layering")
  add_test(NAME check_layers_rejects_violations
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_layers_test.sh ${Python3_EXECUTABLE}
                   ${PROJECT_SOURCE_DIR}/tools/check-layers)
  set_tests_properties(check_layers_rejects_violations PROPERTIES LABELS "layering" PASS_REGULAR_EXPRESSION "PASS")
endif()
