skid_add_test(check_tests NO_LEAK_DETECTION SOURCES reference_check_test.cpp gain_check_test.cpp LIBS skid_check skid_scenario skid_sim
              LABELS sim_host check)
target_compile_definitions(check_tests PRIVATE SKID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
