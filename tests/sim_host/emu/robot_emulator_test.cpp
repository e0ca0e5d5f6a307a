// The emulated robot against the firmware's own start-up sequencer (no ControlNode): the drives answer
// the start-up objects, the plant holds its initial state until every drive is enabled, the targets act
// over the interval the timing contract says (both actuation delays), 0x6072 clamps, NMT stop turns the
// torque off, divergence faults the drives with an EMCY, and the feedback frames come last on a SYNC.
#include <cstdint>
#include <string>
#include <vector>

#include "canopen/301/emcy.hpp"
#include "canopen/301/nmt.hpp"
#include "canopen/301/sync.hpp"
#include "canopen/robot_bus_layout.hpp"
#include "canopen/startup_sequencer.hpp"
#include "emu/robot_emulator.hpp"
#include "hal/lockstep/lockstep_clock.hpp"
#include "plant/robot_plant.hpp"
#include "scenario/scenario_parser.hpp"
#include "app/robot_config.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;
using hal::CanFrame;

namespace {

struct VectorSink final : canopen::FrameSink {
  std::vector<CanFrame> frames;
  bool send(const CanFrame& f, std::uint64_t) override {
    frames.push_back(f);
    return true;
  }
};

sim::Scenario scenario(int delay) {
  sim::Scenario sc = sim::load_scenario(SKID_SOURCE_DIR "/scenarios/paper-poly.yaml");
  sc.robot.timing.actuation_delay_periods = delay;
  return sc;
}

struct Harness {
  sim::Scenario sc;
  canopen::RobotBusLayout layout;
  canopen::StartupConfig cfg;
  emu::RobotEmulator robot;
  canopen::StartupSequencer seq;
  VectorSink to_emu, to_master;
  std::vector<CanFrame> emitted;  // everything the emulator sent since the last clear
  std::uint64_t now = 0;
  std::uint8_t counter = 0;

  explicit Harness(const sim::Scenario& s)
      : sc(s), layout(app::bus_layout(s.robot)), cfg(app::control_node_config(s.robot).startup), robot(s, layout, 2000), seq(cfg) {}

  void pump() {
    while (!to_emu.frames.empty() || !to_master.frames.empty()) {
      const std::vector<CanFrame> a = std::move(to_emu.frames), b = std::move(to_master.frames);
      to_emu.frames.clear();
      to_master.frames.clear();
      for (const CanFrame& f : a) robot.on_frame(f, to_master);
      for (const CanFrame& f : b) {
        emitted.push_back(f);
        seq.on_frame(f, now, to_emu);
      }
    }
  }
  void send(const CanFrame& f) {
    to_emu.send(f, hal::kNoTxDeadline);
    pump();
  }
  void sync() {
    now += 2000;
    counter = static_cast<std::uint8_t>(counter % 240 + 1);
    emitted.clear();
    send(canopen::encode_sync(0x080, counter));
  }
  void bring_up(int max_syncs = 100) {
    seq.start(now, to_emu);
    pump();
    CHECK_TRUE(seq.sync_required());
    for (int i = 0; i < max_syncs && !seq.operational(); ++i) sync();
    CHECK_TRUE(seq.operational());
  }
};

}  // namespace

TEST_GROUP(RobotEmulator){};

TEST(RobotEmulator, DrivesAnswerTheStartupObjects) {
  Harness h(scenario(0));
  h.bring_up();
  for (int w = 0; w < 4; ++w) {
    emu::DriveEmulator& d = h.robot.drive(w);
    CHECK_TRUE(d.operation_enabled());
    CHECK_EQUAL(10u, d.od().get(0x6060, 0));
    CHECK_EQUAL(100u, d.od().get(0x1017, 0));
    CHECK_EQUAL(3333u, d.od().get(0x6072, 0));  // 100 N m peak / 30 N m rated
    CHECK_EQUAL(30000u, d.od().get(0x6076, 0));
    DOUBLES_EQUAL(30.0, h.seq.rated_torque_nm(w), 1e-12);
    CHECK_EQUAL(static_cast<std::uint32_t>(w + 1), d.od().get(0x1801, 6));  // staggered positions
    // CiA 301: the mapping of a valid PDO cannot be changed.
    CHECK_EQUAL(0x08000022u, d.od().write(0x1A00, 0, 1, 1));
  }
  CHECK_EQUAL(0x40000190u, h.robot.localization().od().get(0x1800, 1));
}

TEST(RobotEmulator, PlantHoldsTheInitialStateUntilAllDrivesAreEnabled) {
  Harness h(scenario(0));
  h.seq.start(h.now, h.to_emu);
  h.pump();
  h.sync();  // drives answer switch on disabled: not started
  CHECK_FALSE(h.robot.started());
  CHECK(h.robot.robot().state() == h.sc.initial_state);
  canopen::LocalizationState s;
  std::int16_t bam = 0;
  bool pose = false, twist = false;
  for (const CanFrame& f : h.emitted) {
    pose = pose || canopen::decode_localization_pose(h.layout, f, s);
    twist = twist || canopen::decode_localization_twist(h.layout, f, s, &bam);
  }
  CHECK_TRUE(pose && twist);
  DOUBLES_EQUAL(0.17, s.theta_rad, 1e-4);
  DOUBLES_EQUAL(-2.2, s.omega_radps, 1e-12);
  for (int i = 0; i < 20 && !h.seq.operational(); ++i) h.sync();
  CHECK_TRUE(h.robot.started());
  CHECK_EQUAL(0u, h.robot.cycle());  // the SYNC that found all four enabled is t = 0
  CHECK(h.robot.robot().state() == h.sc.initial_state);
}

TEST(RobotEmulator, EventDrivenTargetsActOverTheIntervalAfterTheirSync) {
  Harness h(scenario(0));
  h.bring_up();
  const std::int16_t p[4] = {1000, 500, -500, 5000};  // 30, 15, -15 N m and 150 N m clamped to 99.99
  h.send(canopen::encode_torque_targets_raw(h.layout, p));
  DOUBLES_EQUAL(30.0, h.robot.drive(0).torque_target_nm(), 1e-12);
  DOUBLES_EQUAL(99.99, h.robot.drive(3).torque_target_nm(), 1e-12);
  sim::RobotPlant ref(h.robot.robot().plant(), sim::RobotPlantConfig{1e-4, h.sc.robot.motor}, h.sc.initial_state);
  ref.set_torque_targets({{30.0, 15.0, -15.0, 99.99}});
  ref.advance(20, [](double, const sim::State&) { return true; });
  h.sync();
  CHECK_EQUAL(1u, h.robot.cycle());
  CHECK(h.robot.robot().state() == ref.state());
}

TEST(RobotEmulator, SynchronousTargetsActOneIntervalLater) {
  Harness h(scenario(1));
  h.bring_up();
  CHECK_EQUAL(1u, h.robot.drive(0).od().get(0x1401, 2));  // RPDO2 transmission type 1
  const std::int16_t p[4] = {1000, 1000, 1000, 1000};
  h.send(canopen::encode_torque_targets_raw(h.layout, p));
  DOUBLES_EQUAL(0.0, h.robot.drive(0).torque_target_nm(), 1e-12);  // held until the next SYNC
  sim::RobotPlant ref(h.robot.robot().plant(), sim::RobotPlantConfig{1e-4, h.sc.robot.motor}, h.sc.initial_state);
  ref.advance(20, [](double, const sim::State&) { return true; });  // [t0, t1]: zero torque
  h.sync();
  CHECK(h.robot.robot().state() == ref.state());
  DOUBLES_EQUAL(30.0, h.robot.drive(0).torque_target_nm(), 1e-12);  // latched at SYNC 1
  ref.set_torque_targets({{30.0, 30.0, 30.0, 30.0}});
  ref.advance(20, [](double, const sim::State&) { return true; });  // [t1, t2]
  h.sync();
  CHECK(h.robot.robot().state() == ref.state());
}

TEST(RobotEmulator, FeedbackFramesComeLastWithTheActualValues) {
  Harness h(scenario(0));
  h.bring_up();
  const std::int16_t p[4] = {1000, 1000, 1000, 1000};
  h.send(canopen::encode_torque_targets_raw(h.layout, p));
  h.sync();
  const std::size_t n = h.emitted.size();
  CHECK(n >= 7);
  CHECK_EQUAL(0x290u, h.emitted[n - 1].identifier());
  CHECK_EQUAL(0x190u, h.emitted[n - 2].identifier());
  const double rated[4] = {30, 30, 30, 30};
  for (int w = 0; w < 4; ++w) {
    int wheel = -1;
    canopen::DriveFeedback fb;
    CHECK_TRUE(canopen::decode_drive_feedback(h.layout, h.emitted[n - 6 + static_cast<std::size_t>(w)], rated, wheel, fb));
    CHECK_EQUAL(w, wheel);
    CHECK(canopen::decode_statusword(fb.statusword) == canopen::Cia402State::kOperationEnabled);
    DOUBLES_EQUAL(h.robot.robot().applied_torques().nm[w], fb.torque_nm, 0.03);  // 0.1 % of 30 N m
    DOUBLES_EQUAL(h.robot.robot().wheel_speeds_radps()[static_cast<std::size_t>(w)], fb.velocity_radps, 1e-3);
  }
}

TEST(RobotEmulator, NmtStopTurnsTheTorqueOff) {
  Harness h(scenario(0));
  h.bring_up();
  const std::int16_t p[4] = {1000, 1000, 1000, 1000};
  h.send(canopen::encode_torque_targets_raw(h.layout, p));
  CHECK_FALSE(h.robot.stopped_after_run());
  CanFrame stop = CanFrame::standard(0x000, 2);  // cansend vcan0 000#0200
  stop.data[0] = 0x02;
  h.send(stop);
  CHECK_TRUE(h.robot.stopped_after_run());
  for (int w = 0; w < 4; ++w) {
    CHECK(h.robot.drive(w).nmt() == canopen::NmtState::kStopped);
    DOUBLES_EQUAL(0.0, h.robot.drive(w).torque_target_nm(), 0.0);
  }
  h.sync();
  for (const CanFrame& f : h.emitted) CHECK(f.identifier() < 0x180 || f.identifier() > 0x2FF);  // no PDOs when stopped
}

TEST(RobotEmulator, DivergenceFaultsTheDrivesWithAnEmcy) {
  sim::Scenario sc = scenario(0);
  sc.divergence.max_position_error_m = 0.05;  // the initial error is 0.18 m
  Harness h(sc);
  h.seq.start(h.now, h.to_emu);
  h.pump();
  for (int i = 0; i < 100 && !h.robot.started(); ++i) h.sync();
  CHECK_TRUE(h.robot.started());
  const emu::EmulatorResult r = h.robot.result();
  CHECK_TRUE(r.diverged);
  CHECK_FALSE(r.completed);
  STRCMP_CONTAINS("diverged at t = 0.0000 s", r.failure.c_str());
  int emcy = 0;
  for (const CanFrame& f : h.emitted) {
    canopen::EmcyMessage m;
    if (canopen::decode_emcy(f, m) && m.error_code == emu::kEmcyPlantDiverged) ++emcy;
  }
  CHECK_EQUAL(4, emcy);
  CHECK(h.robot.drive(0).device().state() == canopen::Cia402State::kFault);
}

TEST(RobotEmulator, HeartbeatsFollowTheSyncCountOrTheGivenClock) {
  Harness h(scenario(0));
  h.bring_up();
  auto heartbeats = [&] {
    int n = 0;
    for (const CanFrame& f : h.emitted) n += (f.identifier() >= 0x701 && f.identifier() <= 0x77F) ? 1 : 0;
    return n;
  };
  int total = 0;
  for (int i = 0; i < 50; ++i) {  // 100 ms of SYNCs at T = 2 ms: one heartbeat of each node
    h.sync();
    total += heartbeats();
  }
  CHECK_EQUAL(5, total);

  hal::LockstepClock wall(5000000);
  Harness w(scenario(0));
  w.robot.set_node_clock(&wall);
  w.bring_up();
  for (int i = 0; i < 60; ++i) w.sync();  // SYNCs alone send none
  w.emitted.clear();
  w.robot.poll(w.to_master);
  w.pump();
  int n = 0;
  for (const CanFrame& f : w.emitted) n += (f.identifier() >= 0x701 && f.identifier() <= 0x77F) ? 1 : 0;
  CHECK_EQUAL(0, n);
  wall.advance_us(100000);
  w.robot.poll(w.to_master);
  w.pump();
  for (const CanFrame& f : w.emitted) n += (f.identifier() >= 0x701 && f.identifier() <= 0x77F) ? 1 : 0;
  CHECK_EQUAL(5, n);
}

namespace {

constexpr std::uint8_t kMaster = 127;

int count_emcy(const std::vector<CanFrame>& frames, std::uint16_t code) {
  int n = 0;
  for (const CanFrame& f : frames) {
    canopen::EmcyMessage m;
    if (canopen::decode_emcy(f, m) && m.error_code == code) ++n;
  }
  return n;
}

/// A running robot whose drives have seen the master's heartbeat (the consumer armed) and a target.
void run_with_master(Harness& h, int syncs) {
  for (int i = 0; i < syncs; ++i) {
    if (i % 25 == 0) h.send(canopen::encode_heartbeat(kMaster, canopen::NmtState::kOperational));  // every 50 ms
    h.sync();
    const std::int16_t t[4] = {100, 100, 100, 100};
    h.send(canopen::encode_torque_targets_raw(h.layout, t));
  }
}

}  // namespace

TEST(RobotEmulator, TheStartUpConfiguresTheDrivesLossOfMasterObjects) {
  Harness h(scenario(0));
  h.bring_up();
  for (int w = 0; w < 4; ++w) {
    const canopen::OdTable& od = h.robot.drive(w).od();
    CHECK_EQUAL(canopen::consumer_heartbeat_entry(kMaster, 150), od.get(0x1016, 1));  // master, 150 ms
    CHECK_EQUAL(3u, od.get(0x6007, 0));         // quick stop
    CHECK_EQUAL(2000u, od.get(0x1006, 0));      // T
    CHECK_EQUAL(2000u, od.get(0x1007, 0));      // the SYNC window: T
    CHECK_EQUAL(240u, od.get(0x1019, 0));       // the master's SYNC counter overflow
    CHECK_EQUAL(10u, od.get(0x1401, 5));        // the target RPDO's deadline: (3 + 2) T = 10 ms
  }
}

TEST(RobotEmulator, DrivesStopOnTheirOwnWhenTheMastersHeartbeatStops) {
  Harness h(scenario(0));
  h.bring_up();
  h.cfg.target_deadline_ms = 0;
  for (int w = 0; w < 4; ++w) h.robot.drive(w).od().set(0x1401, 5, 0);  // deadline off: the consumer alone
  run_with_master(h, 26);  // heartbeats at SYNC 1 and 26 (after the bring-up's SYNCs)
  const std::uint64_t last_hb = h.robot.drive(0).consumer_last_us();
  CHECK_TRUE(h.robot.drive(0).consumer_armed());
  CHECK(h.robot.drive(0).torque_target_nm() > 0.0);
  // SYNC and targets go on, the heartbeat does not: 150 ms after the last one every drive stops.
  std::vector<CanFrame> all;
  int syncs = 0;
  while (h.robot.drive(0).operation_enabled() && syncs < 200) {
    h.sync();
    ++syncs;
    all.insert(all.end(), h.emitted.begin(), h.emitted.end());
    const std::int16_t t[4] = {100, 100, 100, 100};
    h.send(canopen::encode_torque_targets_raw(h.layout, t));
  }
  CHECK_EQUAL(4, count_emcy(all, emu::emcy_code::kHeartbeatLost));
  for (int w = 0; w < 4; ++w) {
    const emu::DriveEmulator& d = h.robot.drive(w);
    CHECK_EQUAL(0.0, d.torque_target_nm());
    CHECK_EQUAL(1u, d.torque_events().size());
    const emu::TorqueOffEvent& e = d.torque_events()[0];
    CHECK(e.reason == emu::TorqueOffReason::kMasterHeartbeatLost);
    CHECK_EQUAL(last_hb + 150000, e.deadline_us);
    CHECK(e.time_us >= e.deadline_us);
    CHECK(e.time_us <= e.deadline_us + 2000);  // noticed at the first SYNC after the deadline (a gap longer than the time)
    CHECK_EQUAL(3, e.abort_option);
  }
  // Quick stop in cyclic synchronous torque mode: quick stop active at once, switch on disabled at the
  // drive's next cycle (0x605A = 2).
  h.sync();
  CHECK(h.robot.drive(0).device().state() == canopen::Cia402State::kSwitchOnDisabled);
}

TEST(RobotEmulator, AKilledMasterLeavesTheBusSilentAndTheDrivesStopAfterTheConsumerTime) {
  // Lock-step: no SYNC, no frame at all; the host tells the emulator how long the bus has been silent.
  Harness h(scenario(0));
  h.bring_up();
  run_with_master(h, 30);
  const std::uint64_t t_last = h.robot.node_time_us();
  const std::uint64_t last_hb = h.robot.drive(0).consumer_last_us();
  CHECK_EQUAL(150000u, h.robot.master_consumer_time_us());
  h.emitted.clear();
  h.robot.on_silence(100000, h.to_master);  // 100 ms: the deadline (10 ms) has passed
  h.pump();
  for (int w = 0; w < 4; ++w) {
    const emu::DriveEmulator& d = h.robot.drive(w);
    CHECK_EQUAL(0.0, d.torque_target_nm());
    CHECK_EQUAL(1u, d.torque_events().size());
    CHECK(d.torque_events()[0].reason == emu::TorqueOffReason::kTargetDeadline);
    CHECK_EQUAL(t_last + 10000, d.torque_events()[0].deadline_us);  // the last targets came at t_last
  }
  CHECK_EQUAL(4, count_emcy(h.emitted, emu::emcy_code::kRpdoTimeout));
  h.emitted.clear();
  h.robot.on_silence(200000, h.to_master);
  h.pump();
  CHECK_EQUAL(4, count_emcy(h.emitted, emu::emcy_code::kHeartbeatLost));  // reported too, torque already off
  CHECK(last_hb + 150000 <= t_last + 200000);
  for (int w = 0; w < 4; ++w) CHECK_EQUAL(1u, h.robot.drive(w).torque_events().size());
}

TEST(RobotEmulator, ASyncWhoseLengthDoesNotMatch0x1019IsIgnoredWithEmcy8240) {
  Harness h(scenario(0));
  h.bring_up();
  h.emitted.clear();
  h.send(canopen::encode_sync(0x080, 0));  // no counter, but 0x1019 = 240
  CHECK_EQUAL(5, count_emcy(h.emitted, emu::emcy_code::kSyncLength));  // four drives and the localization
  int tpdos = 0;
  for (const CanFrame& f : h.emitted) tpdos += (f.identifier() >= 0x181 && f.identifier() <= 0x190) ? 1 : 0;
  CHECK_EQUAL(0, tpdos);  // not processed
  h.emitted.clear();
  h.send(canopen::encode_sync(0x080, 0));
  CHECK_EQUAL(0, count_emcy(h.emitted, emu::emcy_code::kSyncLength));  // once, until a right one comes
}

TEST(RobotEmulator, ADriveWithoutDummyMappingGetsItsOwnTargetRpdo) {
  sim::Scenario sc = scenario(0);
  sc.drives.dummy_mapping = {1, 0, 1, 1};
  Harness h(sc);
  h.bring_up();
  CHECK_EQUAL(0x02, h.seq.own_target_mask());
  CHECK_EQUAL(0x302u, h.robot.drive(1).od().get(0x1401, 1));  // its RPDO2: 0x300 + node, valid
  CHECK_EQUAL(1u, h.robot.drive(1).od().get(0x1601, 0));      // 0x6071 alone
  CHECK_EQUAL(0x60710010u, h.robot.drive(1).od().get(0x1601, 1));
  CHECK_EQUAL(0x200u, h.robot.drive(0).od().get(0x1401, 1));  // the others share 0x200
  h.send(canopen::encode_own_target(h.layout, 1, 500));
  const std::int16_t t[4] = {100, 100, 100, 100};
  h.send(canopen::encode_torque_targets_raw(h.layout, t));  // the shared frame does not reach drive 2
  DOUBLES_EQUAL(15.0, h.robot.drive(1).torque_target_nm(), 1e-12);  // 500 per mille of 30 N m
  DOUBLES_EQUAL(3.0, h.robot.drive(0).torque_target_nm(), 1e-12);
}

TEST(RobotEmulator, QuickStopCompletesAtTheNextSyncOnANodeClockToo) {
  for (bool wall_clock : {false, true}) {
    hal::LockstepClock wall(5000000);
    Harness h(scenario(0));
    if (wall_clock) h.robot.set_node_clock(&wall);
    h.bring_up();
    for (int w = 0; w < 4; ++w)
      h.send(canopen::encode_controlword_rpdo(h.layout, w, canopen::controlword_of(canopen::Cia402Command::kQuickStop)));
    CHECK(h.robot.drive(0).device().state() == canopen::Cia402State::kQuickStopActive);
    wall.advance_us(2000);
    h.sync();
    int reported = 0;
    for (const CanFrame& f : h.emitted) {
      const double rated[4] = {30, 30, 30, 30};
      int wheel = -1;
      canopen::DriveFeedback fb;
      if (canopen::decode_drive_feedback(h.layout, f, rated, wheel, fb)) {
        CHECK(canopen::decode_statusword(fb.statusword) == canopen::Cia402State::kSwitchOnDisabled);
        ++reported;
      }
    }
    CHECK_EQUAL(4, reported);
  }
}
