// The in-process firmware-mode wiring of sim::run_scenario (the firmware's ControlNode and the emulated robot on an
// in-memory bus, lock-step, one thread), opened up for the benches: a hook on every frame put on the bus and one
// after every frame the robot handled.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>

#include "app/bus_frame_sink.hpp"
#include "app/control_node.hpp"
#include "app/lockstep_loop.hpp"
#include "app/robot_config.hpp"
#include "bus/in_memory_bus.hpp"
#include "emu/robot_emulator.hpp"
#include "hal/lockstep/lockstep_clock.hpp"
#include "scenario/scenario.hpp"
#include "sim/controller_factory.hpp"

namespace skid::bench {

class LockstepHarness {
 public:
  LockstepHarness(const sim::Scenario& sc, control::ControllerKind kind)
      : layout_(app::bus_layout(sc.robot)),
        config_(app::control_node_config(sc.robot)),
        bus_(clock_),
        fw_ep_(bus_.attach(1024)),
        emu_ep_(bus_.attach(1024)),
        emu_sink_(emu_ep_),
        fw_sink_(fw_ep_),
        robot_(sc, layout_, config_.period_us),
        ctrl_(sim::make_controller(sc, kind)) {
    traj_.init(sc.robot.trajectory);
    node_ = std::make_unique<app::ControlNode>(config_, sc.robot.vehicle, traj_, *ctrl_, fw_sink_);
    bus_.set_wait_hook([this](sim::InMemoryEndpoint& waiter, std::uint64_t) {
      if (&waiter == &fw_ep_) drain_robot();
    });
  }

  /// Called with every frame put on the bus.
  void set_tx_hook(sim::InMemoryBus::TxHook hook) { bus_.set_tx_hook(std::move(hook)); }
  /// Called after the robot handled a frame.
  void set_robot_hook(std::function<void(const emu::RobotEmulator&)> hook) { robot_hook_ = std::move(hook); }

  app::LockstepOutcome run() {
    const app::LockstepOutcome out = app::run_lockstep(*node_, fw_ep_, clock_, 0);
    drain_robot();
    return out;
  }

  app::ControlNode& node() { return *node_; }
  emu::RobotEmulator& robot() { return robot_; }
  const app::ControlNodeConfig& config() const { return config_; }
  const canopen::RobotBusLayout& layout() const { return layout_; }

 private:
  void drain_robot() {
    hal::CanFrame f;
    std::uint64_t ts = 0;
    while (emu_ep_.receive(f, ts)) {
      robot_.on_frame(f, emu_sink_);
      if (robot_hook_) robot_hook_(robot_);
    }
  }

  canopen::RobotBusLayout layout_;
  app::ControlNodeConfig config_;
  hal::LockstepClock clock_;
  sim::InMemoryBus bus_;
  sim::InMemoryEndpoint& fw_ep_;
  sim::InMemoryEndpoint& emu_ep_;
  app::BusFrameSink emu_sink_;
  app::BusFrameSink fw_sink_;
  emu::RobotEmulator robot_;
  std::unique_ptr<control::TrackingController<double>> ctrl_;
  trajectory::AnyTrajectory<double> traj_;
  std::unique_ptr<app::ControlNode> node_;
  std::function<void(const emu::RobotEmulator&)> robot_hook_;
};

}  // namespace skid::bench
