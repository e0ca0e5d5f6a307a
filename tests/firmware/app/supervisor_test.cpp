// The supervisor's state machine and reaction table, and the stop sequence, as pure logic: every transition
// in order, the latch and its reset, the counted signals at their thresholds, escalation, the drives'
// confirmation and the bound.
#include <cstdint>
#include <vector>

#include "app/fault.hpp"
#include "app/stop_sequence.hpp"
#include "app/supervisor.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;
using app::FaultCode;
using app::Reaction;
using app::StopCause;
using app::SupervisorEvent;
using app::SupervisorState;

namespace {

struct EventLog final : app::SupervisorObserver {
  std::vector<SupervisorEvent> e;
  void on_supervisor_event(const SupervisorEvent& ev) override { e.push_back(ev); }
  /// The states entered, in order.
  std::vector<SupervisorState> states() const {
    std::vector<SupervisorState> s;
    for (const SupervisorEvent& ev : e)
      if (ev.kind == SupervisorEvent::Kind::kTransition) s.push_back(ev.to);
    return s;
  }
};

}  // namespace

TEST_GROUP(Supervisor) {
  app::Supervisor sv;
  EventLog log;
  void setup() override {
    sv.configure(3);
    sv.set_observer(&log);
  }
  void to_tracking() {
    CHECK_TRUE(sv.start(10));
    sv.startup_complete(20);
    sv.tracking_started(30);
    CHECK(sv.state() == SupervisorState::kTracking);
  }
};

TEST(Supervisor, ARunWithoutFaultsGoesThroughEveryStateInOrderAndCommandsTorqueOnlyWhileTracking) {
  CHECK_FALSE(sv.may_command_torque());
  CHECK_TRUE(sv.start(10));
  CHECK_FALSE(sv.may_command_torque());
  sv.startup_complete(20);
  CHECK_FALSE(sv.may_command_torque());
  sv.tracking_started(30);
  CHECK_TRUE(sv.may_command_torque());
  sv.begin_stop(StopCause::kEndOfRun, 40);
  CHECK_FALSE(sv.may_command_torque());
  CHECK(sv.stop_reaction() == Reaction::kControlledStop);
  sv.stop_finished(50);
  CHECK(sv.state() == SupervisorState::kStopped);
  const std::vector<SupervisorState> expected = {SupervisorState::kStartup, SupervisorState::kReady,
                                                 SupervisorState::kTracking, SupervisorState::kStopping,
                                                 SupervisorState::kStopped};
  CHECK(log.states() == expected);
  CHECK(log.e[3].cause == StopCause::kEndOfRun);
  CHECK_EQUAL(40u, log.e[3].time_us);
  CHECK_FALSE(sv.faulted());
  CHECK_EQUAL(0u, sv.latched_mask());
  // A finished run may start again without a reset (nothing is latched).
  CHECK_FALSE(sv.start(60));  // not from kStopped ...
  CHECK_TRUE(sv.reset(60));   // ... but after the reset to kIdle
  CHECK_TRUE(sv.start(70));
}

TEST(Supervisor, EveryFaultCodeHasTheReactionOfTheTable) {
  // The rows of docs/faults.md.
  CHECK(app::reaction_of(FaultCode::kEmcy) == Reaction::kQuickStop);
  CHECK(app::reaction_of(FaultCode::kHeartbeatTimeout) == Reaction::kQuickStop);
  CHECK(app::reaction_of(FaultCode::kNodeRebooted) == Reaction::kQuickStop);
  CHECK(app::reaction_of(FaultCode::kNodeStateChanged) == Reaction::kQuickStop);
  CHECK(app::reaction_of(FaultCode::kFeedbackMissing) == Reaction::kQuickStop);
  CHECK(app::reaction_of(FaultCode::kSyncStarved) == Reaction::kQuickStop);
  CHECK(app::reaction_of(FaultCode::kControllerNonFinite) == Reaction::kQuickStop);
  CHECK(app::reaction_of(FaultCode::kBusOff) == Reaction::kDisableVoltage);
  CHECK(app::reaction_of(FaultCode::kStopUnconfirmed) == Reaction::kDisableVoltage);
  CHECK(app::reaction_of(FaultCode::kShortEmcy) == Reaction::kWarn);
  CHECK(app::reaction_of(FaultCode::kErrorPassive) == Reaction::kWarn);
  CHECK(app::reaction_of(FaultCode::kControllerSingular) == Reaction::kWarn);
  CHECK(app::reaction_of(FaultCode::kControllerVelocityFloor) == Reaction::kWarn);
  CHECK(app::reaction_of(FaultCode::kObjectSkipped) == Reaction::kWarn);
  CHECK(app::reaction_of(FaultCode::kTrackingErrorExceeded) == Reaction::kControlledStop);
  CHECK(app::reaction_of(FaultCode::kSaturatedTooLong) == Reaction::kControlledStop);
  // Out of range: the safe side.
  CHECK(app::reaction_of(static_cast<FaultCode>(200)) == Reaction::kQuickStop);
}

TEST(Supervisor, AWarningIsLatchedAndCountedButDoesNotStop) {
  to_tracking();
  CHECK(sv.report(FaultCode::kErrorPassive, 0, 0, 0, 40) == Reaction::kWarn);
  CHECK(sv.report(FaultCode::kErrorPassive, 0, 0, 0, 41) == Reaction::kWarn);
  CHECK(sv.state() == SupervisorState::kTracking);
  CHECK_TRUE(sv.latched(FaultCode::kErrorPassive));
  CHECK_EQUAL(2u, sv.count(FaultCode::kErrorPassive));
  CHECK(sv.first_fault().code == FaultCode::kNone);  // warnings are not faults
}

TEST(Supervisor, AFaultStopsWithItsReactionRecordsNodeDetailCycleAndEndsInFault) {
  to_tracking();
  sv.set_cycle(412);
  CHECK(sv.report(FaultCode::kEmcy, 3, 0x2310, 0x01, 100) == Reaction::kQuickStop);
  CHECK(sv.state() == SupervisorState::kStopping);
  CHECK(sv.stop_reaction() == Reaction::kQuickStop);
  CHECK(sv.stop_cause() == StopCause::kFault);
  const app::FaultRecord& f = sv.first_fault();
  CHECK(f.code == FaultCode::kEmcy);
  CHECK_EQUAL(3, f.node);
  CHECK_EQUAL(0x2310u, f.detail);
  CHECK_EQUAL(0x01u, f.aux);
  CHECK_EQUAL(412u, f.cycle);
  CHECK_TRUE(f.running);
  CHECK_EQUAL(100u, f.time_us);
  // A second fault while stopping is recorded, latched, but the first stays the first.
  sv.report(FaultCode::kHeartbeatTimeout, 1, 0, 0, 110);
  CHECK(sv.first_fault().code == FaultCode::kEmcy);
  CHECK_TRUE(sv.latched(FaultCode::kHeartbeatTimeout));
  sv.stop_finished(120);
  CHECK(sv.state() == SupervisorState::kFault);
}

TEST(Supervisor, ALatchedFaultStaysLatchedUntilTheExplicitReset) {
  to_tracking();
  sv.report(FaultCode::kFeedbackMissing, 0, 0x3F, 3, 100);
  CHECK_FALSE(sv.reset(105));  // not while stopping
  sv.stop_finished(110);
  CHECK(sv.state() == SupervisorState::kFault);
  // Nothing clears it: time, cycles, more reports, a start.
  for (int i = 0; i < 100; ++i) {
    sv.cycle_complete();
    sv.targets_offered(true, 200 + static_cast<std::uint64_t>(i));
    CHECK_FALSE(sv.start(300));
    CHECK(sv.state() == SupervisorState::kFault);
    CHECK_TRUE(sv.latched(FaultCode::kFeedbackMissing));
  }
  const std::size_t before = log.e.size();
  CHECK_TRUE(sv.reset(400));
  CHECK(log.e.at(before).kind == SupervisorEvent::Kind::kReset);
  CHECK(sv.state() == SupervisorState::kIdle);
  CHECK_FALSE(sv.latched(FaultCode::kFeedbackMissing));
  CHECK(sv.first_fault().code == FaultCode::kNone);
  CHECK_EQUAL(1u, sv.count(FaultCode::kFeedbackMissing));  // counts survive the reset
  CHECK_TRUE(sv.start(410));
}

TEST(Supervisor, AFaultDuringAControlledStopEscalatesItAndTheRunEndsInFault) {
  to_tracking();
  sv.begin_stop(StopCause::kRequest, 100);
  CHECK(sv.stop_reaction() == Reaction::kControlledStop);
  sv.report(FaultCode::kBusOff, 0, 0, 0, 110);
  CHECK(sv.stop_reaction() == Reaction::kDisableVoltage);
  CHECK(sv.stop_cause() == StopCause::kFault);
  sv.report(FaultCode::kEmcy, 2, 0x1000, 0, 120);  // less severe: does not lower it
  CHECK(sv.stop_reaction() == Reaction::kDisableVoltage);
  sv.stop_finished(130);
  CHECK(sv.state() == SupervisorState::kFault);
}

TEST(Supervisor, MissingFeedbackBecomesAFaultAtMaxMissingCyclesInARow) {
  to_tracking();
  CHECK(sv.cycle_missing(0x01, 1) == Reaction::kWarn);
  CHECK(sv.cycle_missing(0x01, 2) == Reaction::kWarn);
  sv.cycle_complete();  // the row restarts
  CHECK(sv.cycle_missing(0x01, 3) == Reaction::kWarn);
  CHECK(sv.cycle_missing(0x01, 4) == Reaction::kWarn);
  CHECK(sv.state() == SupervisorState::kTracking);
  CHECK(sv.cycle_missing(0x30, 5) == Reaction::kQuickStop);
  CHECK(sv.first_fault().code == FaultCode::kFeedbackMissing);
  CHECK_EQUAL(0x30u, sv.first_fault().detail);
  CHECK_EQUAL(3u, sv.first_fault().aux);
}

TEST(Supervisor, SyncPeriodsSkippedByAStarvedLoopCountAsCyclesWithoutFeedback) {
  to_tracking();
  CHECK(sv.sync_periods_skipped(2, 10) == Reaction::kWarn);  // 2 < 3
  CHECK(sv.cycle_missing(0x3F, 11) == Reaction::kQuickStop);  // the third in a row
  CHECK(sv.first_fault().code == FaultCode::kFeedbackMissing);
  app::Supervisor s2;
  s2.configure(3);
  CHECK_TRUE(s2.start(0));
  s2.startup_complete(0);
  s2.tracking_started(0);
  CHECK(s2.sync_periods_skipped(500, 10) == Reaction::kQuickStop);  // a flood froze the loop for 500 periods
  CHECK(s2.first_fault().code == FaultCode::kSyncStarved);
  CHECK_EQUAL(500u, s2.first_fault().detail);
}

TEST(Supervisor, RefusedTargetsInARowAreAFault) {
  to_tracking();
  CHECK(sv.targets_offered(false, 1) == Reaction::kWarn);
  CHECK(sv.targets_offered(false, 2) == Reaction::kWarn);
  CHECK(sv.targets_offered(true, 3) == Reaction::kWarn);  // the row restarts
  CHECK(sv.targets_offered(false, 4) == Reaction::kWarn);
  CHECK(sv.targets_offered(false, 5) == Reaction::kWarn);
  CHECK(sv.targets_offered(false, 6) == Reaction::kQuickStop);
  CHECK(sv.first_fault().code == FaultCode::kTargetsRefused);
}

TEST(Supervisor, ControllerOutputNonFiniteIsAFaultTheRegularisationsAreWarnings) {
  to_tracking();
  CHECK(sv.controller_output(control::ControlStatus::kOk, true, 1) == Reaction::kWarn);
  CHECK_EQUAL(0u, sv.latched_mask());
  CHECK(sv.controller_output(control::ControlStatus::kSingularGain, true, 2) == Reaction::kWarn);
  CHECK(sv.controller_output(control::ControlStatus::kVelocityFloor, true, 3) == Reaction::kWarn);
  CHECK(sv.state() == SupervisorState::kTracking);
  CHECK(sv.controller_output(control::ControlStatus::kOk, false, 4) == Reaction::kQuickStop);  // u not finite
  CHECK(sv.first_fault().code == FaultCode::kControllerNonFinite);
  CHECK(sv.state() == SupervisorState::kStopping);
}

TEST(Supervisor, ATrackingErrorBeyondItsBoundForTheConfiguredCyclesIsAControlledStop) {
  app::SupervisionLimits l;
  l.max_tracking_error_m = 0.5;
  l.tracking_error_cycles = 4;
  sv.configure(l);
  to_tracking();
  CHECK(sv.tracking(0.6, 0, 1) == Reaction::kWarn);
  CHECK(sv.tracking(0.6, 0, 2) == Reaction::kWarn);
  CHECK(sv.tracking(0.5, 0, 3) == Reaction::kWarn);  // at the bound: within; the row restarts
  CHECK_EQUAL(0u, sv.tracking_error_in_row());
  for (int i = 0; i < 3; ++i) CHECK(sv.tracking(0.75, 0, 4 + i) == Reaction::kWarn);
  CHECK(sv.state() == SupervisorState::kTracking);
  CHECK(sv.tracking(0.75, 0, 7) == Reaction::kControlledStop);  // the 4th cycle in a row
  CHECK(sv.state() == SupervisorState::kStopping);
  CHECK(sv.stop_reaction() == Reaction::kControlledStop);
  CHECK(sv.first_fault().code == FaultCode::kTrackingErrorExceeded);
  CHECK_EQUAL(750u, sv.first_fault().detail);
  CHECK_EQUAL(4u, sv.first_fault().aux);
  CHECK_EQUAL(1u, sv.count(FaultCode::kTrackingErrorExceeded));
  sv.tracking(0.75, 0, 8);  // reported once per row
  CHECK_EQUAL(1u, sv.count(FaultCode::kTrackingErrorExceeded));
}

TEST(Supervisor, ANonFiniteTrackingErrorCountsAsBeyondTheBound) {
  app::SupervisionLimits l;
  l.tracking_error_cycles = 2;
  sv.configure(l);
  to_tracking();
  const double nan = 0.0 / 0.0;
  CHECK(sv.tracking(nan, 0, 1) == Reaction::kWarn);
  CHECK(sv.tracking(nan, 0, 2) == Reaction::kControlledStop);
  CHECK_EQUAL(0xFFFFFFFFu, sv.first_fault().detail);
}

TEST(Supervisor, SaturationInARowForTheConfiguredCyclesIsAControlledStopAndZeroCyclesIsOff) {
  app::SupervisionLimits l;
  l.saturation_cycles = 3;
  sv.configure(l);
  to_tracking();
  CHECK(sv.tracking(0.0, 0x1, 1) == Reaction::kWarn);
  CHECK(sv.tracking(0.0, 0x4, 2) == Reaction::kWarn);
  CHECK(sv.tracking(0.0, 0x0, 3) == Reaction::kWarn);  // followed: the row restarts
  CHECK(sv.tracking(0.0, 0x1, 4) == Reaction::kWarn);
  CHECK(sv.tracking(0.0, 0x1, 5) == Reaction::kWarn);
  CHECK(sv.tracking(0.0, 0x9, 6) == Reaction::kControlledStop);
  CHECK(sv.first_fault().code == FaultCode::kSaturatedTooLong);
  CHECK_EQUAL(0x9u, sv.first_fault().detail);
  CHECK_EQUAL(3u, sv.first_fault().aux);

  app::Supervisor off;  // the defaults: neither is supervised
  CHECK_TRUE(off.start(0));
  off.startup_complete(1);
  off.tracking_started(2);
  for (int i = 0; i < 100000; ++i) CHECK(off.tracking(1e9, 0xF, 3) == Reaction::kWarn);
  CHECK(off.state() == SupervisorState::kTracking);
}

TEST(Supervisor, AfterTheStopReportsAreRecordedOnly) {
  to_tracking();
  sv.begin_stop(StopCause::kEndOfRun, 1);
  sv.stop_finished(2);
  CHECK(sv.report(FaultCode::kEmcy, 1, 0x1000, 0, 3) == Reaction::kQuickStop);
  CHECK(sv.state() == SupervisorState::kStopped);
  CHECK(sv.first_fault().code == FaultCode::kNone);
  CHECK_TRUE(sv.latched(FaultCode::kEmcy));
}

TEST_GROUP(StopSequence){};

TEST(StopSequence, StatuswordsThatShowNoTorque) {
  CHECK_TRUE(app::drive_stopped(0x0040));    // switch on disabled
  CHECK_TRUE(app::drive_stopped(0x0021));    // ready to switch on
  CHECK_TRUE(app::drive_stopped(0x0023));    // switched on
  CHECK_TRUE(app::drive_stopped(0x0008));    // fault
  CHECK_TRUE(app::drive_stopped(0x0407));    // quick stop active, target reached: the stop has finished
  CHECK_FALSE(app::drive_stopped(0x0007));   // quick stop active, still stopping
  CHECK_FALSE(app::drive_stopped(0x0037));   // operation enabled
  CHECK_FALSE(app::drive_stopped(0x000F));   // fault reaction active
  CHECK_TRUE(app::drive_may_apply_torque(0x0037));
  CHECK_TRUE(app::drive_may_apply_torque(0x0007));
  CHECK_TRUE(app::drive_may_apply_torque(0x000F));
  CHECK_FALSE(app::drive_may_apply_torque(0x0040));
  CHECK_FALSE(app::drive_may_apply_torque(0x0407));
}

TEST(StopSequence, QuickStopCommandsEveryDriveAndEndsWhenTheWatchedOnesConfirm) {
  app::StopSequence s;
  s.begin(Reaction::kQuickStop, 0x0B, 1000, 500000, 100000);  // wheel 3 (bit 2) not watched
  CHECK(s.phase() == app::StopPhase::kWaitDrives);
  CHECK(s.drive_command() == canopen::Cia402Command::kQuickStop);
  CHECK_EQUAL(0x0F, s.take_commands(1000));
  CHECK_EQUAL(0x00, s.take_commands(1000));
  s.on_statusword(0, 0x0040);
  s.on_statusword(1, 0x0007);  // still stopping
  s.on_statusword(3, 0x0407);
  s.update(3000);
  CHECK_TRUE(s.active());
  CHECK_EQUAL(0x02, s.unconfirmed());
  s.on_statusword(1, 0x0040);
  s.update(5000);
  CHECK_TRUE(s.done());
  CHECK_EQUAL(0x00, s.unconfirmed());
  CHECK_EQUAL(5000u, s.ended_us());
}

TEST(StopSequence, TheBoundEndsTheWaitAndNamesTheDrivesThatDidNotConfirm) {
  app::StopSequence s;
  s.begin(Reaction::kQuickStop, 0x0F, 0, 10000, 4000);
  s.take_commands(0);
  s.on_statusword(0, 0x0040);
  s.update(3999);
  CHECK_EQUAL(0x00, s.take_commands(3999));
  s.update(4000);  // retry to the three not confirmed
  CHECK_EQUAL(0x0E, s.take_commands(4000));
  s.update(9999);
  CHECK_TRUE(s.active());
  s.update(10000);
  CHECK_TRUE(s.done());
  CHECK_EQUAL(0x0E, s.unconfirmed());
}

TEST(StopSequence, AControlledStopDeceleratesFirstAndAMoreSevereStopChangesTheCommand) {
  app::StopSequence s;
  s.begin(Reaction::kControlledStop, 0x0F, 0, 10000, 0, 50000);
  // The deceleration: no drive command until standstill.
  CHECK(s.phase() == app::StopPhase::kDecelerate);
  CHECK_EQUAL(0x00, s.take_commands(0));
  s.update(49999);
  CHECK(s.phase() == app::StopPhase::kDecelerate);
  s.standstill_reached(20000);
  CHECK(s.phase() == app::StopPhase::kWaitDrives);
  CHECK_FALSE(s.decel_timed_out());
  CHECK_EQUAL(20000u, s.wait_began_us());
  CHECK(s.drive_command() == canopen::Cia402Command::kQuickStop);
  CHECK_EQUAL(0x0F, s.take_commands(0));
  s.on_statusword(2, 0x0040);
  s.escalate(Reaction::kDisableVoltage, 100);
  CHECK(s.drive_command() == canopen::Cia402Command::kDisableVoltage);
  CHECK_EQUAL(0x0B, s.take_commands(100));  // to the drives still going
  s.escalate(Reaction::kQuickStop, 200);    // less severe: nothing changes
  CHECK(s.kind() == Reaction::kDisableVoltage);
  CHECK_EQUAL(0x00, s.take_commands(200));
  s.unwatch(0x0B);  // the others are known dead
  s.update(300);
  CHECK_TRUE(s.done());
}

TEST(StopSequence, TheDecelerationEndsAtItsBoundAndTheWaitsBoundCountsFromThere) {
  app::StopSequence s;
  s.begin(Reaction::kControlledStop, 0x0F, 1000, 10000, 0, 50000);
  s.update(50999);
  CHECK(s.phase() == app::StopPhase::kDecelerate);
  s.update(51000);  // the bound: the drive command follows, as at standstill
  CHECK(s.phase() == app::StopPhase::kWaitDrives);
  CHECK_TRUE(s.decel_timed_out());
  CHECK_EQUAL(0x0F, s.take_commands(51000));
  s.update(60999);
  CHECK(s.phase() == app::StopPhase::kWaitDrives);
  s.update(61000);  // 10 ms after the wait began, not after the stop began
  CHECK_TRUE(s.done());
  CHECK_EQUAL(0x0F, s.unconfirmed());
}

TEST(StopSequence, AControlledStopWithoutADecelerationBoundCommandsTheDrivesAtOnce) {
  app::StopSequence s;
  s.begin(Reaction::kControlledStop, 0x0F, 0, 10000, 0);
  CHECK(s.phase() == app::StopPhase::kWaitDrives);
  CHECK_EQUAL(0x0F, s.take_commands(0));
}
