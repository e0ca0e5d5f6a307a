if(NOT SKID_HOST_ONLY_TESTS)
  return()
endif()

# Closed-loop runs of whole scenarios: host only (under qemu-user they took 335 s); the aarch64 preset runs the
# unit tests of the same code.
skid_add_test(sim_tests NO_LEAK_DETECTION SOURCES iol_closed_loop_test.cpp plant_integrator_closed_loop_test.cpp run_test.cpp scalar_selection_test.cpp LIBS skid_apps_common LABELS sim no-qemu-user)
target_compile_definitions(sim_tests PRIVATE SKID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Every accepted value of every numeric key runs (completes or stops with a reason), no NaN outside the
# documented columns.
# The two closed-loop sweeps below (thousands of simulated runs) are host tests: under the aarch64 preset's
# qemu-user they would take most of CI's time (label no-qemu-user); their code runs there in the unit tests.
# One CTest entry per scenario (the longest test under ASan otherwise). Under the sanitizers the circles at w = 2
# and 3 rad/s are left out: they have w = 1's keys with the same intervals, so their bounds are w = 1's and they
# run the same code (only the drawn interior values and w differ), at about a minute each there; the host
# preset runs all three.
set(_bounds_parts BoundedOnBothSides paper_circle_w1 paper_circle_w2 paper_circle_w3 paper_poly paper_sine example_yard_loop)
if(SKID_SANITIZE)
  list(REMOVE_ITEM _bounds_parts paper_circle_w2 paper_circle_w3)
endif()
skid_add_test(parameter_bounds_tests NO_LEAK_DETECTION SOURCES parameter_bounds_test.cpp LIBS skid_sim skid_config_file LABELS sim no-qemu-user
  PARTS ${_bounds_parts})
target_compile_definitions(parameter_bounds_tests PRIVATE SKID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

skid_add_test(envelope_acceptance_tests NO_LEAK_DETECTION SOURCES envelope_acceptance_test.cpp LIBS skid_apps_common LABELS sim_host acceptance no-qemu-user)
target_compile_definitions(envelope_acceptance_tests PRIVATE SKID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
