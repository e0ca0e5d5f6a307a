add_library(skid_sim STATIC run.cpp controller_factory.cpp)
target_include_directories(skid_sim PUBLIC ${PROJECT_SOURCE_DIR}/sim_host)
target_link_libraries(skid_sim PUBLIC skid_scenario skid_plant skid_core skid_emu skid_inmemory_bus skid_hal_lockstep skid_fault_text
                      PRIVATE skid_warnings)
