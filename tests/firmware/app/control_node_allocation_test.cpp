// The control node's running cycle (SYNC out, feedback in, controller step, targets out) performs no heap
// allocation: malloc/calloc/realloc of this executable are interposed and counted while 500 cycles run
// with the IOL controller; a fixed-capacity sink collects the frames. The real-time loop allocates
// nothing either, from start-up to the end of a 500-cycle run (its scripted bus reserves its memory first).
#include <cstddef>
#include <cstdlib>
#include <memory>

#include <Eigen/Core>

#include "app/bus_frame_sink.hpp"
#include "app/control_node.hpp"
#include "app/realtime_loop.hpp"
#include "canopen/301/nmt.hpp"
#include "canopen/frame_sink.hpp"
#include "canopen/robot_bus_layout.hpp"
#include "control/iol_controller.hpp"
#include "loop_test_support.hpp"
#include "support/allocation_counter.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;
using hal::CanFrame;

namespace {

/// Plays the nodes: answers SDO requests (0x6076 = 30 N m) and boot-ups; frames kept in a fixed buffer.
struct Peer final : canopen::FrameSink {
  canopen::FrameBuffer<64> out;
  bool send(const CanFrame& f, std::uint64_t tx_deadline_us) override { return out.send(f, tx_deadline_us); }
};

CanFrame sdo_reply(const CanFrame& req) {
  CanFrame r = CanFrame::standard(0x580 + (req.identifier() - 0x600), 8);
  r.data[0] = req.data[0] == 0x40 ? 0x43 : 0x60;
  r.data[1] = req.data[1];
  r.data[2] = req.data[2];
  r.data[3] = req.data[3];
  if (req.data[0] == 0x40) canopen::put_le(&r.data[4], 30000, 4);
  return r;
}

}  // namespace

// The paper's polynomial path and the IOL controller with its default gains.
TEST_GROUP(ControlNodeAllocation) {
  trajectory::AnyTrajectory<double> traj;
  control::IolController<double> iol{control::ControllerModel<double>{}, control::IolGains<double>{}};
  void setup() override {
    trajectory::TrajectoryConfig<double> tc;
    tc.type = trajectory::TrajectoryKind::kPolynomial;
    CHECK(traj.init(tc).ok());
  }
  void check_cycles_allocate_nothing(app::ControlNodeConfig cfg, bool stop = false);
};

namespace {

/// The node's cycle with the envelope at work: the allocation within the default motor envelope and the reference
/// time governor (the robot configuration's firmware-mode defaults).
app::ControlNodeConfig envelope_config() {
  app::ControlNodeConfig cfg;
  cfg.motor = model::MotorEnvelope<double>{};
  cfg.startup.peak_torque_nm = cfg.motor.peak_torque_nm;  // 0x6072 = round(1000 peak / rated) from 0x6076
  cfg.governor = control::GovernorConfig<double>{};
  cfg.governor_envelope = control::GovernorEnvelope<double>::of(model::VehicleParams<double>{}, cfg.motor, 0.9);
  return cfg;
}

}  // namespace

/// Start-up, then 500 running cycles under the allocation counter.
/// With stop: then a controlled stop (request_stop) under the counter too: the braking cycles while the
/// localization reports the speed falling to standstill, the drive command, the wait, NMT stop.
void TEST_GROUP_CppUTestGroupControlNodeAllocation::check_cycles_allocate_nothing(app::ControlNodeConfig cfg,
                                                                                  bool stop) {
  cfg.cycles = 100000;
  Peer peer;
  const auto owned = std::make_unique<app::ControlNode>(cfg, model::VehicleParams<double>{}, traj, iol, peer);
  app::ControlNode& node = *owned;
  std::uint64_t now = 0;
  node.start(now);
  for (int n : {1, 2, 3, 4, 16}) node.on_frame(canopen::encode_boot_up(static_cast<std::uint8_t>(n)), now);
  for (int guard = 0; guard < 1000 && node.awaiting(); ++guard) {
    canopen::FrameBuffer<64> pending;
    for (const CanFrame& f : peer.out) pending.send(f, hal::kNoTxDeadline);
    peer.out.clear();
    for (const CanFrame& f : pending)
      if (f.identifier() > 0x600 && f.identifier() < 0x680) node.on_frame(sdo_reply(f), now);
  }
  canopen::LocalizationState s;
  s.vx_mps = 0.5;
  auto cycle = [&] {
    now = node.next_deadline_us();
    node.on_time(now);
    const double rated[4] = {30, 30, 30, 30};
    for (int w = 0; w < 4; ++w)
      node.on_frame(canopen::encode_drive_feedback(cfg.startup.layout, w, {0x0037, 0.0, 0.0}, rated[w], nullptr), now);
    node.on_frame(canopen::encode_localization_pose(cfg.startup.layout, s, nullptr), now);
    node.on_frame(canopen::encode_localization_twist(cfg.startup.layout, s, nullptr), now);
    for (int n : {1, 2, 3, 4, 16})
      node.on_frame(canopen::encode_heartbeat(static_cast<std::uint8_t>(n), canopen::NmtState::kOperational), now);
    s.x_m += 0.001;
    peer.out.clear();
  };
  cycle();
  CHECK(node.phase() == app::NodePhase::kRunning);
  long allocations = 0;
  {
    test::AllocationGuard guard;
    for (int k = 0; k < 500; ++k) cycle();
    if (stop) {
      node.request_stop(now);
      for (int k = 0; k < 2000 && node.active(); ++k) {
        s.vx_mps = s.vx_mps > 0.01 ? s.vx_mps - 0.004 : 0.0;
        cycle();
      }
    }
    allocations = guard.count();
  }
  if (stop) {
    // The scripted drives never report the stop: the wait ends at its bound (kStopUnconfirmed), NMT stop.
    CHECK(node.phase() == app::NodePhase::kFailed);
    CHECK(node.supervisor().first_fault().code == app::FaultCode::kStopUnconfirmed);
    CHECK(node.counters().braking_cycles >= 100);
  } else {
    CHECK(node.phase() == app::NodePhase::kRunning);
    CHECK_EQUAL(501u, node.counters().cycles);
  }
  LONGS_EQUAL(0, allocations);
  // The counter does see an allocation.
  std::unique_ptr<int> p;
  {
    test::AllocationGuard guard;
    p = std::make_unique<int>(3);
    allocations = guard.count();
  }
  CHECK(*p == 3 && allocations >= 1);
}

TEST(ControlNodeAllocation, RunningCyclesAllocateNothing) { check_cycles_allocate_nothing(app::ControlNodeConfig{}); }

TEST(ControlNodeAllocation, RunningCyclesWithTheEnvelopeAllocateNothing) {
  const app::ControlNodeConfig cfg = envelope_config();
  CHECK(cfg.governor.enabled && cfg.motor.enabled);
  check_cycles_allocate_nothing(cfg);
}

// The IOL adapting its friction estimates (controllers.iol.gamma_*): the adaptation's step allocates nothing, and
// it did adapt.
TEST(ControlNodeAllocation, RunningCyclesWithTheAdaptingIolAllocateNothing) {
  control::IolGains<double> g;
  g.gamma_fr = 1e-5;
  g.gamma_mu = 1e-5;
  const control::ControllerModel<double> cm{};
  iol = control::IolController<double>{cm, g};
  check_cycles_allocate_nothing(app::ControlNodeConfig{});
  LONGS_EQUAL(2, iol.state_dim());
  CHECK(iol.state()[control::kIolFrHat] != cm.estimates.fr || iol.state()[control::kIolMuHat] != cm.estimates.mu);
}

TEST(ControlNodeAllocation, AControlledStopWithItsBrakingAllocatesNothing) {
  check_cycles_allocate_nothing(envelope_config(), true);
}

TEST(ControlNodeAllocation, RealtimeLoopAllocatesNothing) {
  app::ControlNodeConfig cfg;
  cfg.cycles = 500;
  test::FakeClock clock;
  test::ScriptedBus bus(clock);
  test::ScriptedRobot robot;
  bus.set_peer(&robot);
  app::BusFrameSink sink(bus);
  static app::ControlNode node(cfg, model::VehicleParams<double>{}, traj, iol, sink);
  static app::RealtimeStats stats;
  const app::RealtimeLoopConfig loop_cfg;
  long allocations = 0;
  app::RealtimeOutcome outcome;
  {
    test::AllocationGuard guard;
    outcome = app::run_realtime(node, bus, clock, loop_cfg, &stats);
    allocations = guard.count();
  }
  CHECK(outcome == app::RealtimeOutcome::kFinished);
  CHECK_EQUAL(501u, node.counters().cycles);
  CHECK_EQUAL(500u, stats.cycle_latency.count());
  LONGS_EQUAL(0, allocations);
}
