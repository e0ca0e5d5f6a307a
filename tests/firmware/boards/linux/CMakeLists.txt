# The Linux board's robot file loader (yaml-cpp).
skid_add_test(robot_file_tests NO_LEAK_DETECTION SOURCES robot_file_test.cpp LIBS skid_config_file LABELS firmware board)
target_compile_definitions(robot_file_tests PRIVATE SKID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# skid-fw links nothing of the simulator (sim_host): no skid::sim:: or skid::emu:: symbol. The check is run on
# skid-plant too, where the simulator is built, which must fail it: the check can fail.
add_test(NAME skid_fw_links_no_simulator
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/skid_fw_symbols.sh ${CMAKE_NM} $<TARGET_FILE:skid-fw>)
set_tests_properties(skid_fw_links_no_simulator PROPERTIES LABELS "firmware;board")
if(TARGET skid-plant)
  add_test(NAME skid_fw_symbol_check_rejects_skid_plant
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/skid_fw_symbols.sh ${CMAKE_NM} $<TARGET_FILE:skid-plant>)
  set_tests_properties(skid_fw_symbol_check_rejects_skid_plant PROPERTIES LABELS "firmware;board" WILL_FAIL TRUE)
endif()

# Command-line numbers (skid-fw, skid-sim, skid-plant share the helper).
skid_add_test(cli_options_tests SOURCES cli_options_test.cpp LIBS skid_cli_options LABELS firmware board)
