// skid-plant: the emulated robot seen from the bus (four CiA 402 drives, the localization node and the
// plant), for the host-in-the-loop runs against skid-fw (docs/hil.md).
//
//   skid-plant SCENARIO_FILE [--iface NAME (default: the scenario's can.interface)] [--controller iol|dfl|backstepping] [--out DIR]
//              [--exit-on-stop] [--idle-timeout-s S] [--ready-file PATH] [--node-ids 1,2,3,4,16] [--realtime]
//              [--master-silence-s S]
//
// Writes <DIR>/<scenario>_<controller>_firmware.plant.csv (the controller only names the file) and
// prints the run summary. The emulator is driven by the frames alone (its time is the SYNC count x T),
// so it runs unchanged against a lock-step or a real-time skid-fw; with --realtime the nodes' own time
// (heartbeats, the drives' heartbeat consumer of the master, the target deadline, the SYNC window) runs on
// CLOCK_MONOTONIC instead (a real-time skid-fw may skip SYNC periods, which would slow SYNC-count
// heartbeats down below the firmware's 250 ms timeout), checked every 10 ms.
//
// A firmware that dies in lock-step leaves the bus silent and SYNC-count time standing still: after
// --master-silence-s S of wall time without a frame (default: the drives' consumer time of the master,
// 0x1016, as the firmware configured it), the nodes' time runs on by the silence's length, so the drives'
// heartbeat consumer (and target deadline) expire as on the robot. A lock-step run on a host that stalls for
// longer than S would stop the drives the same way: tests on loaded hosts pass a larger S.
//
// Whenever a drive stops applying torque, a line says when and why (the drive's reason: the master's
// heartbeat lost, the target deadline, a controlword, NMT), with the node time and CLOCK_MONOTONIC.
#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <stdexcept>
#include <string>

#include "app/bus_frame_sink.hpp"
#include "apps/firmware_csv.hpp"
#include "emu/fault_injector.hpp"
#include "emu/robot_emulator.hpp"
#include "hal/linux/posix_clock.hpp"
#include "hal/linux/socketcan_bus.hpp"
#include "scenario/scenario_parser.hpp"
#include "app/robot_config.hpp"
#include "cli/cli_options.hpp"
#include "config_file/param_text.hpp"
#include "config_file/robot_file.hpp"

namespace {

using namespace skid;

constexpr const char* kUsage =
    "usage: skid-plant SCENARIO_FILE [--iface NAME] [--controller iol|dfl|backstepping] [--out DIR]\n"
    "                  [--exit-on-stop] [--idle-timeout-s S] [--ready-file PATH] [--node-ids D1,D2,D3,D4,LOC]\n"
    "                  [--realtime]   (the nodes' time on CLOCK_MONOTONIC, for skid-fw --mode realtime)\n"
    "                  [--master-silence-s S]   (lock-step: silence after which the nodes' time runs on)\n";

int usage_error(const std::string& msg) {
  std::fprintf(stderr, "skid-plant: %s\n%s", msg.c_str(), kUsage);
  return 2;
}

double monotonic_s() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Prints the torque-off events the drives recorded since the last call.
void print_torque_events(emu::RobotEmulator& robot, std::size_t printed[canopen::kWheelCount]) {
  for (int w = 0; w < canopen::kWheelCount; ++w) {
    const auto& events = robot.drive(w).torque_events();
    for (; printed[w] < events.size(); ++printed[w]) {
      const emu::TorqueOffEvent& e = events[printed[w]];
      std::printf("skid-plant: drive of wheel %d (node %u): torque off at node time %.6f s (mono %.6f s): %s",
                  w + 1, static_cast<unsigned>(robot.drive(w).node()), static_cast<double>(e.time_us) * 1e-6,
                  monotonic_s(), emu::to_string(e.reason));
      if (e.reason == emu::TorqueOffReason::kMasterHeartbeatLost || e.reason == emu::TorqueOffReason::kTargetDeadline)
        std::printf(", 0x6007 = %d, deadline %.6f s", static_cast<int>(e.abort_option),
                    static_cast<double>(e.deadline_us) * 1e-6);
      if (e.master_heartbeat_seen)
        std::printf(", %.1f ms after the master's last heartbeat (consumer time %u ms)",
                    static_cast<double>(e.time_us - e.last_master_heartbeat_us) * 1e-3,
                    static_cast<unsigned>(robot.drive(w).consumer_time_ms()));
      std::printf("; now %s\n", canopen::to_string(e.state));
    }
  }
  std::fflush(stdout);
}

int run(int argc, char** argv) {
  std::string file, iface, controller, out, ready_file, node_ids;
  bool exit_on_stop = false, wall_heartbeats = false;
  double idle_s = 0, silence_s = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) { return cli::option_value(argc, argv, i, name); };
    if (a == "--iface") iface = value("--iface");
    else if (a == "--controller") controller = value("--controller");
    else if (a == "--out") out = cli::nonempty_option(a, value("--out"));
    else if (a == "--exit-on-stop") exit_on_stop = true;
    else if (a == "--realtime") wall_heartbeats = true;
    else if (a == "--idle-timeout-s") idle_s = cli::number_option(a, value("--idle-timeout-s"), config::interval("(0, 86400]"));
    else if (a == "--ready-file") ready_file = cli::nonempty_option(a, value("--ready-file"));
    else if (a == "--master-silence-s") silence_s = cli::number_option(a, value("--master-silence-s"), config::interval("(0, 86400]"));
    else if (a == "--node-ids") node_ids = value("--node-ids");
    else if (a == "-h" || a == "--help") {
      std::printf("%s", kUsage);
      return 0;
    } else if (!a.empty() && a[0] == '-') return usage_error("unknown option " + a);
    else if (file.empty()) file = a;
    else return usage_error("more than one scenario file given");
  }
  if (file.empty()) return usage_error("missing SCENARIO_FILE");
  control::ControllerKind kind = control::ControllerKind::kIol;  // names the CSV file only
  if (!controller.empty() && !control::parse_controller_kind(controller.c_str(), kind))
    return usage_error("--controller must be iol, dfl or backstepping (got '" + controller + "')");

  sim::Scenario sc;
  try {
    sc = sim::load_scenario(file);
  } catch (const sim::ScenarioError& e) {
    std::fprintf(stderr, "skid-plant: %s\n", e.what());
    return 2;
  }
  if (!node_ids.empty() && !config_file::parse_node_ids(node_ids, sc.robot.can))
    return usage_error("--node-ids must be five node IDs 1..127: drives 1..4, localization (got '" + node_ids + "')");
  if (const config::ConfigError e = sc.robot.can.check(); !e.ok())
    return usage_error("--node-ids: " + config_file::error_path(e.in_section("can")) + " must be " + e.allowed);
  if (iface.empty()) iface = sc.robot.can.interface;
  const canopen::RobotBusLayout layout = app::bus_layout(sc.robot);
  emu::RobotEmulator robot(sc, layout, sc.robot.timing.period_us());

  csv::File csv;
  sim::PlantCsvObserver logger(csv);
  std::string csv_path;
  if (!out.empty()) {
    if (::mkdir(out.c_str(), 0755) != 0 && errno != EEXIST) {
      std::fprintf(stderr, "skid-plant: cannot create %s: %s\n", out.c_str(), std::strerror(errno));
      return 1;
    }
    csv_path = out + "/" + sc.robot.name + "_" + control::to_string(kind) + "_firmware.plant.csv";
    if (!csv.open(csv_path)) {
      std::fprintf(stderr, "skid-plant: %s: %s\n", csv_path.c_str(), std::strerror(errno));
      return 1;
    }
    sim::write_plant_header(csv);
    robot.set_observer(&logger);
  }

  hal::PosixClock clock;
  hal::SocketCanOptions opt;
  opt.receive_buffer_bytes = 1 << 20;
  auto opened = hal::SocketCanBus::open(iface, {}, clock, opt);
  if (!opened) {
    std::fprintf(stderr, "skid-plant: %s\n", opened.error.c_str());
    return 1;
  }
  hal::SocketCanBus& bus = *opened.bus;
  app::BusFrameSink bus_sink(bus);
  emu::FaultInjector sink(sc.faults, sc.robot.timing.period_us(), layout.sync_cob_id, bus_sink);  // faults:
  if (wall_heartbeats) robot.set_node_clock(&clock);
  if (!(silence_s >= 0)) return usage_error("--master-silence-s must be >= 0");
  std::printf("skid-plant: %s listening on %s\n", sc.robot.name, iface.c_str());
  std::fflush(stdout);
  if (!ready_file.empty()) std::ofstream(ready_file) << "ready\n";

  std::uint64_t frames = 0, last_rx_us = clock.now_us();
  std::size_t printed[canopen::kWheelCount] = {0, 0, 0, 0};
  int rc = 0;
  while (!(exit_on_stop && robot.stopped_after_run())) {
    // Lock-step: the silence after which the nodes' time runs on (0: the drives' consumer time of the master).
    const std::uint64_t silence_us =
        silence_s > 0 ? static_cast<std::uint64_t>(silence_s * 1e6) : robot.master_consumer_time_us();
    std::uint64_t wait_us = idle_s > 0 ? static_cast<std::uint64_t>(idle_s * 1e6) : 1000000u;
    if (wall_heartbeats || (silence_us > 0 && robot.started())) wait_us = 10000u;
    robot.poll(sink);
    print_torque_events(robot, printed);
    if (!bus.wait_receive(wait_us)) {
      const std::uint64_t silent_us = clock.now_us() - last_rx_us;
      if (!wall_heartbeats && silence_us > 0 && silent_us >= silence_us) {
        robot.on_silence(silent_us, sink);
        print_torque_events(robot, printed);
      }
      if (idle_s > 0 && static_cast<double>(silent_us) >= idle_s * 1e6) {
        std::fprintf(stderr, "skid-plant: no frame on %s for %.1f s, giving up\n", iface.c_str(), idle_s);
        rc = 4;
        break;
      }
      continue;
    }
    hal::CanFrame f;
    std::uint64_t ts = 0;
    last_rx_us = clock.now_us();
    while (bus.receive(f, ts)) {
      ++frames;
      sink.deliver(f, robot);
    }
    print_torque_events(robot, printed);
  }
  if (!out.empty() && !csv.close()) {
    std::fprintf(stderr, "skid-plant: %s: write error\n", csv_path.c_str());
    return 1;
  }
  const emu::EmulatorResult r = robot.result();
  std::printf("%-18s %-13s %-8s ", sc.robot.name, control::to_string(kind), "firmware");
  if (r.completed)
    std::printf("RMS p~x %.4f m  p~y %.4f m  p~theta %.4f rad  (%llu SYNC, %llu frames received)\n", r.rms[0], r.rms[1],
                r.rms[2], static_cast<unsigned long long>(robot.syncs()), static_cast<unsigned long long>(frames));
  else
    std::printf("STOPPED: %s\n", r.diverged ? r.failure.c_str() : (r.started ? "run not completed" : "run never started"));
  if (rc == 0 && !r.completed) rc = 3;
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const cli::OptionError& e) {
    return usage_error(e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skid-plant: %s\n", e.what());
    return 2;
  }
}
