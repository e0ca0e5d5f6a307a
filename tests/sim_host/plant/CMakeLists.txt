skid_add_test(plant_tests NO_LEAK_DETECTION SOURCES dopri5_integrator_test.cpp robot_plant_integrator_test.cpp robot_plant_analytic_test.cpp reference_path_test.cpp
              LIBS skid_plant skid_scenario LABELS sim_host)
target_compile_definitions(plant_tests PRIVATE SKID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
