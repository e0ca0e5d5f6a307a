add_library(skid_io STATIC csv_log.cpp)
target_include_directories(skid_io PUBLIC ${PROJECT_SOURCE_DIR}/sim_host)
target_link_libraries(skid_io PUBLIC skid_sim skid_csv_log PRIVATE skid_warnings)
