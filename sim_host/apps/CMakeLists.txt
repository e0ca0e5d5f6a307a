add_library(skid_apps_common STATIC run_outputs.cpp paper_tables.cpp config_doc.cpp scalar_comparison.cpp
            envelope_warning.cpp)
target_include_directories(skid_apps_common PUBLIC ${PROJECT_SOURCE_DIR}/sim_host)
target_link_libraries(skid_apps_common PUBLIC skid_io skid_sim skid_check PRIVATE skid_warnings)

find_package(Threads REQUIRED)
add_executable(skid-sim skid_sim_main.cpp)
target_compile_definitions(skid-sim PRIVATE SKID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(skid-sim PRIVATE skid_apps_common skid_sweep skid_cli_options Threads::Threads skid_warnings)
if(SKID_HAVE_TUNE)
  target_sources(skid-sim PRIVATE tune_command.cpp)
  target_compile_definitions(skid-sim PRIVATE SKID_HAVE_TUNE)
  target_link_libraries(skid-sim PRIVATE skid_tune)
endif()
skid_link_time_optimized(skid-sim)

# Host generator of the MPS2 images' replay data (firmware/boards/mps2 builds it in a nested host build).
add_executable(skid-replay-recorder replay_recorder.cpp)
target_link_libraries(skid-replay-recorder PRIVATE skid_sim skid_cli_options skid_warnings)

# skid-plant: the emulated robot on a SocketCAN interface (host-in-the-loop against skid-fw).
add_executable(skid-plant skid_plant_main.cpp)
target_link_libraries(skid-plant PRIVATE skid_apps_common skid_cli_options skid_emu skid_hal_linux skid_warnings)
skid_link_time_optimized(skid-plant)
