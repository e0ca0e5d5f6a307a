// Faults injected by the emulated robot (the scenario's faults:, sim_host/emu/fault_injector.hpp) in a closed
// lock-step run: each one gives the supervisor's code at the cycle the detection allows, the reaction, and the
// drives at zero torque at the end. t = 1 s is cycle 500 at 500 Hz.
#include <cmath>
#include <cstdint>

#include "closed_loop_support.hpp"
#include "scenario/scenario_parser.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;
using app::FaultCode;

namespace {

sim::Scenario base_scenario() {
  sim::Scenario sc = sim::load_scenario(SKID_SOURCE_DIR "/scenarios/atrv2-poly.yaml");
  sc.robot.duration_s = 2.0;
  sc.metrics.rms_window_s = {0.0, 2.0};
  sc.metrics.path_window_s = {0.0, 2.0};
  return sc;
}

void check_drives_safe(const test::ClosedLoop& r) {
  CHECK(r.outcome == app::LockstepOutcome::kNodeFailed);
  for (int w = 0; w < 4; ++w) DOUBLES_EQUAL(0.0, r.final_targets_nm[w], 0.0);
}

}  // namespace

TEST_GROUP(FaultInjection){};

TEST(FaultInjection, ADriveFaultIsAnEmcyAndAQuickStopAtItsCycle) {
  sim::Scenario sc = base_scenario();
  sc.faults.drive_fault[0] = {1.0, 2, 0x2310};
  sc.faults.drive_fault_count = 1;
  test::ClosedLoop r;
  r.run(sc);
  CHECK(r.first_fault.code == FaultCode::kEmcy);
  CHECK_EQUAL(sc.robot.can.drive_node_ids[1], r.first_fault.node);
  CHECK_EQUAL(0x2310u, r.first_fault.detail);
  CHECK_EQUAL(500u, r.first_fault.cycle);  // 0 cycles: on reception, before the cycle's feedback completes
  CHECK(r.first_fault.reaction == app::Reaction::kQuickStop);
  CHECK_EQUAL(1u, r.injected.drive_faults);
  CHECK_EQUAL(500u, r.cycles.back().k + 1);  // cycle 500 never ran: its targets never left
  check_drives_safe(r);
}

TEST(FaultInjection, AKilledHeartbeatIsAHeartbeatTimeoutWithinItsBound) {
  sim::Scenario sc = base_scenario();
  sc.faults.heartbeat_kill[0] = {1.0, static_cast<double>(sc.robot.can.drive_node_ids[2])};
  sc.faults.heartbeat_kill_count = 1;
  test::ClosedLoop r;
  r.run(sc);
  CHECK(r.first_fault.code == FaultCode::kHeartbeatTimeout);
  CHECK_EQUAL(sc.robot.can.drive_node_ids[2], r.first_fault.node);
  // The last heartbeat came at most one producer period before t = 1 s; the timeout follows it by
  // heartbeat_timeout_ms, checked once a cycle: worst case ceil(timeout / T) + 1 cycles after the kill.
  const std::uint64_t T_us = 2000, timeout_us = sc.robot.supervisor.heartbeat_timeout_ms * 1000ull;
  const std::uint64_t producer_us = sc.robot.can.heartbeat_producer_ms * 1000ull;
  CHECK(r.first_fault.cycle <= 500 + (timeout_us + T_us - 1) / T_us + 1);
  CHECK(r.first_fault.cycle + producer_us / T_us + 1 >= 500 + timeout_us / T_us);
  CHECK(r.injected.heartbeats_dropped > 0);
  check_drives_safe(r);
}

TEST(FaultInjection, ALocalizationJumpBeyondTheBoundIsATrackingErrorAfterItsDurationThenABrakedStop) {
  sim::Scenario sc = base_scenario();
  sc.robot.supervisor.max_tracking_error_m = 1.0;
  sc.robot.supervisor.max_tracking_error_s = 0.1;  // 50 cycles
  sc.faults.localization_jump[0] = {1.0, 3.0, 0.0};
  sc.faults.localization_jump_count = 1;
  test::ClosedLoop r;
  r.run(sc);
  CHECK(r.first_fault.code == FaultCode::kTrackingErrorExceeded);
  CHECK_EQUAL(549u, r.first_fault.cycle);  // cycles 500..549 beyond the bound: the 50th
  CHECK_EQUAL(50u, r.first_fault.aux);
  CHECK(r.first_fault.reaction == app::Reaction::kControlledStop);
  DOUBLES_EQUAL(3.0, r.cycles[500].measured[model::kX] - r.cycles[499].measured[model::kX], 0.05);
  CHECK(r.counters.braking_cycles > 0);
  CHECK_FALSE(r.decel_timed_out);
  check_drives_safe(r);
}

TEST(FaultInjection, AFrozenLocalizationRepeatsItsStateForTheWindow) {
  sim::Scenario sc = base_scenario();
  sc.faults.localization_freeze[0] = {1.0, 1.2};
  sc.faults.localization_freeze_count = 1;
  test::ClosedLoop r;
  r.run(sc);
  CHECK(r.outcome == app::LockstepOutcome::kFinished);
  CHECK_EQUAL(100u, r.injected.localization_frozen_cycles);  // cycles 501..600
  for (std::size_t k = 501; k <= 600; ++k) {
    DOUBLES_EQUAL(r.cycles[500].measured[model::kX], r.cycles[k].measured[model::kX], 0.0);
    DOUBLES_EQUAL(r.cycles[500].measured[model::kVx], r.cycles[k].measured[model::kVx], 0.0);
  }
  CHECK(r.cycles[601].measured[model::kX] != r.cycles[600].measured[model::kX]);
}

TEST(FaultInjection, DuplicatedFeedbackAndAFloodOfForeignFramesChangeNothingAndAreDeterministic) {
  sim::Scenario clean = base_scenario();
  sim::Scenario noisy = clean;
  noisy.faults.seed = 11;
  const canopen::RobotBusLayout layout = app::bus_layout(clean.robot);
  for (int w = 0; w < 4; ++w) noisy.faults.duplicate[w] = {0.0, 2.0, static_cast<double>(layout.drive_tpdo1_cob_id(w)), 0.3};
  noisy.faults.duplicate_count = 4;
  noisy.faults.flood[0] = {0.5, 1.5, 0x7F0, 16};  // an ID no node consumes
  noisy.faults.flood_count = 1;
  test::ClosedLoop a, b, c;
  a.run(clean);
  b.run(noisy);
  c.run(noisy);
  CHECK(a.outcome == app::LockstepOutcome::kFinished);
  CHECK(b.outcome == app::LockstepOutcome::kFinished);
  CHECK(b.injected.duplicated > 800u && b.injected.duplicated < 1600u);  // p = 0.3 of 4 x 1000 frames
  CHECK_EQUAL(16u * 501u, b.injected.flood_frames);
  CHECK_EQUAL(b.injected.duplicated, c.injected.duplicated);  // the seed decides
  CHECK_EQUAL(a.cycles.size(), b.cycles.size());
  for (std::size_t k = 0; k < a.cycles.size(); ++k)
    for (int w = 0; w < 4; ++w) DOUBLES_EQUAL(a.cycles[k].torque_command.nm[w], b.cycles[k].torque_command.nm[w], 0.0);
}

TEST(FaultInjection, ACorruptedStatuswordIsADriveThatLeftOperationEnabled) {
  sim::Scenario sc = base_scenario();
  const canopen::RobotBusLayout layout = app::bus_layout(sc.robot);
  sc.faults.corrupt[0] = {1.0, 1.0, static_cast<double>(layout.drive_tpdo1_cob_id(0)), 1.0};  // cycle 500 only
  sc.faults.corrupt_count = 1;
  test::ClosedLoop r;
  r.run(sc);
  CHECK(r.first_fault.code == FaultCode::kDriveLeftOperationEnabled);
  CHECK_EQUAL(500u, r.first_fault.cycle);
  CHECK_EQUAL(1u, r.injected.corrupted);
  check_drives_safe(r);
}
