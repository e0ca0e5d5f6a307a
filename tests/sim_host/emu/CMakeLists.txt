skid_add_test(emu_tests NO_LEAK_DETECTION SOURCES robot_emulator_test.cpp firmware_run_test.cpp controlled_stop_test.cpp fault_injection_test.cpp LIBS skid_emu skid_sim skid_hal_lockstep LABELS sim_host emu)
target_compile_definitions(emu_tests PRIVATE SKID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
