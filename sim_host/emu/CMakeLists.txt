# Emulated robot on the bus: CiA 402 drives, localization node, plant (skid-plant, skid-sim --mode firmware).
add_library(skid_emu STATIC canopen_slave.cpp drive_emulator.cpp localization_emulator.cpp robot_emulator.cpp fault_injector.cpp)
target_include_directories(skid_emu PUBLIC ${PROJECT_SOURCE_DIR}/sim_host)
target_link_libraries(skid_emu PUBLIC skid_plant skid_scenario skid_core PRIVATE skid_warnings)
