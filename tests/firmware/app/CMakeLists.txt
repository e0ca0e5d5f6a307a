skid_add_test(app_tests SOURCES control_node_test.cpp realtime_loop_test.cpp duration_histogram_test.cpp supervisor_test.cpp
  LIBS skid_core LABELS firmware app)
# Not with the sanitizers: they replace malloc themselves.
if(NOT SKID_SANITIZE)
  skid_add_test(app_allocation_free_tests SOURCES control_node_allocation_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp LIBS skid_core LABELS firmware app)
endif()
