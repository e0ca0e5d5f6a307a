// Host-in-the-loop figures of the in-process lock-step run (skid-sim --mode firmware): control cycles per
// wall second, frames and worst-case bits per cycle counted on the in-memory bus during the run, and the
// bus load they mean on a 1 Mbit/s bus next to the budget of canopen::bus_load(). No thresholds.
//   hil_lockstep_bench [SCENARIO_FILE] [--rate-hz HZ]   (default scenarios/paper-poly.yaml)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "app/bus_frame_sink.hpp"
#include "app/control_node.hpp"
#include "app/lockstep_loop.hpp"
#include "bus/in_memory_bus.hpp"
#include "canopen/bus_load.hpp"
#include "emu/robot_emulator.hpp"
#include "hal/lockstep/lockstep_clock.hpp"
#include "scenario/scenario_parser.hpp"
#include "sim/controller_factory.hpp"
#include "app/robot_config.hpp"

using namespace skid;

namespace {

struct Counts {
  std::uint64_t frames = 0, bits = 0, heartbeat_frames = 0, heartbeat_bits = 0;
};

struct Snapshot final : app::CycleObserver {
  const Counts* live = nullptr;
  Counts at_start, at_end;
  void on_cycle(const app::CycleRecord& r) override {
    if (r.k == 0) at_start = *live;
    if (r.final) at_end = *live;
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string file = SKID_SOURCE_DIR "/scenarios/paper-poly.yaml";
  double rate = 0;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--rate-hz") == 0 && i + 1 < argc) rate = std::atof(argv[++i]);
    else file = argv[i];
  }
  sim::Scenario sc = sim::load_scenario(file);
  if (rate > 0) sc.robot.timing.rate_hz = rate;
  const canopen::RobotBusLayout layout = app::bus_layout(sc.robot);
  const app::ControlNodeConfig config = app::control_node_config(sc.robot);
  const canopen::BusLoadReport budget = canopen::bus_load(layout, sc.robot.timing.rate_hz, static_cast<double>(sc.robot.can.bitrate_bps));
  std::printf("%s at %.0f Hz, %.1f s (%llu cycles), in-process lock-step (ControlNode + RobotEmulator, in-memory bus)\n",
              sc.robot.name, sc.robot.timing.rate_hz, sc.robot.duration_s, static_cast<unsigned long long>(config.cycles));
  std::printf("budget (canopen::bus_load): %.2f frames/cycle, %.0f bits/cycle, load %.2f %% (%.2f %% with heartbeats)\n",
              budget.frames_per_cycle, budget.bits_per_cycle, 100 * budget.cyclic_load, 100 * budget.total_load);
  for (auto kind : {control::ControllerKind::kIol, control::ControllerKind::kDfl, control::ControllerKind::kBackstepping}) {
    auto ctrl = sim::make_controller(sc, kind);
    trajectory::AnyTrajectory<double> traj;
    traj.init(sc.robot.trajectory);
    hal::LockstepClock clock;
    sim::InMemoryBus bus(clock);
    sim::InMemoryEndpoint& fw_ep = bus.attach(1024);
    sim::InMemoryEndpoint& emu_ep = bus.attach(1024);
    app::BusFrameSink emu_sink(emu_ep);
    emu::RobotEmulator robot(sc, layout, config.period_us);
    Counts live;
    bus.set_tx_hook([&](const hal::CanFrame& f, std::uint64_t, std::size_t) {
      const std::uint32_t bits = canopen::worst_case_frame_bits(f.dlc);
      ++live.frames;
      live.bits += bits;
      if (f.identifier() >= 0x701 && f.identifier() <= 0x77F) {
        ++live.heartbeat_frames;
        live.heartbeat_bits += bits;
      }
    });
    bus.set_wait_hook([&](sim::InMemoryEndpoint& waiter, std::uint64_t) {
      if (&waiter != &fw_ep) return;
      hal::CanFrame f;
      std::uint64_t ts = 0;
      while (emu_ep.receive(f, ts)) robot.on_frame(f, emu_sink);
    });
    app::BusFrameSink fw_sink(fw_ep);
    app::ControlNode node(config, sc.robot.vehicle, traj, *ctrl, fw_sink);
    Snapshot snap;
    snap.live = &live;
    node.set_observer(&snap);
    const auto t0 = std::chrono::steady_clock::now();
    const app::LockstepOutcome out = app::run_lockstep(node, fw_ep, clock, 0);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double n = static_cast<double>(config.cycles);
    const double frames = static_cast<double>(snap.at_end.frames - snap.at_start.frames - (snap.at_end.heartbeat_frames - snap.at_start.heartbeat_frames)) / n;
    const double bits = static_cast<double>(snap.at_end.bits - snap.at_start.bits - (snap.at_end.heartbeat_bits - snap.at_start.heartbeat_bits)) / n;
    const double hb_bps = static_cast<double>(snap.at_end.heartbeat_bits - snap.at_start.heartbeat_bits) / sc.robot.duration_s;
    std::printf("  %-13s %s: %.0f cycles/s (%.1fx real time, %.3f s wall); counted %.2f frames/cycle, %.0f bits/cycle, "
                "load %.2f %% (%.2f %% with %.0f bit/s heartbeats)\n",
                control::to_string(kind), out == app::LockstepOutcome::kFinished ? "finished" : "FAILED", n / wall,
                sc.robot.duration_s / wall, wall, frames, bits, 100 * bits * sc.robot.timing.rate_hz / 1e6,
                100 * (bits * sc.robot.timing.rate_hz + hb_bps) / 1e6, hb_bps);
  }
  return 0;
}
