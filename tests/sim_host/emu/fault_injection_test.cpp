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

// ---- frames the master awaits that do not come: the lock-step period ends without them -------------------

namespace {

/// The record of cycle k, or null when cycle k never ran.
const app::CycleRecord* cycle_at(const test::ClosedLoop& r, std::uint64_t k) {
  for (const app::CycleRecord& c : r.cycles)
    if (c.k == k) return &c;
  return nullptr;
}

/// The firmware clock at t = 0 (the supervisor entered tracking at the run's first SYNC: lock-step time stands
/// still while the node handles a period).
std::uint64_t t0_us(const test::ClosedLoop& r) {
  for (const app::SupervisorEvent& e : r.events)
    if (e.kind == app::SupervisorEvent::Kind::kTransition && e.to == app::SupervisorState::kTracking) return e.time_us;
  return 0;
}

/// No stopping fault was latched (warnings may be).
bool no_stopping_fault(const test::ClosedLoop& r) { return r.first_fault.code == FaultCode::kNone; }

}  // namespace

TEST(FaultInjection, OneDroppedFeedbackFrameIsOneMissingCycleAndTheRunGoesOn) {
  sim::Scenario sc = base_scenario();
  const canopen::RobotBusLayout layout = app::bus_layout(sc.robot);
  sc.faults.drop[0] = {0.999, 1.001, static_cast<double>(layout.drive_tpdo1_cob_id(1)), 1.0};  // cycle 500
  sc.faults.drop_count = 1;
  test::ClosedLoop r;
  r.run(sc);
  CHECK(r.outcome == app::LockstepOutcome::kFinished);
  CHECK(no_stopping_fault(r));
  CHECK_EQUAL(1u, r.injected.dropped);
  CHECK_EQUAL(1u, r.injected.periods_completed);
  CHECK_EQUAL(1u, r.counters.missing_feedback);
  CHECK(cycle_at(r, 499) != nullptr);
  CHECK(cycle_at(r, 500) == nullptr);  // its period ended without the frame: no control cycle, no targets
  CHECK(cycle_at(r, 501) != nullptr);
  CHECK_EQUAL(1000u, r.cycles.size());  // cycles 0..1000 but 500
}

TEST(FaultInjection, FeedbackDroppedForMaxMissingCyclesInARowIsFeedbackMissingAndAQuickStop) {
  sim::Scenario sc = base_scenario();
  const canopen::RobotBusLayout layout = app::bus_layout(sc.robot);
  sc.faults.drop[0] = {0.999, 1.005, static_cast<double>(layout.drive_tpdo1_cob_id(1)), 1.0};  // cycles 500..502
  sc.faults.drop_count = 1;
  test::ClosedLoop r;
  r.run(sc);
  CHECK(r.first_fault.code == FaultCode::kFeedbackMissing);
  CHECK_EQUAL(502u, r.first_fault.cycle);  // the third period without it, at its end (SYNC 503)
  CHECK_EQUAL(3u, r.first_fault.aux);
  CHECK_EQUAL(1u << 1, r.first_fault.detail);  // wheel 2's feedback bit
  CHECK(r.first_fault.reaction == app::Reaction::kQuickStop);
  CHECK_EQUAL(3u, r.injected.dropped);
  CHECK_EQUAL(499u, r.cycles.back().k);
  CHECK_EQUAL(2000u * 503u, r.began_us - t0_us(r));  // the stop began at t_503: zero targets, quick stop
  check_drives_safe(r);
}

TEST(FaultInjection, FeedbackDelayedByTwoCyclesMissesTwoThenArrivesStaleAndByThreeIsFeedbackMissing) {
  sim::Scenario sc = base_scenario();
  const canopen::RobotBusLayout layout = app::bus_layout(sc.robot);
  sc.faults.delay[0] = {0.999, 1.101, static_cast<double>(layout.drive_tpdo1_cob_id(0)), 2.0};  // cycles 500..550
  sc.faults.delay_count = 1;
  test::ClosedLoop two;
  two.run(sc);
  CHECK(two.outcome == app::LockstepOutcome::kFinished);
  CHECK(no_stopping_fault(two));
  CHECK_EQUAL(51u, two.injected.delayed);
  CHECK_EQUAL(2u, two.counters.missing_feedback);  // cycles 500 and 501; from 502 on the frame of k - 2 completes k
  CHECK(cycle_at(two, 500) == nullptr && cycle_at(two, 501) == nullptr);
  CHECK(cycle_at(two, 502) != nullptr && cycle_at(two, 551) != nullptr);
  CHECK_EQUAL(0u, two.injected.delay_overflow);

  sc.faults.delay[0].value = 3.0;
  test::ClosedLoop three;
  three.run(sc);
  CHECK(three.first_fault.code == FaultCode::kFeedbackMissing);
  CHECK_EQUAL(502u, three.first_fault.cycle);
  CHECK_EQUAL(1u << 0, three.first_fault.detail);
  check_drives_safe(three);
}

TEST(FaultInjection, ReorderedFeedbackChangesNothingAndTheSeedDecides) {
  sim::Scenario clean = base_scenario();
  sim::Scenario mixed = clean;
  const canopen::RobotBusLayout layout = app::bus_layout(clean.robot);
  mixed.faults.seed = 7;
  mixed.faults.reorder[0] = {0.0, 2.0, static_cast<double>(layout.localization_tpdo1_cob_id()), 1.0};  // after the twist
  mixed.faults.reorder[1] = {0.0, 2.0, static_cast<double>(layout.drive_tpdo1_cob_id(2)), 0.5};
  mixed.faults.reorder_count = 2;
  test::ClosedLoop a, b, c;
  a.run(clean);
  b.run(mixed);
  c.run(mixed);
  CHECK(b.outcome == app::LockstepOutcome::kFinished);
  CHECK(b.injected.reordered > 1001u + 300u && b.injected.reordered < 1001u + 700u);
  CHECK_EQUAL(b.injected.reordered, c.injected.reordered);
  CHECK_EQUAL(0u, b.injected.periods_completed);  // nothing withheld: the lock-step needs no period end
  CHECK_EQUAL(0u, b.counters.missing_feedback);
  CHECK_EQUAL(a.cycles.size(), b.cycles.size());
  for (std::size_t k = 0; k < a.cycles.size(); ++k)
    for (int w = 0; w < 4; ++w) DOUBLES_EQUAL(a.cycles[k].torque_command.nm[w], b.cycles[k].torque_command.nm[w], 0.0);
}

TEST(FaultInjection, ASilencedDriveIsFeedbackMissingAfterThreeCyclesAndIsNotAwaitedInTheStop) {
  sim::Scenario sc = base_scenario();
  const int node = sc.robot.can.drive_node_ids[2];
  sc.faults.silence[0] = {0.999, 1.5, static_cast<double>(node)};
  sc.faults.silence_count = 1;
  test::ClosedLoop r;
  r.run(sc);
  CHECK(r.first_fault.code == FaultCode::kFeedbackMissing);
  CHECK_EQUAL(502u, r.first_fault.cycle);
  CHECK_EQUAL(1u << 2, r.first_fault.detail);
  CHECK(r.injected.silenced >= 3u);
  CHECK_FALSE((r.latched >> static_cast<unsigned>(FaultCode::kStopUnconfirmed)) & 1u);  // the others confirmed
  CHECK_EQUAL(2000u * 503u, r.began_us - t0_us(r));
  check_drives_safe(r);  // the silent drive still hears the zero targets
}

TEST(FaultInjection, ALocalizationWithoutAFixIsAWarningAndAMissingCycleThreeInARowAreFeedbackMissing) {
  sim::Scenario sc = base_scenario();
  sc.faults.localization_nan[0] = {0.999, 1.001};  // cycle 500
  sc.faults.localization_nan_count = 1;
  test::ClosedLoop one;
  one.run(sc);
  CHECK(one.outcome == app::LockstepOutcome::kFinished);
  CHECK(no_stopping_fault(one));
  CHECK_EQUAL(1u, one.injected.localization_no_fix_cycles);
  CHECK_EQUAL(1u, one.counters.localization_no_fix);
  CHECK_EQUAL(1u, one.counters.missing_feedback);
  CHECK((one.latched >> static_cast<unsigned>(FaultCode::kLocalizationNoFix)) & 1u);
  CHECK(cycle_at(one, 500) == nullptr);
  for (const app::CycleRecord& c : one.cycles) CHECK(std::isfinite(c.measured[model::kX]));  // never used
  bool reported = false;
  for (const app::SupervisorEvent& e : one.events)
    if (e.kind == app::SupervisorEvent::Kind::kFault && e.fault.code == FaultCode::kLocalizationNoFix) {
      CHECK_EQUAL(500u, e.fault.cycle);
      CHECK(e.fault.reaction == app::Reaction::kWarn);
      CHECK_EQUAL(sc.robot.can.localization_node_id, e.fault.node);
      reported = true;
    }
  CHECK(reported);

  sc.faults.localization_nan[0] = {0.999, 1.005};  // cycles 500..502
  test::ClosedLoop three;
  three.run(sc);
  CHECK(three.first_fault.code == FaultCode::kFeedbackMissing);
  CHECK_EQUAL(502u, three.first_fault.cycle);
  CHECK_EQUAL(app::feedback_bit::kLocalizationPose, three.first_fault.detail);
  check_drives_safe(three);
}
