# Tuning runs whole simulations: host only (label no-qemu-user), and only where NLopt was found.
if(TARGET skid_tune)
  skid_add_test(tune_tests NO_LEAK_DETECTION SOURCES tune_test.cpp LIBS skid_tune skid_scenario LABELS sim_host no-qemu-user)
  target_compile_definitions(tune_tests PRIVATE SKID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
