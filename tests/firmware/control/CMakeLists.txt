foreach(_d dfl backstepping iol)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_d}/CMakeLists.txt)
    add_subdirectory(${_d})
  endif()
endforeach()

skid_add_test(tracking_controller_tests SOURCES tracking_controller_test.cpp LIBS skid_core LABELS firmware control)
skid_add_test(envelope_tests SOURCES wheel_allocation_test.cpp reference_governor_test.cpp saturation_response_test.cpp LIBS skid_core LABELS firmware control)
# GCC 12's aarch64 back end stops with an internal compiler error (vect_transform_reduction) in the vectoriser on
# the brute-force loops of this test; the test is compiled without loop vectorisation there.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR STREQUAL "aarch64")
  set_source_files_properties(wheel_allocation_test.cpp PROPERTIES COMPILE_OPTIONS "-fno-tree-vectorize")
endif()

# Not with the sanitizers: they replace malloc themselves.
if(NOT SKID_SANITIZE)
  skid_add_test(allocation_free_tests SOURCES allocation_free_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp LIBS skid_core)
endif()

skid_add_test(fixed_point_control_tests
  SOURCES scalar_boundary_controller_test.cpp fixed_point_range_test.cpp
  LIBS skid_core)
