# The endurance soak (docs/faults.md): 5 simulated minutes in the default suite (label soak); the simulated hour
# (label soak-long) takes about a minute on this machine, so it is registered only with -DSKID_SOAK_LONG=ON
# (then `ctest -L soak-long`), and tools/run-soak builds and runs it. Host only (like the other closed-loop runs)
# and not with the sanitizers: the allocation counter replaces malloc, as they do.
if(NOT SKID_HOST_ONLY_TESTS OR SKID_SANITIZE)
  return()
endif()
option(SKID_SOAK_LONG "register the simulated hour of the endurance soak as a CTest (label soak-long)" OFF)
skid_test_executable(soak_tests NO_LEAK_DETECTION SOURCES soak_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
                     LIBS skid_emu skid_sim skid_hal_lockstep)
target_compile_definitions(soak_tests PRIVATE SKID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME soak_five_minutes COMMAND soak_tests -v -sg Soak -sn FiveSimulatedMinutes)
set_tests_properties(soak_five_minutes PROPERTIES LABELS "sim_host;soak;no-qemu-user" TIMEOUT 600)
if(SKID_SOAK_LONG)
  add_test(NAME soak_one_hour COMMAND soak_tests -v -sg Soak -sn OneSimulatedHour)
  set_tests_properties(soak_one_hour PROPERTIES LABELS "soak-long;no-qemu-user" TIMEOUT 3600)
endif()
