add_library(skid_scenario STATIC scenario.cpp scenario_parser.cpp fault_schedule.cpp gains_file.cpp)
target_include_directories(skid_scenario PUBLIC ${PROJECT_SOURCE_DIR}/sim_host)
target_link_libraries(skid_scenario PUBLIC skid_plant skid_config_file skid_core PRIVATE skid_warnings)
