// The real-time loop against a scripted bus on simulated time (loop_test_support.hpp): normal cycles,
// SYNC jitter statistics, late and missing feedback, a deadline miss, a frame flood, the bus state.
// Every expected figure below is worked out by hand from the script; no wall clock is involved.
//
// Common script: T = 2000 us, feedback deadline 1000 us; the robot answers SYNC n with its six feedback
// frames at +100, +120, ..., +200 us, received at no cost unless a test says otherwise. The run starts
// at SYNC 1 (all drives report operation enabled at once), so a run of K cycles sends SYNC 1..K+1 and
// targets in cycles 0..K-1, each 200 us after its SYNC; the end of the run is a controlled stop: zero targets
// and quick stop after SYNC K+1's feedback, SYNC K+2 whose feedback shows the drives stopped (switch on
// disabled), NMT stop.
#include <array>
#include <cstdint>
#include <vector>

#include "app/bus_frame_sink.hpp"
#include "app/control_node.hpp"
#include "app/realtime_loop.hpp"
#include "canopen/301/nmt.hpp"
#include "loop_test_support.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;
using hal::CanFrame;

namespace {
constexpr std::uint64_t kT = 2000;
}

TEST_GROUP(RealtimeLoop) {
  test::FakeClock clock;
  test::ScriptedBus bus{clock};
  test::ScriptedRobot robot;
  test::FixedController ctrl;
  app::ControlNodeConfig cfg;
  model::VehicleParams<double> vp;
  trajectory::AnyTrajectory<double> traj;
  app::RealtimeLoopConfig loop_cfg;
  app::RealtimeStats stats;
  app::BusFrameSink* sink = nullptr;
  app::ControlNode* node = nullptr;

  void setup() override {
    cfg.period_us = static_cast<std::uint32_t>(kT);
    cfg.cycles = 10;
    cfg.feedback_deadline_us = 1000;
    cfg.max_missing_cycles = 3;
    loop_cfg.histogram_bin_us = 1;
    bus.set_peer(&robot);
  }
  void teardown() override {
    delete node;
    delete sink;
  }
  app::RealtimeOutcome run_loop() {
    sink = new app::BusFrameSink(bus);
    node = new app::ControlNode(cfg, vp, traj, ctrl, *sink);
    CHECK_TRUE(loop_cfg.check().ok());
    return app::run_realtime(*node, bus, clock, loop_cfg, &stats);
  }
  // SYNC n went out exactly on the grid of SYNC 1, plus `late` us.
  void check_sync_on_grid(std::uint64_t n, std::uint64_t late = 0) {
    CHECK_EQUAL(robot.sync_time(1) + (n - 1) * kT + late, robot.sync_time(n));
  }
};

TEST(RealtimeLoop, NormalCyclesHaveTheHandComputedLatencyAndNoJitter) {
  CHECK(run_loop() == app::RealtimeOutcome::kFinished);
  CHECK(node->phase() == app::NodePhase::kFinished);
  CHECK_EQUAL(12u, robot.sync_us.size());  // SYNC 12: the drives report the stop
  for (std::uint64_t n = 1; n <= 12; ++n) check_sync_on_grid(n);
  CHECK_EQUAL(12u, stats.sync_jitter.count());
  CHECK(bus.sent().back().frame == canopen::encode_nmt(canopen::NmtCommand::kStop, 0));
  CHECK_EQUAL(robot.sync_time(12) + 160, bus.sent().back().t_us);  // on the fourth drive's statusword
  CHECK_EQUAL(0u, stats.sync_jitter.max_us());
  CHECK_EQUAL(10u, stats.cycle_latency.count());  // the final cycle sends no targets
  CHECK_EQUAL(200u, stats.cycle_latency.min_us());
  CHECK_EQUAL(200u, stats.cycle_latency.max_us());
  DOUBLES_EQUAL(200.0, stats.cycle_latency.mean_us(), 0.0);
  CHECK_EQUAL(0u, stats.overruns);
  CHECK_EQUAL(0u, stats.deadline_misses);
  CHECK_EQUAL(0u, stats.syncs_with_backlog);
  CHECK_EQUAL(0u, stats.budget_exhausted);
  CHECK_EQUAL(bus.received(), stats.frames);  // every frame reached the node
  CHECK_EQUAL(2u, bus.pending());  // but the localization's two after the NMT stop
  CHECK_EQUAL(0u, node->counters().late_feedback);
  CHECK_EQUAL(0u, node->counters().missing_feedback);
  CHECK_EQUAL(11u, node->counters().cycles);
  // The targets of cycle k left 200 us after SYNC k + 1 with the next SYNC as their deadline.
  std::size_t targets = 0;
  for (const test::SentFrame& s : bus.sent()) {
    if (s.frame.identifier() != 0x200 || s.deadline_us == hal::kNoTxDeadline) continue;
    ++targets;
    CHECK_EQUAL(robot.sync_time(targets) + 200, s.t_us);
    CHECK_EQUAL(robot.sync_time(targets) + kT, s.deadline_us);
  }
  CHECK_EQUAL(10u, targets);
  CHECK_EQUAL(0u, sink->refused());
}

namespace {
/// Wakes the wait before SYNC n + 1 up 3 n us late: SYNC n has a jitter of 3 (n - 1) us.
struct JitteryRobot final : test::ScriptedRobot {
  std::uint64_t oversleep_us(std::uint64_t syncs) override { return 3 * syncs; }
};
}  // namespace

TEST(RealtimeLoop, SyncJitterStatisticsMatchHandComputedPercentiles) {
  JitteryRobot jittery;
  bus.set_peer(&jittery);
  cfg.cycles = 18;               // SYNC 1..19 and the stop's SYNC 20: jitters 0, 3, ..., 57 us
  loop_cfg.histogram_bin_us = 10;
  loop_cfg.deadline_slack_us = 40;
  CHECK(run_loop() == app::RealtimeOutcome::kFinished);
  CHECK_EQUAL(20u, jittery.sync_us.size());
  for (std::uint64_t n = 1; n <= 20; ++n)
    CHECK_EQUAL(jittery.sync_time(1) + (n - 1) * kT + 3 * (n - 1), jittery.sync_time(n));
  const app::DurationHistogram& j = stats.sync_jitter;
  CHECK_EQUAL(20u, j.count());
  CHECK_EQUAL(0u, j.min_us());
  CHECK_EQUAL(57u, j.max_us());
  DOUBLES_EQUAL(28.5, j.mean_us(), 1e-12);  // 3 * (0 + ... + 19) / 20
  // Nearest rank r = ceil(p n): p25 -> r 5 -> 12 us, in bin [10, 20) -> 19; p50 -> r 10 -> 27 -> 29;
  // p90 -> r 18 -> 51, bin [50, 60) -> 59, but no sample exceeds 57; p99 -> r 20 -> 57.
  CHECK_EQUAL(19u, j.percentile_us(250));
  CHECK_EQUAL(29u, j.percentile_us(500));
  CHECK_EQUAL(57u, j.percentile_us(900));
  CHECK_EQUAL(57u, j.percentile_us(990));
  CHECK_EQUAL(6u, stats.deadline_misses);  // 42, 45, 48, 51, 54, 57 us exceed the 40 us slack
  // The feedback follows each SYNC, so the latency does not move.
  CHECK_EQUAL(200u, stats.cycle_latency.max_us());
  CHECK_EQUAL(200u, stats.cycle_latency.min_us());
}

TEST(RealtimeLoop, LateFeedbackIsCountedWithItsLatency) {
  robot.delayed_sync = 4;  // SYNC 4's feedback at +1100 .. +1200 us: complete after the 1000 us deadline
  robot.delay_us = 1000;
  CHECK(run_loop() == app::RealtimeOutcome::kFinished);
  CHECK_EQUAL(1u, node->counters().late_feedback);
  CHECK_EQUAL(0u, node->counters().missing_feedback);
  CHECK_EQUAL(10u, stats.cycle_latency.count());
  CHECK_EQUAL(200u, stats.cycle_latency.min_us());
  CHECK_EQUAL(1200u, stats.cycle_latency.max_us());
  DOUBLES_EQUAL((9 * 200 + 1200) / 10.0, stats.cycle_latency.mean_us(), 1e-12);
  CHECK_EQUAL(0u, stats.overruns);
  for (std::uint64_t n = 1; n <= 11; ++n) check_sync_on_grid(n);
}

TEST(RealtimeLoop, MissingFeedbackFailsTheNodeAfterMaxMissingCycles) {
  robot.silent_from_sync = 6;  // SYNC 6, 7, 8 unanswered: missing at SYNC 7, 8 and, the third, at 9's time
  cfg.stop_timeout_us = 5 * kT;
  CHECK(run_loop() == app::RealtimeOutcome::kNodeFailed);
  CHECK(node->supervisor().first_fault().code == app::FaultCode::kFeedbackMissing);
  CHECK_EQUAL(3u, node->counters().missing_feedback);
  CHECK_EQUAL(5u, node->counters().cycles);  // k = 0..4 on SYNC 1..5
  // At SYNC 9's grid time: zero targets and quick stop (0x0002) to the four drives; SYNC goes on (9..14) so
  // that the drives can report the stop; none does (silent), so at the bound (5 T) the four get disable
  // voltage (0x0000) and NMT stop follows.
  CHECK_EQUAL(14u, robot.sync_us.size());
  const std::vector<test::SentFrame>& s = bus.sent();
  const std::uint64_t t9 = robot.sync_time(1) + 8 * kT;
  std::size_t first = 0;
  while (first < s.size() && s[first].t_us < t9) ++first;
  CHECK(first + 5 < s.size());
  CHECK(s[first].frame == canopen::encode_torque_targets_raw(cfg.startup.layout, std::array<std::int16_t, 4>{}.data()));
  for (int w = 0; w < 4; ++w) {
    const test::SentFrame& q = s[first + 1 + static_cast<std::size_t>(w)];
    CHECK_EQUAL(0x201u + static_cast<std::uint32_t>(w), q.frame.identifier());
    CHECK_EQUAL(0x02, q.frame.data[0]);
    CHECK_EQUAL(t9, q.t_us);
  }
  const std::size_t tail = s.size() - 5;
  for (int w = 0; w < 4; ++w) {
    const test::SentFrame& d = s[tail + static_cast<std::size_t>(w)];
    CHECK_EQUAL(0x201u + static_cast<std::uint32_t>(w), d.frame.identifier());
    CHECK_EQUAL(0x00, d.frame.data[0]);
    CHECK_EQUAL(t9 + 5 * kT, d.t_us);
  }
  CHECK(s.back().frame == canopen::encode_nmt(canopen::NmtCommand::kStop, 0));
  CHECK_EQUAL(t9 + 5 * kT, s.back().t_us);
  CHECK_TRUE(node->supervisor().latched(app::FaultCode::kStopUnconfirmed));
  CHECK_EQUAL(0x0Fu, node->supervisor().last_report().detail);
}

TEST(RealtimeLoop, AFrameThatTakesLongerThanTheSlackIsADeadlineMiss) {
  // After SYNC 4 a frame the node ignores arrives 50 us before SYNC 5 is due and takes 300 us to
  // receive: the loop holds it (it came with the deadline), sends SYNC 5 250 us late, hands it over.
  robot.extra.after_sync = 4;
  robot.extra.offset_us = kT - 50;
  robot.extra.count = 1;
  robot.extra.cost_us = 300;
  CHECK(run_loop() == app::RealtimeOutcome::kFinished);
  check_sync_on_grid(4);
  check_sync_on_grid(5, 250);
  check_sync_on_grid(6);
  CHECK_EQUAL(1u, stats.deadline_misses);
  CHECK_EQUAL(1u, stats.syncs_with_backlog);
  CHECK_EQUAL(1u, node->supervisor().count(app::FaultCode::kSyncLate));  // reported: a warning
  CHECK_EQUAL(250u, stats.sync_jitter.max_us());
  CHECK_EQUAL(bus.received(), stats.frames);  // the held frame was handed over too
  CHECK_EQUAL(0u, node->counters().late_feedback);
}

TEST(RealtimeLoop, AFloodCannotHoldBackTheSync) {
  // From 300 us after SYNC 3, 600 frames arrive every 10 us and each takes 15 us to receive: the queue
  // grows by a frame every 30 us for 6 ms (to 200 frames) and drains in the 3 ms after. Feedback frames
  // queue behind the flood, so cycles lose their feedback; the SYNC still leaves on its grid time, late
  // by less than one receive, and each deadline inside the backlog finds a received frame waiting.
  robot.extra.after_sync = 3;
  robot.extra.offset_us = 300;
  robot.extra.interval_us = 10;
  robot.extra.count = 600;
  robot.extra.cost_us = 15;
  cfg.cycles = 12;
  cfg.max_missing_cycles = 10;
  CHECK(run_loop() == app::RealtimeOutcome::kFinished);
  CHECK_EQUAL(14u, robot.sync_us.size());
  CHECK_EQUAL(0u, node->sync().missed());
  CHECK(stats.sync_jitter.max_us() < 15);
  for (std::uint64_t n = 1; n <= 14; ++n) {
    CHECK(robot.sync_time(n) >= robot.sync_time(1) + (n - 1) * kT);
    CHECK(robot.sync_time(n) < robot.sync_time(1) + (n - 1) * kT + 15);
  }
  CHECK_EQUAL(0u, stats.deadline_misses);
  // Queued at SYNC 4, 5, 6, 7 (t3 + 2, 4, 6, 8 ms): 171 - 113 = 58, 371 - 246 = 125, 571 - 380 = 191,
  // 600 - 513 = 87 flood frames (arrived - received); by SYNC 8 the queue is empty.
  CHECK_EQUAL(4u, stats.syncs_with_backlog);
  CHECK(stats.budget_exhausted > 0);
  // SYNC 4's feedback waits behind some 64 frames (about 1 ms): late; SYNC 5's behind some 131: missing.
  CHECK(node->counters().late_feedback >= 1);
  CHECK(node->counters().missing_feedback >= 1);
  CHECK_EQUAL(bus.received(), stats.frames);
  CHECK_EQUAL(2u, bus.pending());  // the localization's two after the NMT stop
}

TEST(RealtimeLoop, BusOffFailsTheNodeAndErrorPassiveIsCounted) {
  // Error-passive from 150 us after SYNC 2 to 1500 us after it (seen at the feedback frames), bus-off
  // from 500 us after SYNC 3 on: seen when the loop wakes for SYNC 4, which is then not sent.
  struct Faulty final : test::ScriptedRobot {
    void on_sent(const CanFrame& f, std::uint64_t t, test::ScriptedBus& b) override {
      test::ScriptedRobot::on_sent(f, t, b);
      if (f.identifier() != 0x080) return;
      if (sync_us.size() == 2) {
        b.set_state_at(t + 150, hal::CanBusState::kErrorPassive);
        b.set_state_at(t + 1500, hal::CanBusState::kErrorActive);
      }
      if (sync_us.size() == 3) b.set_state_at(t + 500, hal::CanBusState::kBusOff);
    }
  } faulty;
  bus.set_peer(&faulty);
  CHECK(run_loop() == app::RealtimeOutcome::kNodeFailed);
  CHECK(node->supervisor().first_fault().code == app::FaultCode::kBusOff);
  CHECK_EQUAL(2u, node->supervisor().first_fault().cycle);
  CHECK_EQUAL(1u, node->counters().error_passive);
  CHECK_EQUAL(1u, node->counters().bus_off);
  CHECK_EQUAL(3u, faulty.sync_us.size());
  // The six stop frames were offered at SYNC 4's time and refused by the bus-off controller.
  CHECK_EQUAL(6u, node->counters().tx_refused);
  CHECK_EQUAL(6u, sink->refused());
  CHECK_EQUAL(0u, sink->timed_out());
  const std::vector<test::SentFrame>& s = bus.sent();
  for (std::size_t i = s.size() - 6; i < s.size(); ++i) {
    CHECK(s[i].result == hal::CanSendResult::kBusOff);
    CHECK_EQUAL(faulty.sync_time(1) + 3 * kT, s[i].t_us);
  }
}

TEST(RealtimeLoop, FramesDuringStartUpDoNotPostponeItsTimeouts) {
  // Node 3 never boots, and from 300 us on a frame the node ignores arrives every 500 us for 3 s. The
  // start-up polls stay on their 1 ms grid from start(), so the 2 s boot-up timeout fires at the first poll
  // after start + 2 s, not after the frames stop.
  struct NoBoot final : test::ScriptedRobot {
    void on_sent(const CanFrame& f, std::uint64_t t, test::ScriptedBus& b) override {
      if (f.identifier() != 0x000 || f.data[0] != 0x82) return;
      for (std::uint8_t n : {std::uint8_t{1}, std::uint8_t{2}, std::uint8_t{4}, std::uint8_t{16}}) b.arrive(t + 100, canopen::encode_boot_up(n));
      for (std::uint64_t i = 0; i < 6000; ++i) b.arrive(t + 300 + 500 * i, CanFrame::standard(0x123, 0));
    }
  } robot_without_node3;
  bus.set_peer(&robot_without_node3);
  const std::uint64_t t_start = clock.now_us();
  CHECK(run_loop() == app::RealtimeOutcome::kNodeFailed);
  CHECK(node->supervisor().first_fault().code == app::FaultCode::kBootUpTimeout);
  CHECK_EQUAL(3, node->supervisor().first_fault().node);
  const std::uint64_t t_fail = bus.sent().back().t_us;  // the NMT stop
  CHECK(t_fail > t_start + 2000000);
  CHECK(t_fail <= t_start + 2001000);
}

TEST(RealtimeLoop, AReplyThatCameDuringAStallCountsBeforeTheStartUpTimeouts) {
  // The host stalls for 150 ms (a frame that takes that long to receive) 10 us after the first SDO request;
  // the reply arrives 50 us after the request, during the stall. The poll after the stall hands it over
  // before it checks the 100 ms SDO timeout, so start-up goes on and the run finishes.
  struct Stall final : test::ScriptedRobot {
    bool stalled = false;
    void on_sent(const CanFrame& f, std::uint64_t t, test::ScriptedBus& b) override {
      if (!stalled && f.identifier() == 0x601) {
        stalled = true;
        b.arrive(t + 10, CanFrame::standard(0x123, 0), 150000);
      }
      test::ScriptedRobot::on_sent(f, t, b);
    }
  } stalling;
  bus.set_peer(&stalling);
  CHECK(run_loop() == app::RealtimeOutcome::kFinished);
  CHECK_TRUE(stalling.stalled);
  CHECK_EQUAL(11u, node->counters().cycles);
}

TEST(RealtimeLoop, ConfigCheckNamesTheField) {
  loop_cfg.max_frames_per_wakeup = 0;
  STRCMP_EQUAL("max_frames_per_wakeup", loop_cfg.check().field);
  app::RealtimeLoopConfig c;
  CHECK_EQUAL(16u, c.bin_us(2000));  // 8 T = 16000 us over 1024 bins: 15.6 -> 16
  CHECK_EQUAL(79u, c.bin_us(10000));
  c.histogram_bin_us = 5;
  CHECK_EQUAL(5u, c.bin_us(2000));
}

TEST_GROUP(BusFrameSink){};

TEST(BusFrameSink, ForwardsTheDeadlineAndCountsRefusals) {
  test::FakeClock clock(5000);
  test::ScriptedBus bus(clock, 16);
  app::BusFrameSink sink(bus);
  const CanFrame f = CanFrame::standard(0x200, 8);
  CHECK_TRUE(sink.send(f, 5000));   // the deadline is now: still in time
  CHECK_FALSE(sink.send(f, 4999));  // passed
  bus.set_state_at(0, hal::CanBusState::kBusOff);
  CHECK_FALSE(sink.send(f, hal::kNoTxDeadline));
  CHECK_EQUAL(3u, sink.offered());
  CHECK_EQUAL(2u, sink.refused());
  CHECK_EQUAL(1u, sink.timed_out());
  CHECK_EQUAL(5000u, bus.sent()[0].deadline_us);
  CHECK(bus.sent()[1].result == hal::CanSendResult::kDeadlinePassed);
  CHECK(bus.sent()[2].result == hal::CanSendResult::kBusOff);
}

TEST(RealtimeLoop, TheStopIsConfirmedByStatuswordsThatComeAfterTheNextSync) {
  // Every SYNC's feedback arrives 2.5 ms after it, after the next SYNC: the stop takes any statusword that
  // shows the drive stopped, whichever SYNC it answers.
  robot.first_us = 2500;
  cfg.max_missing_cycles = 1000;
  CHECK(run_loop() == app::RealtimeOutcome::kFinished);
  CHECK_EQUAL(0x0F, node->stop_sequence().confirmed());
  CHECK_EQUAL(0x0F, node->stop_sequence().watched());
  CHECK_FALSE(node->supervisor().latched(app::FaultCode::kStopUnconfirmed));
}

TEST(RealtimeLoop, ALoopStarvedOfSyncForWholePeriodsIsAFaultNotASilentSkip) {
  // After SYNC 4 a frame arrives 50 us before SYNC 5 is due and takes 10 T to receive (a flood, a host
  // stall): SYNC 5 leaves 10 T late and the periods in between are skipped (SyncProducer::missed()). Each
  // skipped period is a cycle without feedback: 9 or more >= max_missing_cycles (3) stop the robot at once.
  robot.extra.after_sync = 4;
  robot.extra.offset_us = kT - 50;
  robot.extra.count = 1;
  robot.extra.cost_us = 10 * kT;
  CHECK(run_loop() == app::RealtimeOutcome::kNodeFailed);
  CHECK(node->supervisor().first_fault().code == app::FaultCode::kSyncStarved);
  CHECK(node->supervisor().first_fault().detail >= 9);  // periods skipped
  CHECK(node->counters().sync_skipped >= 9);
  CHECK(node->sync().missed() >= 9);
  // The stop began when the late SYNC went out: zero targets and quick stop right after it.
  const std::vector<test::SentFrame>& s = bus.sent();
  std::size_t i = 0;
  while (i < s.size() && !(s[i].frame.identifier() == 0x080 && s[i].t_us > robot.sync_time(4) + 5 * kT)) ++i;
  CHECK(i + 5 < s.size());
  CHECK(s[i + 1].frame == canopen::encode_torque_targets_raw(cfg.startup.layout, std::array<std::int16_t, 4>{}.data()));
  CHECK_EQUAL(0x201u, s[i + 2].frame.identifier());
  CHECK_EQUAL(0x02, s[i + 2].frame.data[0]);
}
