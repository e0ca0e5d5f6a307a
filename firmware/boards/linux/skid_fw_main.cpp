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
// loop itself is app::run_lockstep (lock-step) or app::run_realtime.
//
// SIGINT and SIGTERM stop the robot: the handler only sets a flag (async-signal-safe), the loop sees it at its
// next iteration (a signal also ends a wait on the socket early) and the node makes a controlled stop: the
// final record at the next complete feedback, zero targets and quick stop, the drives' confirmation, NMT
// stop; the CSV is complete and flushed, its last row the stop; exit code 5. A second signal while stopping
// changes nothing (the stop is bounded by supervisor.stop_timeout_ms). SIGKILL cannot be handled: then the
// drives stop on their own (their heartbeat consumer of the master, 0x1016 and 0x6007, and the target RPDO's
// deadline, both configured at start-up).
//
// Exit codes: 0 finished, 2 usage or a bad robot file, 3 the node failed (its first fault printed), 4 the peer
// was silent (lock-step), 5 stopped on SIGINT / SIGTERM (controlled stop completed).
#include <sys/stat.h>

#include <csignal>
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
#include "app/lockstep_period.hpp"
#include "app/realtime_loop.hpp"
#include "app/robot_config.hpp"
#include "app/stop_source.hpp"
#include "canopen/robot_bus_layout.hpp"
#include "cli/cli_options.hpp"
#include "config_file/param_text.hpp"
#include "fault/fault_text.hpp"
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

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

class SignalStop final : public app::StopSource {
 public:
  bool stop_requested() const override { return g_stop_signal != 0; }
};

/// SIGINT / SIGTERM set the flag; no SA_RESTART, so that a blocking wait returns early.
bool install_stop_handlers() {
  struct sigaction sa{};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  return ::sigaction(SIGINT, &sa, nullptr) == 0 && ::sigaction(SIGTERM, &sa, nullptr) == 0;
}

/// Prints the supervisor's log as it happens: every transition, every stopping fault, and the first report of
/// each warning (later ones are counted and summed up at the end). The real-time loop calls it only on these
/// rare events.
class SupervisorLog final : public app::SupervisorObserver {
 public:
  SupervisorLog(const app::ControlNode* node, const canopen::RobotBusLayout& layout, double rate_hz, double bitrate_bps)
      : node_(node), layout_(layout), rate_hz_(rate_hz), bitrate_bps_(bitrate_bps) {}
  void on_supervisor_event(const app::SupervisorEvent& e) override {
    if (e.kind == app::SupervisorEvent::Kind::kTransition) {
      std::printf("skid-fw: supervisor %s -> %s", fault_text::to_string(e.from), fault_text::to_string(e.to));
      if (e.to == app::SupervisorState::kStopping) std::printf(" (%s)", fault_text::to_string(e.cause));
      std::printf("\n");
      if (e.to == app::SupervisorState::kReady) print_target_layout();
    } else if (e.kind == app::SupervisorEvent::Kind::kFault) {
      const int code = static_cast<int>(e.fault.code);
      if (e.fault.reaction == app::Reaction::kWarn && seen_[code]) return;
      seen_[code] = true;
      std::printf("skid-fw: %s: %s\n", e.fault.reaction == app::Reaction::kWarn ? "warning" : "fault",
                  fault_text::describe_with_reaction(e.fault).c_str());
    }
    std::fflush(stdout);
  }

 private:
  void print_target_layout() const {
    const std::uint8_t own = node_->startup().own_target_mask();
    if (own == 0) return;
    std::printf("skid-fw: drives without dummy mapping take their own target RPDO:");
    for (int w = 0; w < canopen::kWheelCount; ++w)
      if ((own >> w) & 1u) std::printf(" wheel %d 0x%03X", w + 1, static_cast<unsigned>(layout_.own_target_cob_id(w)));
    const canopen::BusLoadReport load = canopen::bus_load(layout_, rate_hz_, bitrate_bps_, own);
    std::printf("; bus load %.1f %% of %.0f kbit/s at %.0f Hz (%.1f %% with the heartbeats)\n", 100.0 * load.cyclic_load,
                load.bitrate_bps * 1e-3, load.rate_hz, 100.0 * load.total_load);
  }
  const app::ControlNode* node_;
  canopen::RobotBusLayout layout_;
  double rate_hz_, bitrate_bps_;
  bool seen_[app::kFaultCodeCount] = {};
};

int usage_error(const std::string& msg) {
  std::fprintf(stderr, "skid-fw: %s\n%s", msg.c_str(), kUsage);
  return 2;
}

void print_stats(const char* what, const app::DurationHistogram& h) {
  if (h.count() == 0) {
    std::printf("  %-26s no samples\n", what);
    return;
  }
  const auto us = [&](std::uint32_t per_mille) { return static_cast<unsigned long long>(h.percentile_us(per_mille)); };
  std::printf("  %-26s n %llu  min %llu  p50 %llu  p90 %llu  p99 %llu  p99.9 %llu  max %llu  mean %.1f us\n", what,
              static_cast<unsigned long long>(h.count()), static_cast<unsigned long long>(h.min_us()), us(500), us(900),
              us(990), us(999), static_cast<unsigned long long>(h.max_us()), h.mean_us());
}

int run(int argc, char** argv) {
  std::string file, iface, controller, mode = "lockstep", out, node_ids;
  int rt_priority = 0, cpu = -1, max_missing = 0, heartbeat_timeout_ms = 0;
  double watchdog_s = 5.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) { return cli::option_value(argc, argv, i, name); };
    // An integer option within [lo, hi]; anything else is a usage error naming the option and the range.
    auto integer = [&](const char* name, long lo, long hi) {
      return static_cast<int>(cli::integer_option(name, value(name), lo, hi));
    };
    if (a == "--iface") iface = value("--iface");
    else if (a == "--controller") controller = value("--controller");
    else if (a == "--mode") mode = value("--mode");
    else if (a == "--out") out = cli::nonempty_option("--out", value("--out"));
    else if (a == "--rt-priority") rt_priority = integer("--rt-priority", 0, 99);
    else if (a == "--cpu") cpu = integer("--cpu", 0, 1023);
    else if (a == "--node-ids") node_ids = value("--node-ids");
    else if (a == "--max-missing") max_missing = integer("--max-missing", 1, 1000000);
    else if (a == "--heartbeat-timeout-ms") heartbeat_timeout_ms = integer("--heartbeat-timeout-ms", 1, 65535);
    else if (a == "--watchdog-s") watchdog_s = cli::number_option(a, value("--watchdog-s"), config::interval("(0, 86400]"));
    else if (a == "-h" || a == "--help") {
      std::printf("%s", kUsage);
      return 0;
    } else if (!a.empty() && a[0] == '-') return usage_error("unknown option " + a);
    else if (file.empty()) file = a;
    else return usage_error("more than one robot file given");
  }
  if (file.empty()) return usage_error("missing ROBOT_FILE");
  if (mode != "lockstep" && mode != "realtime") return usage_error("--mode must be lockstep or realtime");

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
  // Kernel receive filters: only the frames the node consumes reach the socket (a flood on any other identifier
  // costs the firmware nothing); in lock-step also the robot side's period-complete frame (app/lockstep_period.hpp).
  hal::CanFilter filters[app::kReceiveFilterCount + 1];
  std::size_t n_filters = app::receive_filters(layout, filters, app::kReceiveFilterCount);
  if (!realtime) filters[n_filters++] = hal::CanFilter::standard(app::kPeriodCompleteCobId);
  auto opened = hal::SocketCanBus::open(iface, std::vector<hal::CanFilter>(filters, filters + n_filters), clock, opt);
  if (!opened) {
    std::fprintf(stderr, "skid-fw: %s\n", opened.error.c_str());
    return 1;
  }
  hal::SocketCanBus& bus = *opened.bus;
  app::BusFrameSink sink(bus);
  app::ControlNode node(config, robot.vehicle, traj, *ctrl, sink);
  if (!out.empty()) node.set_observer(&logger);
  SupervisorLog supervisor_log(&node, layout, robot.timing.rate_hz, static_cast<double>(robot.can.bitrate_bps));
  node.set_supervisor_observer(&supervisor_log);
  if (!install_stop_handlers()) {
    std::fprintf(stderr, "skid-fw: cannot install the SIGINT / SIGTERM handlers: %s\n", std::strerror(errno));
    return 1;
  }
  const SignalStop signal_stop;

  std::printf("skid-fw: %s, %s, %s on %s, %.0f Hz, %llu cycles\n", robot.name, control::to_string(kind),
              mode.c_str(), iface.c_str(), 1e6 / config.period_us, static_cast<unsigned long long>(config.cycles));
  std::fflush(stdout);

  const auto wall_start = std::chrono::steady_clock::now();
  app::LockstepOutcome outcome = app::LockstepOutcome::kFinished;
  app::RealtimeLoopConfig loop_config;
  loop_config.deadline_slack_us = config.period_us / 10;
  app::RealtimeStats rt;
  if (!realtime) {
    outcome = app::run_lockstep(node, bus, lockstep, static_cast<std::uint64_t>(watchdog_s * 1e6), nullptr, &signal_stop);
  } else {
    switch (app::run_realtime(node, bus, clock, loop_config, &rt, &signal_stop)) {
      case app::RealtimeOutcome::kFinished: outcome = app::LockstepOutcome::kFinished; break;
      case app::RealtimeOutcome::kStopped: outcome = app::LockstepOutcome::kStopped; break;
      case app::RealtimeOutcome::kNodeFailed: outcome = app::LockstepOutcome::kNodeFailed; break;
    }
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
  std::printf("skid-fw: late feedback %llu, missing feedback %llu, EMCY %llu (%llu short), heartbeat timeouts %llu, "
              "torque clamps %llu, SYNC periods skipped %llu, master heartbeats %llu\n",
              static_cast<unsigned long long>(c.late_feedback), static_cast<unsigned long long>(c.missing_feedback),
              static_cast<unsigned long long>(c.emcy), static_cast<unsigned long long>(c.short_emcy),
              static_cast<unsigned long long>(c.heartbeat_timeouts), static_cast<unsigned long long>(c.torque_clamps),
              static_cast<unsigned long long>(c.sync_skipped), static_cast<unsigned long long>(c.master_heartbeats));
  std::printf("skid-fw: start-up: %u SDO retries, %u late SDO answers dropped, %zu optional objects skipped\n",
              node.startup().sdo_retries_used(), node.startup().sdo_late_responses(), node.startup().skipped_count());
  {
    const app::Supervisor& sv = node.supervisor();
    std::string warnings;
    for (int i = 1; i < app::kFaultCodeCount; ++i) {
      const auto code = static_cast<app::FaultCode>(i);
      if (sv.count(code) == 0 || app::reaction_of(code) != app::Reaction::kWarn) continue;
      warnings += std::string(warnings.empty() ? "" : ", ") + fault_text::to_string(code) + " " + std::to_string(sv.count(code));
    }
    if (!warnings.empty()) std::printf("skid-fw: warnings: %s\n", warnings.c_str());
    const app::StopSequence& st = node.stop_sequence();
    if (st.done())
      std::printf("skid-fw: stop: %s, drives confirmed %u of %u watched within %.1f ms\n",
                  fault_text::to_string(st.kind()), static_cast<unsigned>(__builtin_popcount(st.confirmed() & st.watched())),
                  static_cast<unsigned>(__builtin_popcount(st.watched())),
                  static_cast<double>(st.ended_us() - st.began_us()) * 1e-3);
  }
  std::printf("skid-fw: bus %s; frames refused %llu (%llu past their deadline), error-passive %llu, bus-off %llu\n",
              hal::to_string(bus.state()), static_cast<unsigned long long>(sink.refused()),
              static_cast<unsigned long long>(sink.timed_out()), static_cast<unsigned long long>(c.error_passive),
              static_cast<unsigned long long>(c.bus_off));
  const hal::CanStatistics& bs = bus.statistics();
  const double per_cycle = c.cycles > 0 ? 1.0 / static_cast<double>(c.cycles) : 0.0;
  std::printf("skid-fw: wall time %.3f s, %.0f cycles/s; frames sent %llu, received %llu (%.2f + %.2f per cycle)\n",
              wall_s, wall_s > 0 ? static_cast<double>(c.cycles) / wall_s : 0.0,
              static_cast<unsigned long long>(bs.tx_frames), static_cast<unsigned long long>(bs.rx_frames),
              static_cast<double>(bs.tx_frames) * per_cycle, static_cast<double>(bs.rx_frames) * per_cycle);
  if (realtime) {
    std::printf("skid-fw: real-time statistics (period %u us; percentiles in bins of %u us):\n", config.period_us,
                rt.sync_jitter.bin_us());
    print_stats("SYNC period jitter", rt.sync_jitter);
    print_stats("cycle latency SYNC->targets", rt.cycle_latency);
    std::printf("  overruns (latency > T) %llu, deadline misses (SYNC > %u us late) %llu, SYNC periods skipped %llu\n",
                static_cast<unsigned long long>(rt.overruns), loop_config.deadline_slack_us,
                static_cast<unsigned long long>(rt.deadline_misses), static_cast<unsigned long long>(node.sync().missed()));
    std::printf("  frames handled %llu, SYNCs sent with frames waiting %llu, frame budgets used up %llu\n",
                static_cast<unsigned long long>(rt.frames), static_cast<unsigned long long>(rt.syncs_with_backlog),
                static_cast<unsigned long long>(rt.budget_exhausted));
  }
  std::fflush(stdout);
  switch (outcome) {
    case app::LockstepOutcome::kFinished: return 0;
    case app::LockstepOutcome::kNodeFailed:
      std::fprintf(stderr, "skid-fw: failed: %s\n", fault_text::failure_reason(node).c_str());
      return 3;
    case app::LockstepOutcome::kStopped:
      std::fprintf(stderr, "skid-fw: stopped on signal %d: controlled stop completed\n", static_cast<int>(g_stop_signal));
      return 5;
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
  } catch (const cli::OptionError& e) {
    return usage_error(e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skid-fw: %s\n", e.what());
    return 2;
  }
}
