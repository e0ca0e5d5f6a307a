if(NOT SKID_HOST_ONLY_TESTS)
  return()
endif()

# Whole sweeps of simulated runs: host only (under qemu-user more than 10 min); the draws and the report are
# plain code the host runs.
skid_add_test(sweep_tests NO_LEAK_DETECTION SOURCES sweep_test.cpp sweep_report_test.cpp LIBS skid_sweep skid_scenario LABELS sim_host no-qemu-user)
target_compile_definitions(sweep_tests PRIVATE SKID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
