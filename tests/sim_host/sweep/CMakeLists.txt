skid_add_test(sweep_tests SOURCES sweep_test.cpp sweep_report_test.cpp LIBS skid_sweep skid_scenario LABELS sim_host)
target_compile_definitions(sweep_tests PRIVATE SKID_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SKID_TEST_NO_LEAK_DETECTION)
