include(${PROJECT_SOURCE_DIR}/cmake/vcan_test.cmake)

# Host-in-the-loop (docs/hil.md). paper-poly is shortened to 3 s to keep CI fast (the governor engages from the
# first cycle: the reference asks for more than the drives give).
# In-process (skid-sim --mode firmware), skid-fw + skid-plant over vcan, and that pair again: all
# control and plant CSVs byte-identical. The variants below compare the in-process run with one vcan run (the
# last argument), the lost frames with two: the repeat over the bus costs a user-mode Linux run per controller,
# and it is this test and that one that sample run-to-run determinism.
skid_add_vcan_test(hil_byte_identity IFACE vcan_hil_id TIMEOUT 600
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_byte_identity.sh $<TARGET_FILE:skid-sim> $<TARGET_FILE:skid-fw>
          $<TARGET_FILE:skid-plant> ${PROJECT_SOURCE_DIR}/scenarios/paper-poly.yaml iol,dfl,backstepping 3
  LABELS hil)
# The same with the adaptive plant integrator (plant.integrator: dopri5): skid-plant uses the same RobotPlant.
file(READ ${PROJECT_SOURCE_DIR}/scenarios/paper-poly.yaml _poly)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/paper-poly-dopri5/paper-poly.yaml "${_poly}plant: {integrator: dopri5}\n")
skid_add_vcan_test(hil_byte_identity_dopri5 IFACE vcan_hil_dp TIMEOUT 600
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_byte_identity.sh $<TARGET_FILE:skid-sim> $<TARGET_FILE:skid-fw>
          $<TARGET_FILE:skid-plant> ${CMAKE_CURRENT_BINARY_DIR}/paper-poly-dopri5/paper-poly.yaml iol,dfl 3 1
  LABELS hil)
# The same with injected faults (faults:, docs/faults.md): duplicated drive feedback drawn from the seed, a flood
# of a foreign identifier, a localization freeze; the emulated robot injects them alike in both paths.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/paper-poly-faults/paper-poly.yaml
     "${_poly}faults: {seed: 5, duplicate: [[0, 3, 385, 0.3], [0, 3, 386, 0.3]], flood: [[0.5, 1.5, 2032, 8]], localization_freeze: [[1.0, 1.1]]}\n")
skid_add_vcan_test(hil_byte_identity_faults IFACE vcan_hil_ft TIMEOUT 600
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_byte_identity.sh $<TARGET_FILE:skid-sim> $<TARGET_FILE:skid-fw>
          $<TARGET_FILE:skid-plant> ${CMAKE_CURRENT_BINARY_DIR}/paper-poly-faults/paper-poly.yaml iol 3 1
  LABELS hil)
# The same with frames withheld or invalid (drop, delay, silence, localization NaN: the lock-step period-complete
# frame ends those periods) and reordered: every draw and every period end the same in both paths.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/paper-poly-lost-frames/paper-poly.yaml
     "${_poly}faults: {seed: 3, drop: [[1.0, 1.0, 385, 1]], delay: [[1.5, 1.52, 386, 2]], reorder: [[0, 3, 400, 0.5]], silence: [[2.0, 2.0, 3]], localization_nan: [[2.5, 2.502]]}\n")
skid_add_vcan_test(hil_byte_identity_lost_frames IFACE vcan_hil_lf TIMEOUT 600
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_byte_identity.sh $<TARGET_FILE:skid-sim> $<TARGET_FILE:skid-fw>
          $<TARGET_FILE:skid-plant> ${CMAKE_CURRENT_BINARY_DIR}/paper-poly-lost-frames/paper-poly.yaml iol 3 2
  LABELS hil)
# The same with the IOL adapting its friction estimates (controllers.iol.gamma_*, docs/iol-adaptation.md): the
# controller state (fr_hat, mu_hat) is integrated alike in both paths, and skid-fw reads the gains from the robot
# configuration at full precision.
string(REPLACE "kinematics: paper}" "kinematics: paper, gamma_fr: 1.2345678901234e-06, gamma_mu: 3.3e-06}"
       _poly_adaptive "${_poly}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/paper-poly-adaptive/paper-poly.yaml "${_poly_adaptive}")
skid_add_vcan_test(hil_byte_identity_adaptive_iol IFACE vcan_hil_ad TIMEOUT 600
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_byte_identity.sh $<TARGET_FILE:skid-sim> $<TARGET_FILE:skid-fw>
          $<TARGET_FILE:skid-plant> ${CMAKE_CURRENT_BINARY_DIR}/paper-poly-adaptive/paper-poly.yaml iol 3 1
  LABELS hil)
# Real-time mode over vcan completes and prints its statistics (no timing thresholds).
skid_add_vcan_test(hil_realtime_completes IFACE vcan_hil_rt TIMEOUT 300
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_realtime.sh $<TARGET_FILE:skid-sim> $<TARGET_FILE:skid-fw> $<TARGET_FILE:skid-plant>
          ${PROJECT_SOURCE_DIR}/scenarios/paper-poly.yaml iol 3 100
  LABELS hil)

# The reference tables of the configuration docs are generated from the parameter tables: the committed docs must
# match (regenerate: skid-sim config-doc --write docs/scenario-format.md docs/robot-config.md), and the check fails
# on a changed table. A target name as COMMAND runs under the cross-compiling emulator; the script is given it.
add_test(NAME config_docs_match_the_tables
         COMMAND skid-sim config-doc --check ${PROJECT_SOURCE_DIR}/docs/scenario-format.md
                 ${PROJECT_SOURCE_DIR}/docs/robot-config.md)
add_test(NAME config_doc_check_detects_a_stale_doc
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/config_doc_test.sh ${PROJECT_SOURCE_DIR}/docs/robot-config.md
                 ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:skid-sim>)
set_tests_properties(config_docs_match_the_tables config_doc_check_detects_a_stale_doc PROPERTIES LABELS "docs")

# The scripts below start the host programs themselves (GNU parallel, several programs), so they do not run under
# the aarch64 preset's qemu-user (label no-qemu-user); the programs' code is covered there by the unit tests.
# A sweep sharded with GNU parallel and merged equals the single-process sweep (docs/sweeps.md).
add_test(NAME sweep_shards_merge_to_the_single_process_report
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_shards.sh $<TARGET_FILE:skid-sim> ${PROJECT_SOURCE_DIR}/scenarios/paper-poly.yaml)
set_tests_properties(sweep_shards_merge_to_the_single_process_report PROPERTIES LABELS "sim_host;no-qemu-user")
# tools/compare-sweeps (docs/robustness.md): hand-worked figures, a sweep against its own report, other draws refused.
add_test(NAME compare_sweeps_pairs_the_runs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compare_sweeps.sh ${PROJECT_SOURCE_DIR}/tools/compare-sweeps
                 $<TARGET_FILE:skid-sim> ${PROJECT_SOURCE_DIR}/scenarios/paper-poly.yaml)
set_tests_properties(compare_sweeps_pairs_the_runs PROPERTIES LABELS "sim_host;no-qemu-user" PASS_REGULAR_EXPRESSION "PASS")
# Command-line numbers of the three programs: exit 2 naming the option.
add_test(NAME cli_numbers_are_checked
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_numbers.sh $<TARGET_FILE:skid-sim> $<TARGET_FILE:skid-fw>
                 $<TARGET_FILE:skid-plant> ${PROJECT_SOURCE_DIR}/scenarios/paper-poly.yaml)
set_tests_properties(cli_numbers_are_checked PROPERTIES LABELS "apps;no-qemu-user" PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL")
# The drives end safe whatever happens to skid-fw: killed (SIGKILL) mid-run, they stop on their own on the
# master's missing heartbeat (0x1016 / 0x6007, configured at start-up); on SIGTERM skid-fw makes a controlled
# stop and leaves a complete CSV (docs/faults.md, docs/hil.md).
skid_add_vcan_test(hil_kill_stops_the_drives IFACE vcan_hil_kill TIMEOUT 300
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_loss_of_master.sh $<TARGET_FILE:skid-sim> $<TARGET_FILE:skid-fw>
          $<TARGET_FILE:skid-plant> ${PROJECT_SOURCE_DIR}/scenarios/paper-poly.yaml 100 5000
  LABELS hil)
# Real time under user-mode Linux: alone, so that the other tests' load does not stall it past its bounds.
set_tests_properties(hil_kill_stops_the_drives PROPERTIES RUN_SERIAL TRUE)
skid_add_vcan_test(hil_sigterm_controlled_stop IFACE vcan_hil_term TIMEOUT 300
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hil_sigterm.sh $<TARGET_FILE:skid-sim> $<TARGET_FILE:skid-fw>
          $<TARGET_FILE:skid-plant> ${PROJECT_SOURCE_DIR}/scenarios/paper-poly.yaml
  LABELS hil)
# A tuned gains file is accepted by skid-sim run --gains and reproduces the reported RMS (docs/tuning.md).
if(TARGET skid_tune)
  add_test(NAME tune_gains_file_reproduces_the_reported_rms
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tune_gains_file.sh $<TARGET_FILE:skid-sim> ${PROJECT_SOURCE_DIR}/scenarios/atrv2-poly.yaml)
  set_tests_properties(tune_gains_file_reproduces_the_reported_rms PROPERTIES LABELS "sim_host;no-qemu-user"
                       PASS_REGULAR_EXPRESSION "PASS")
endif()
