# The Linux board: skid-fw (the control node on SocketCAN) and what it links beside the core and the Linux
# HAL: the robot file loader (yaml-cpp) and the control CSV log. The simulator (sim_host) reuses both libraries
# (its scenarios embed the robot file's keys, its in-process runs write the same control log); skid-fw links
# nothing of sim_host (tests/firmware/boards/linux/skid_fw_symbols.sh checks its symbols).
if(SKID_BUILD_HOST)
  add_library(skid_config_file STATIC
    config_file/param_text.cpp
    config_file/yaml_params.cpp
    config_file/robot_file.cpp)
  target_include_directories(skid_config_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(skid_config_file PUBLIC skid_core yaml-cpp PRIVATE skid_warnings)

  add_library(skid_csv_log STATIC csv/csv_file.cpp csv/control_log.cpp)
  target_include_directories(skid_csv_log PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(skid_csv_log PUBLIC skid_core PRIVATE skid_warnings)

  # Command-line options of skid-fw, skid-sim and skid-plant: numbers parsed whole and range-checked.
  add_library(skid_cli_options STATIC cli/cli_options.cpp)
  target_include_directories(skid_cli_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(skid_cli_options PUBLIC skid_core PRIVATE skid_warnings)

  # The text of the supervisor's fault records (the core has the numbers only).
  add_library(skid_fault_text STATIC fault/fault_text.cpp)
  target_include_directories(skid_fault_text PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(skid_fault_text PUBLIC skid_core PRIVATE skid_warnings)

  add_executable(skid-fw skid_fw_main.cpp)
  target_link_libraries(skid-fw PRIVATE skid_cli_options skid_config_file skid_csv_log skid_fault_text skid_hal_linux
                        skid_hal_lockstep skid_warnings)
  skid_link_time_optimized(skid-fw)
endif()
