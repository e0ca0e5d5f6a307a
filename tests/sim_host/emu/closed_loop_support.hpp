// The firmware's control node and the emulated robot (with the scenario's fault injection) on the in-memory bus,
// lock step, as skid-sim --mode firmware runs them, for tests that look inside: the node's supervisor, its cycle
// records, the plant during the stop, the injector's counts.
#pragma once

#include <memory>
#include <vector>

#include "app/bus_frame_sink.hpp"
#include "app/control_node.hpp"
#include "app/lockstep_loop.hpp"
#include "app/robot_config.hpp"
#include "bus/in_memory_bus.hpp"
#include "emu/fault_injector.hpp"
#include "emu/robot_emulator.hpp"
#include "hal/lockstep/lockstep_clock.hpp"
#include "sim/controller_factory.hpp"
#include "trajectory/any_trajectory.hpp"

namespace skid::test {

struct ClosedLoop final : app::CycleObserver, emu::PlantObserver, app::SupervisorObserver {
  emu::PlantSample last_run;              ///< the plant at the run's last logged period
  std::vector<emu::PlantSample> stop;     ///< the plant after the run's end (the stop)
  std::vector<app::CycleRecord> cycles;   ///< every control cycle
  std::vector<app::SupervisorEvent> events;
  app::LockstepOutcome outcome = app::LockstepOutcome::kNodeFailed;
  app::FaultRecord first_fault;
  app::NodeCounters counters;
  emu::InjectionCounts injected;
  bool decel_timed_out = true;
  std::uint64_t began_us = 0, wait_began_us = 0;
  double final_targets_nm[4] = {1, 1, 1, 1};
  std::uint64_t latched = 0;

  void on_plant_sample(const emu::PlantSample& s) override { last_run = s; }
  void on_stop_sample(const emu::PlantSample& s) override { stop.push_back(s); }
  void on_cycle(const app::CycleRecord& r) override { cycles.push_back(r); }
  void on_supervisor_event(const app::SupervisorEvent& e) override { events.push_back(e); }

  void run(const sim::Scenario& sc, control::ControllerKind kind = control::ControllerKind::kIol) {
    auto ctrl = sim::make_controller(sc, kind);
    trajectory::AnyTrajectory<double> traj;
    if (!traj.init(sc.robot.trajectory).ok()) return;
    const canopen::RobotBusLayout layout = app::bus_layout(sc.robot);
    const app::ControlNodeConfig config = app::control_node_config(sc.robot);
    hal::LockstepClock clock;
    sim::InMemoryBus bus(clock);
    sim::InMemoryEndpoint& fw_ep = bus.attach(1024);
    sim::InMemoryEndpoint& emu_ep = bus.attach(1024);
    app::BusFrameSink emu_sink(emu_ep);
    emu::RobotEmulator robot(sc, layout, config.period_us);
    emu::FaultInjector faults(sc.faults, config.period_us, layout.sync_cob_id, emu_sink);
    auto drain = [&] {
      hal::CanFrame f;
      std::uint64_t ts = 0;
      while (emu_ep.receive(f, ts)) faults.deliver(f, robot);
    };
    bus.set_wait_hook([&](sim::InMemoryEndpoint& w, std::uint64_t) {
      if (&w == &fw_ep) drain();
    });
    app::BusFrameSink fw_sink(fw_ep);
    app::ControlNode node(config, sc.robot.vehicle, traj, *ctrl, fw_sink);
    node.set_observer(this);
    node.set_supervisor_observer(this);
    robot.set_observer(this);
    outcome = app::run_lockstep(node, fw_ep, clock, 0);
    drain();
    first_fault = node.supervisor().first_fault();
    latched = node.supervisor().latched_mask();
    counters = node.counters();
    injected = faults.counts();
    decel_timed_out = node.stop_sequence().decel_timed_out();
    began_us = node.stop_sequence().began_us();
    wait_began_us = node.stop_sequence().wait_began_us();
    for (int w = 0; w < 4; ++w) final_targets_nm[w] = robot.drive(w).torque_target_nm();
  }
};

}  // namespace skid::test
