add_library(skid_sweep STATIC sweep.cpp sweep_report.cpp)
target_include_directories(skid_sweep PUBLIC ${PROJECT_SOURCE_DIR}/sim_host)
target_link_libraries(skid_sweep PUBLIC skid_sim PRIVATE skid_warnings)
