// skid-fw: the firmware's control node on Linux + SocketCAN. On the robot it drives the CiA 402 drives
// on can0 in real time; on a PC it runs against skid-plant over vcan in lock-step (docs/hil.md).
//
//   skid-fw ROBOT_FILE [--iface NAME] [--controller iol|dfl|backstepping] [--mode lockstep|realtime]
//           [--out DIR] [--rt-priority N] [--cpu N] [--node-ids 1,2,3,4,16] [--watchdog-s 5]
//           [--max-missing N] [--heartbeat-timeout-ms MS]
// ROBOT_FILE is the robot configuration (docs/robot-config.md; `skid-sim robot-config SCENARIO` writes the
// one of a scenario). --iface, --controller, --node-ids, --max-missing and --heartbeat-timeout-ms override
// its can.interface, controllers.active, can.*_node_id(s), supervisor.max_missing_cycles and
// supervisor.heartbeat_timeout_ms.
//
// Start-up (this file) may allocate: the robot file is read, the controllers built, the CSV file opened. The
// loop itself is app::run_lockstep (lock-step) or the real-time loop below.
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/control_node.hpp"
#include "app/controller_set.hpp"
#include "app/lockstep_loop.hpp"
#include "app/robot_config.hpp"
#include "canopen/robot_bus_layout.hpp"
#include "config_file/param_text.hpp"
#include "config_file/robot_file.hpp"
#include "csv/control_log.hpp"
#include "csv/csv_file.hpp"
#include "hal/linux/posix_clock.hpp"
#include "hal/linux/realtime.hpp"
#include "hal/linux/socketcan_bus.hpp"
#include "hal/lockstep/lockstep_clock.hpp"

namespace {

using namespace skid;

constexpr const char* kUsage =
    "usage: skid-fw ROBOT_FILE [--iface NAME] [--controller iol|dfl|backstepping] [--mode lockstep|realtime]\n"
    "               [--out DIR] [--rt-priority N] [--cpu N] [--node-ids D1,D2,D3,D4,LOC] [--watchdog-s S]\n"
    "               [--max-missing N] [--heartbeat-timeout-ms MS]\n";

int usage_error(const std::string& msg) {
  std::fprintf(stderr, "skid-fw: %s\n%s", msg.c_str(), kUsage);
  return 2;
}

/// Records when SYNC and targets leave (real-time statistics).
class TimedSink final : public canopen::FrameSink {
 public:
  TimedSink(hal::CanBus& bus, const hal::Clock& clock, std::uint32_t sync_id, std::uint32_t target_id)
      : bus_(bus), clock_(clock), sync_id_(sync_id), target_id_(target_id) {}
  void send(const hal::CanFrame& f) override {
    if (f.identifier() == sync_id_) sync_sent_us = clock_.now_us(), sync_sent = true;
    if (f.identifier() == target_id_) target_sent_us = clock_.now_us(), target_sent = true;
    if (bus_.send(f, UINT64_MAX) != hal::CanSendResult::kQueued) ++refused;
  }
  std::uint64_t sync_sent_us = 0, target_sent_us = 0, refused = 0;
  bool sync_sent = false, target_sent = false;

 private:
  hal::CanBus& bus_;
  const hal::Clock& clock_;
  std::uint32_t sync_id_, target_id_;
};

double percentile(std::vector<std::int64_t> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t i = static_cast<std::size_t>(std::llround(p / 100.0 * static_cast<double>(v.size() - 1)));
  return static_cast<double>(v[i]);
}

void print_stats(const char* what, const std::vector<std::int64_t>& v) {
  if (v.empty()) {
    std::printf("  %-26s no samples\n", what);
    return;
  }
  std::printf("  %-26s n %zu  min %.0f  p50 %.0f  p90 %.0f  p99 %.0f  p99.9 %.0f  max %.0f us\n", what, v.size(),
              percentile(v, 0), percentile(v, 50), percentile(v, 90), percentile(v, 99), percentile(v, 99.9),
              percentile(v, 100));
}

int run(int argc, char** argv) {
  std::string file, iface, controller, mode = "lockstep", out, node_ids;
  int rt_priority = 0, cpu = -1, max_missing = 0, heartbeat_timeout_ms = 0;
  double watchdog_s = 5.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(std::string(name) + " needs a value");
      return argv[++i];
    };
    // An integer option within [lo, hi]; anything else is a usage error naming the option and the range.
    auto integer = [&](const char* name, long lo, long hi) -> int {
      const std::string v = value(name);
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n < lo || n > hi)
        throw std::runtime_error(std::string(name) + " must be an integer in [" + std::to_string(lo) + ", " +
                                 std::to_string(hi) + "] (got '" + v + "')");
      return static_cast<int>(n);
    };
    if (a == "--iface") iface = value("--iface");
    else if (a == "--controller") controller = value("--controller");
    else if (a == "--mode") mode = value("--mode");
    else if (a == "--out") out = value("--out");
    else if (a == "--rt-priority") rt_priority = integer("--rt-priority", 0, 99);
    else if (a == "--cpu") cpu = integer("--cpu", 0, 1023);
    else if (a == "--node-ids") node_ids = value("--node-ids");
    else if (a == "--max-missing") max_missing = integer("--max-missing", 1, 1000000);
    else if (a == "--heartbeat-timeout-ms") heartbeat_timeout_ms = integer("--heartbeat-timeout-ms", 1, 65535);
    else if (a == "--watchdog-s") watchdog_s = std::stod(value("--watchdog-s"));
    else if (a == "-h" || a == "--help") {
      std::printf("%s", kUsage);
      return 0;
    } else if (!a.empty() && a[0] == '-') return usage_error("unknown option " + a);
    else if (file.empty()) file = a;
    else return usage_error("more than one robot file given");
  }
  if (file.empty()) return usage_error("missing ROBOT_FILE");
  if (mode != "lockstep" && mode != "realtime") return usage_error("--mode must be lockstep or realtime");
  if (!(watchdog_s > 0)) return usage_error("--watchdog-s must be > 0");

  app::RobotConfig robot;
  try {
    robot = config_file::load_robot_config(file);
  } catch (const config_file::ConfigFileError& e) {
    std::fprintf(stderr, "skid-fw: %s\n", e.what());
    if (std::strstr(e.what(), ": unknown key") != nullptr)
      std::fprintf(stderr, "skid-fw: ROBOT_FILE is a robot file (docs/robot-config.md); `skid-sim robot-config "
                           "SCENARIO --out FILE` writes the one of a simulator scenario\n");
    return 2;
  }
  // Command-line overrides of the file's keys; the result is checked whole again.
  if (!controller.empty() && !control::parse_controller_kind(controller.c_str(), robot.controllers.active))
    return usage_error("--controller must be iol, dfl or backstepping (got '" + controller + "')");
  const config::ParamRef interface = config::find_param(robot, "can.interface");
  if (!iface.empty() && !interface.param->set_text(interface.owner, iface.data(), iface.size()))
    return usage_error("--iface: an interface name has at most " + std::to_string(app::kInterfaceNameCapacity - 1) +
                       " characters (got '" + iface + "')");
  if (!node_ids.empty() && !config_file::parse_node_ids(node_ids, robot.can))
    return usage_error("--node-ids must be five node IDs 1..127: drives 1..4, localization (got '" + node_ids + "')");
  if (heartbeat_timeout_ms > 0) robot.supervisor.heartbeat_timeout_ms = static_cast<std::uint16_t>(heartbeat_timeout_ms);
  if (max_missing > 0) robot.supervisor.max_missing_cycles = static_cast<std::uint32_t>(max_missing);
  if (const config::ConfigError e = robot.check(); !e.ok()) {
    std::fprintf(stderr, "skid-fw: %s with the command-line options: %s must be %s\n", file.c_str(),
                 config_file::error_path(e).c_str(), e.allowed);
    return 2;
  }
  const control::ControllerKind kind = robot.controllers.active;
  iface = robot.can.interface;
  const canopen::RobotBusLayout layout = app::bus_layout(robot);
  const app::ControlNodeConfig config = app::control_node_config(robot);
  if (const config::ConfigError e = config.check(); !e.ok()) {
    std::fprintf(stderr, "skid-fw: invalid control node configuration: %s must be %s\n",
                 config_file::error_path(e).c_str(), e.allowed);
    return 2;
  }
  const canopen::BusLoadReport load =
      canopen::bus_load(layout, robot.timing.rate_hz, static_cast<double>(robot.can.bitrate_bps));
  std::printf("skid-fw: %s: bus load %.1f %% of %.0f kbit/s at %.0f Hz (%.1f %% with the heartbeats)\n", file.c_str(),
              100.0 * load.cyclic_load, load.bitrate_bps * 1e-3, load.rate_hz, 100.0 * load.total_load);
  app::ControllerSet controllers(robot.controller_model(), robot.controllers);
  control::TrackingController<double>* ctrl = &controllers.get(kind);
  trajectory::AnyTrajectory<double> traj;
  if (const config::ConfigError e = traj.init(robot.trajectory); !e.ok()) {
    std::fprintf(stderr, "skid-fw: %s: %s must be %s\n", file.c_str(),
                 config_file::error_path(e.in_section("trajectory")).c_str(), e.allowed);
    return 2;
  }

  csv::File csv;
  std::string csv_path;
  if (!out.empty()) {
    if (::mkdir(out.c_str(), 0755) != 0 && errno != EEXIST) {
      std::fprintf(stderr, "skid-fw: cannot create %s: %s\n", out.c_str(), std::strerror(errno));
      return 1;
    }
    csv_path = out + "/" + robot.name + "_" + control::to_string(kind) + "_firmware.control.csv";
    if (!csv.open(csv_path)) {
      std::fprintf(stderr, "skid-fw: %s: %s\n", csv_path.c_str(), std::strerror(errno));
      return 1;
    }
    csv::write_control_header(csv);
  }
  csv::ControlLog logger(robot.vehicle, csv, app::log_every_cycles(robot));

  const bool realtime = mode == "realtime";
  if (realtime) {
    hal::RealtimeConfig rc;
    rc.fifo_priority = rt_priority;
    if (cpu >= 0) rc.cpus = {cpu};
    rc.lock_memory = rt_priority > 0;
    if (const config::ConfigError e = rc.check(); !e.ok()) return usage_error(std::string(e.field) + " must be " + e.allowed);
    const std::string err = hal::apply_realtime(rc);
    if (!err.empty()) {
      std::fprintf(stderr, "skid-fw: real-time set-up failed: %s\n", err.c_str());
      return 1;
    }
  }

  hal::PosixClock posix;
  hal::LockstepClock lockstep;
  hal::Clock& clock = realtime ? static_cast<hal::Clock&>(posix) : static_cast<hal::Clock&>(lockstep);
  hal::SocketCanOptions opt;
  opt.timestamps = realtime ? hal::SocketCanOptions::Timestamps::kKernel : hal::SocketCanOptions::Timestamps::kClock;
  opt.receive_buffer_bytes = 1 << 20;
  auto opened = hal::SocketCanBus::open(iface, {}, clock, opt);
  if (!opened) {
    std::fprintf(stderr, "skid-fw: %s\n", opened.error.c_str());
    return 1;
  }
  hal::SocketCanBus& bus = *opened.bus;
  TimedSink sink(bus, clock, layout.sync_cob_id, layout.target_cob_id);
  app::ControlNode node(config, robot.vehicle, traj, *ctrl, sink);
  if (!out.empty()) node.set_observer(&logger);

  std::printf("skid-fw: %s, %s, %s on %s, %.0f Hz, %llu cycles\n", robot.name, control::to_string(kind),
              mode.c_str(), iface.c_str(), 1e6 / config.period_us, static_cast<unsigned long long>(config.cycles));
  std::fflush(stdout);

  const auto wall_start = std::chrono::steady_clock::now();
  app::LockstepOutcome outcome = app::LockstepOutcome::kFinished;
  std::vector<std::int64_t> jitter, latency;
  std::uint64_t overruns = 0;
  if (!realtime) {
    outcome = app::run_lockstep(node, bus, lockstep, static_cast<std::uint64_t>(watchdog_s * 1e6));
  } else {
    jitter.reserve(config.cycles + 1024);
    latency.reserve(config.cycles + 1024);
    node.start(clock.now_us());
    std::uint64_t last_sync = 0;
    while (node.active()) {
      const std::uint64_t due = node.next_deadline_us();
      for (;;) {
        hal::CanFrame f;
        std::uint64_t ts = 0;
        while (node.active() && bus.receive(f, ts)) {
          sink.target_sent = false;
          node.on_frame(f, clock.now_us());
          if (sink.target_sent) {
            const auto l = static_cast<std::int64_t>(sink.target_sent_us - last_sync);
            latency.push_back(l);
            if (l > static_cast<std::int64_t>(config.period_us)) ++overruns;
          }
        }
        const std::uint64_t now = clock.now_us();
        if (!node.active() || now >= due) break;
        bus.wait_receive(due - now);  // ppoll() until a frame or the deadline
      }
      if (!node.active()) break;
      sink.sync_sent = false;
      node.on_time(clock.now_us());
      if (sink.sync_sent) {
        jitter.push_back(static_cast<std::int64_t>(sink.sync_sent_us) - static_cast<std::int64_t>(due));
        last_sync = sink.sync_sent_us;
      }
    }
    outcome = node.phase() == app::NodePhase::kFinished ? app::LockstepOutcome::kFinished : app::LockstepOutcome::kNodeFailed;
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (!out.empty() && !csv.close()) {
    std::fprintf(stderr, "skid-fw: %s: write error\n", csv_path.c_str());
    return 1;
  }

  const app::NodeCounters& c = node.counters();
  std::printf("skid-fw: %s after %llu cycles (%llu SYNC); peak |F1| %.1f N  |F2| %.1f N m\n",
              app::to_string(node.phase()), static_cast<unsigned long long>(c.cycles),
              static_cast<unsigned long long>(c.syncs_sent), logger.peak_abs_F1_n(), logger.peak_abs_F2_nm());
  std::printf("skid-fw: late feedback %llu, missing feedback %llu, EMCY %llu, heartbeat timeouts %llu, torque clamps %llu\n",
              static_cast<unsigned long long>(c.late_feedback), static_cast<unsigned long long>(c.missing_feedback),
              static_cast<unsigned long long>(c.emcy), static_cast<unsigned long long>(c.heartbeat_timeouts),
              static_cast<unsigned long long>(c.torque_clamps));
  const hal::CanStatistics& bs = bus.statistics();
  const double per_cycle = c.cycles > 0 ? 1.0 / static_cast<double>(c.cycles) : 0.0;
  std::printf("skid-fw: wall time %.3f s, %.0f cycles/s; frames sent %llu, received %llu (%.2f + %.2f per cycle)\n",
              wall_s, wall_s > 0 ? static_cast<double>(c.cycles) / wall_s : 0.0,
              static_cast<unsigned long long>(bs.tx_frames), static_cast<unsigned long long>(bs.rx_frames),
              static_cast<double>(bs.tx_frames) * per_cycle, static_cast<double>(bs.rx_frames) * per_cycle);
  if (realtime) {
    std::printf("skid-fw: real-time statistics (period %u us):\n", config.period_us);
    print_stats("SYNC period jitter", jitter);
    print_stats("cycle latency SYNC->targets", latency);
    std::printf("  overruns (latency > T) %llu, SYNC periods skipped %llu, bus tx refused %llu\n",
                static_cast<unsigned long long>(overruns), static_cast<unsigned long long>(node.sync().missed()),
                static_cast<unsigned long long>(sink.refused));
  }
  std::fflush(stdout);
  switch (outcome) {
    case app::LockstepOutcome::kFinished: return 0;
    case app::LockstepOutcome::kNodeFailed:
      std::fprintf(stderr, "skid-fw: failed: %s\n", node.reason());
      return 3;
    case app::LockstepOutcome::kPeerSilent:
      std::fprintf(stderr,
                   "skid-fw: no frame from the bus for %.1f s while %s (is skid-plant running on %s?)\n", watchdog_s,
                   node.phase() == app::NodePhase::kStartup ? canopen::to_string(node.startup().phase()) : "waiting for feedback",
                   iface.c_str());
      return 4;
  }
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skid-fw: %s\n", e.what());
    return 2;
  }
}
