// libFuzzer target: app::ControlNode::on_frame. Each input starts a node against the emulated robot
// (sim_host/emu: four CiA 402 drives and the localization node over a lock-step loop in this file), runs
// it through its start-up into the run, and then plays the input: frames injected into the node, frames
// into the robot, lock-step steps, time jumps, lost frames. Invariants: every torque target frame the node
// sends is within the configured 0x6072 limit; once the node has finished or failed it sends no non-zero
// target; the node is always in a defined phase and a failed run carries a defined fault code; nothing crashes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <vector>

#include "app/control_node.hpp"
#include "app/robot_config.hpp"
#include "canopen/frame_sink.hpp"
#include "canopen/robot_bus_layout.hpp"
#include "emu/robot_emulator.hpp"
#include "fuzz_input.hpp"
#include "scenario/scenario_parser.hpp"
#include "sim/controller_factory.hpp"
#include "trajectory/any_trajectory.hpp"

using namespace skid;

namespace {

// A short firmware-mode scenario: paper-poly's gains at 500 Hz, with the motor limits on (0x6072 = 3333).
constexpr const char* kScenario = R"(name: fuzz
duration_s: 1
terrain: {type: constant, mu: 0.9, fr: 0.1}
initial_state: {X_m: 0, Y_m: 0, theta_rad: 0.17, vx_mps: 0.5, vy_mps: 0.5, omega_radps: -2.2}
trajectory: {type: polynomial, x_coeffs: [0, 3], y_coeffs: [0, 0.3, 0.3, -0.018]}
controllers:
  active: iol
  iol: {Kp: [40, 40, 40], K0: [40, 40], alpha1: 2, alpha2: 0, k11: 100, k12: -10, k22: 100}
timing: {substep_s: 1.0e-4, rate_hz: 500}
)";

struct Fixture {
  sim::Scenario sc = sim::parse_scenario(kScenario, "fuzz.yaml");
  canopen::RobotBusLayout layout = app::bus_layout(sc.robot);
  app::ControlNodeConfig config = app::control_node_config(sc.robot);
  trajectory::AnyTrajectory<double> traj;
  Fixture() {
    if (!traj.init(sc.robot.trajectory).ok()) std::abort();
  }
};

const Fixture& fixture() {
  static const Fixture* f = new Fixture();  // built once, never destroyed (libFuzzer exits without unwinding)
  return *f;
}

struct Queue final : canopen::FrameSink {
  std::vector<hal::CanFrame> frames;
  bool send(const hal::CanFrame& f, std::uint64_t) override {
    if (frames.size() < 4096) frames.push_back(f);
    return true;
  }
};

/// The node's sink: checks every torque target frame, then queues it for the robot.
struct NodeSink final : canopen::FrameSink {
  const canopen::RobotBusLayout* layout = nullptr;
  std::uint16_t limit_permille = 0;
  bool terminal = false;  ///< the node has finished or failed: only zero targets from now on
  Queue* to_robot = nullptr;
  bool send(const hal::CanFrame& f, std::uint64_t deadline) override {
    std::int16_t p[canopen::kWheelCount];
    if (canopen::decode_torque_targets_raw(*layout, f, p)) {
      for (int w = 0; w < canopen::kWheelCount; ++w) {
        const int a = p[w] < 0 ? -p[w] : p[w];
        SKID_FUZZ_CHECK(a <= limit_permille);
        if (terminal) SKID_FUZZ_CHECK(p[w] == 0);
      }
    }
    return to_robot->send(f, deadline);
  }
};

bool defined(app::NodePhase p) {
  // Every phase after start() (kIdle is before it).
  return p == app::NodePhase::kStartup || p == app::NodePhase::kRunning || p == app::NodePhase::kStopping ||
         p == app::NodePhase::kFinished || p == app::NodePhase::kFailed || p == app::NodePhase::kStopped;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Fixture& fx = fixture();
  auto ctrl = sim::make_controller(fx.sc, fx.sc.robot.controllers.active);
  Queue to_node, to_robot;
  NodeSink sink;
  sink.layout = &fx.layout;
  sink.limit_permille = static_cast<std::uint16_t>(canopen::max_torque_permille(fx.config.startup.peak_torque_nm, fx.sc.robot.motor.rated_torque_nm));
  sink.to_robot = &to_robot;
  emu::RobotEmulator robot(fx.sc, fx.layout, fx.config.period_us);
  app::ControlNode node(fx.config, fx.sc.robot.vehicle, fx.traj, *ctrl, sink);
  std::uint64_t now_us = 0;

  auto deliver = [&] {
    bool any = false;
    for (int round = 0; round < 64 && (!to_robot.frames.empty() || !to_node.frames.empty()); ++round) {
      std::vector<hal::CanFrame> batch;
      batch.swap(to_robot.frames);
      for (const hal::CanFrame& f : batch) robot.on_frame(f, to_node);
      batch.clear();
      batch.swap(to_node.frames);
      for (const hal::CanFrame& f : batch) {
        if (node.active()) node.on_frame(f, now_us);
        any = true;
      }
    }
    return any;
  };
  // One iteration of the lock-step loop (app/lockstep_loop.hpp).
  auto step = [&] {
    if (!node.active()) return;
    const bool any = deliver();
    if (!node.active() || (node.awaiting() && any)) return;
    now_us = node.next_deadline_us() > now_us ? node.next_deadline_us() : now_us;
    node.on_time(now_us);
  };
  auto check = [&] {
    SKID_FUZZ_CHECK(defined(node.phase()));
    // A failed run says why, with a defined code (the structured fault of app/fault.hpp).
    const app::FaultCode first = node.supervisor().first_fault().code;
    SKID_FUZZ_CHECK(static_cast<int>(first) < app::kFaultCodeCount);
    SKID_FUZZ_CHECK(node.phase() != app::NodePhase::kFailed || first != app::FaultCode::kNone);
    if (!node.active()) sink.terminal = true;
  };

  node.start(now_us);
  for (int i = 0; i < 20000 && node.active() && !(node.phase() == app::NodePhase::kRunning && node.counters().cycles >= 2);
       ++i)
    step();
  SKID_FUZZ_CHECK(node.phase() == app::NodePhase::kRunning);  // the start-up itself must work

  fuzz::RecordReader in(data, size);
  fuzz::Record r;
  while (in.next(r)) {
    switch (r.op) {
      case 0:
      case 1:
      case 2:
      case 3:
        if (node.active()) node.on_frame(r.frame, now_us);
        break;
      case 4:
        robot.on_frame(r.frame, to_node);
        break;
      case 5:
        step();
        break;
      case 6:
        now_us += r.raw_id % 1000000u;
        if (node.active()) node.on_time(now_us);
        break;
      default:
        to_node.frames.clear();
        break;
    }
    check();
  }
  for (int i = 0; i < 200 && node.active(); ++i) {
    step();
    check();
  }
  return 0;
}
