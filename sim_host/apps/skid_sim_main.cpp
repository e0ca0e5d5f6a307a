// skid-sim: runs scenarios on the simulated plant and reproduces the paper's comparison.
//
//   skid-sim run SCENARIO_FILE [--controller iol|dfl|backstepping|all] [--mode paper|firmware] [--out DIR] [--plot]
//                [--gains FILE]                        FILE's controllers keys over the scenario's (a tuned gains file)
//   skid-sim check SCENARIO_FILE [--gains FILE]       the reference against the vehicle's envelope (docs/envelope.md)
//                                                      and the IOL gains' margins along it (docs/tuning.md)
//   skid-sim tune SCENARIO_FILE... --controller C ...  the gains searched with NLopt (docs/tuning.md)
//   skid-sim paper [--scenarios DIR] [--out DIR] [--no-plots] [--no-rate-sweep]
//   skid-sim robot-config SCENARIO_FILE [--out FILE]   the scenario's robot file (for skid-fw), to stdout without --out
//   skid-sim config-doc --check|--write MARKDOWN...    the docs' reference tables from the parameter tables
//   skid-sim scalars [SCENARIO_FILE...] [--mode paper|firmware|both] [--out FILE]
//                                                      the controllers in double, float and fixed point side by side
//   skid-sim sweep SCENARIO_FILE --vary KEY=LO:HI ... --runs N --seed S ...  Monte Carlo over the plant (docs/sweeps.md)
//   skid-sim merge OUT_DIR SHARD_CSV...                the report of a sharded sweep
#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "apps/config_doc.hpp"
#include "apps/envelope_warning.hpp"
#include "check/gain_check.hpp"
#include "check/reference_check.hpp"
#include "apps/paper_tables.hpp"
#include "apps/run_outputs.hpp"
#include "apps/scalar_comparison.hpp"
#include "cli/cli_options.hpp"
#include "config_file/robot_file.hpp"
#include "scenario/gains_file.hpp"
#include "scenario/scenario_parser.hpp"
#include "sweep/sweep.hpp"
#ifdef SKID_HAVE_TUNE
#include "apps/tune_command.hpp"
#endif

#ifndef SKID_SOURCE_DIR
#define SKID_SOURCE_DIR "."
#endif

namespace {

using skid::control::ControllerKind;
using skid::sim::Mode;

constexpr const char* kUsage =
    "usage:\n"
    "  skid-sim run SCENARIO_FILE [--controller iol|dfl|backstepping|all] [--mode paper|firmware]\n"
    "                             [--out DIR] [--plot] [--gains FILE]\n"
    "  skid-sim check SCENARIO_FILE [--gains FILE]\n"
    "  skid-sim tune SCENARIO_FILE... --controller iol|dfl|backstepping [--mode paper|firmware] [--evals N]\n"
    "                [--seed S] [--box KEY=LO:HI]... [--only-boxes] [--joint mean|max|ratio|ratio-mean]\n"
    "                [--threads T] [--global-share F] [--no-gain-checks] [--w-saturation W] [--w-effort W]\n"
    "                [--w-margin W] [--start FILE] [--allocation yaw|thrust|weighted] [--out FILE] [--quiet]\n"
    "  skid-sim paper [--scenarios DIR] [--out DIR] [--no-plots] [--no-rate-sweep]\n"
    "  skid-sim robot-config SCENARIO_FILE [--out FILE]\n"
    "  skid-sim config-doc --check|--write MARKDOWN...\n"
    "  skid-sim scalars [SCENARIO_FILE...] [--mode paper|firmware|both] [--out FILE]\n"
    "  skid-sim sweep SCENARIO_FILE --vary KEY=LO:HI|KEY=+-D|KEY=+-P% ... --runs N --seed S\n"
    "                 [--controller iol|dfl|backstepping|all|C1,C2] [--mode firmware|paper] [--gains FILE]\n"
    "                 [--threads T] [--shard K/N | --run I] [--out DIR] [--plot] [--quiet]\n"
    "  skid-sim merge OUT_DIR SHARD_CSV... [--plot]\n";

int usage_error(const std::string& msg) {
  std::fprintf(stderr, "skid-sim: %s\n%s", msg.c_str(), kUsage);
  return 2;
}

bool make_dir(const std::string& dir, std::string& err) {
  std::string partial;
  for (std::size_t i = 0; i <= dir.size(); ++i) {
    if (i == dir.size() || dir[i] == '/') {
      if (!partial.empty() && ::mkdir(partial.c_str(), 0755) != 0 && errno != EEXIST) {
        err = partial + ": " + std::strerror(errno);
        return false;
      }
    }
    if (i < dir.size()) partial += dir[i];
  }
  return true;
}

using UsageError = skid::cli::OptionError;
using skid::cli::option_value;

/// Creates the output directory (and its parents); prints why not and returns false on failure.
/// The one scenario of a subcommand, with a gains file over it if given; false after printing the error (the
/// subcommand then exits 2, nothing written).
bool load_one_scenario(const std::string& file, const std::string& gains, skid::sim::Scenario& sc) {
  try {
    sc = skid::sim::load_scenario(file);
    if (!gains.empty()) skid::sim::apply_gains_file(sc, gains);
    return true;
  } catch (const skid::sim::ScenarioError& e) {
    std::fprintf(stderr, "skid-sim: %s\n", e.what());
    return false;
  }
}

bool make_output_dir(const std::string& dir) {
  std::string err;
  if (make_dir(dir, err)) return true;
  std::fprintf(stderr, "skid-sim: cannot create output directory %s\n", err.c_str());
  return false;
}

/// The in-process bus has no bit rate; the robot's has. A rate beyond it runs here, with this warning, and
/// skid-fw refuses the robot file (config_file::check_bus_capacity).
void warn_beyond_bus(const skid::sim::Scenario& sc) {
  const double max_hz = skid::config_file::bus_capacity_hz(sc.robot);
  if (sc.robot.timing.rate_hz <= max_hz) return;
  std::fprintf(stderr,
               "skid-sim: warning: %s: timing.rate_hz %g Hz is beyond the %.1f Hz the robot's bus carries at "
               "can.bitrate_bps = %u bit/s; the simulator's bus has no bit rate, skid-fw refuses this robot file\n",
               sc.robot.name, sc.robot.timing.rate_hz, max_hz, static_cast<unsigned>(sc.robot.can.bitrate_bps));
}

void print_result(const skid::sim::NamedRun& r) {
  const auto& x = r.result;
  std::printf("%-18s %-13s %-8s ", r.scenario.c_str(), skid::control::to_string(r.controller),
              skid::sim::to_string(r.mode));
  if (x.completed)
    std::printf("RMS p~x %.4f m  p~y %.4f m  p~theta %.4f rad  peak |F1| %.1f N  |F2| %.1f N m\n", x.rms[0], x.rms[1],
                x.rms[2], x.peak_abs_F1_n, x.peak_abs_F2_nm);
  else
    std::printf("STOPPED: %s\n", x.failure.c_str());
  if (r.mode == Mode::kFirmware)
    std::printf("%-41s reference time reached %.2f s (lag %.2f s, largest %.2f s)  RMS |z - z_r(t)| %.4f m  "
                "path RMS %.4f m (max %.3f m)  saturated %.2f s  peak torque %.1f N m  max |omega| %.2f rad/s  "
                "max wheel speed %.2f rad/s  peak demand |F1| %.1f N  |F2| %.1f N m\n",
                "", x.s_end_s, x.lag_end_s, x.max_lag_s, std::hypot(x.rms[0], x.rms[1]), x.path_rms_m,
                x.max_path_distance_m, x.saturated_s, x.peak_torque_nm, x.max_abs_omega_radps,
                x.max_wheel_speed_radps, x.peak_demand_F1_n, x.peak_demand_F2_nm);
}

int run_plot(const std::string& out_dir, const std::vector<std::string>& csv_stems, const char* what) {
  std::fflush(stdout);  // keep our output ahead of the plot script's
  std::string cmd = "/usr/bin/python3 '" SKID_SOURCE_DIR "/scripts/plot_runs.py' --out '" + out_dir + "' --" + what;
  for (const auto& s : csv_stems) cmd += " '" + s + "'";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) std::fprintf(stderr, "skid-sim: plotting failed (%s)\n", cmd.c_str());
  return rc == 0 ? 0 : 1;
}

int cmd_run(int argc, char** argv) {
  std::string file, controller = "all", mode = "paper", out = "out", gains;
  bool plot = false;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) { return option_value(argc, argv, i, name); };
    if (a == "--controller") controller = value("--controller");
    else if (a == "--mode") mode = value("--mode");
    else if (a == "--out") out = skid::cli::nonempty_option(a, value("--out"));
    else if (a == "--gains") gains = skid::cli::nonempty_option(a, value("--gains"));
    else if (a == "--plot") plot = true;
    else if (!a.empty() && a[0] == '-') return usage_error("unknown option " + a);
    else if (file.empty()) file = a;
    else return usage_error("more than one scenario file given");
  }
  if (file.empty()) return usage_error("run needs a SCENARIO_FILE");
  std::vector<ControllerKind> kinds;
  ControllerKind one = ControllerKind::kIol;
  if (controller == "all") kinds = {ControllerKind::kDfl, ControllerKind::kBackstepping, ControllerKind::kIol};
  else if (skid::control::parse_controller_kind(controller.c_str(), one)) kinds = {one};
  else return usage_error("--controller must be one of iol, dfl, backstepping, all (got '" + controller + "')");
  if (mode != "paper" && mode != "firmware") return usage_error("--mode must be paper or firmware (got '" + mode + "')");

  skid::sim::Scenario sc;
  if (!load_one_scenario(file, gains, sc)) return 2;  // everything is checked before any file is written
  if (mode == "firmware") warn_beyond_bus(sc);
  if (!make_output_dir(out)) return 1;
  if (mode == "firmware") std::printf("%s", skid::sim::envelope_warning(sc, file).c_str());
  int rc = 0;
  std::vector<std::string> stems;
  for (ControllerKind k : kinds) {
    const auto r = skid::sim::run_one(sc, k, mode == "paper" ? Mode::kPaper : Mode::kFirmware, out);
    print_result(r);
    if (!r.result.completed) {
      std::fprintf(stderr, "skid-sim: %s with %s: %s\n", sc.robot.name, skid::control::to_string(k),
                   r.result.failure.c_str());
      rc = 3;
    }
    stems.push_back(r.control_csv.substr(0, r.control_csv.size() - std::strlen(".control.csv")));
  }
  if (plot && run_plot(out, stems, "runs") != 0 && rc == 0) rc = 1;
  return rc;
}

/// Calls job(i) for i in [0, n) on up to two threads; the first exception's text, or "" when all succeeded.
std::string run_parallel(std::size_t n, const std::function<void(std::size_t)>& job) {
  std::size_t next = 0;
  std::mutex m;
  std::string error;
  auto worker = [&] {
    for (;;) {
      std::size_t i;
      {
        std::lock_guard<std::mutex> lock(m);
        if (next >= n || !error.empty()) return;
        i = next++;
      }
      try {
        job(i);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(m);
        if (error.empty()) error = e.what();
      }
    }
  };
  const unsigned n_threads = std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (unsigned i = 0; i < n_threads; ++i) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  return error;
}

int cmd_check(int argc, char** argv) {
  std::string file, gains;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--gains") {
      gains = skid::cli::nonempty_option(a, option_value(argc, argv, i, "--gains"));
      continue;
    }
    if (!a.empty() && a[0] == '-') return usage_error("unknown option " + a);
    if (!file.empty()) return usage_error("more than one scenario file given");
    file = a;
  }
  if (file.empty()) return usage_error("check needs a SCENARIO_FILE");
  skid::sim::Scenario sc;
  if (!load_one_scenario(file, gains, sc)) return 2;
  const skid::sim::FeasibilityReport r = skid::sim::check_reference(sc);
  std::fputs(r.text(false).c_str(), stdout);
  std::fputs("\n", stdout);
  const skid::sim::GainReport g = skid::sim::check_gains(sc);
  std::fputs(g.text().c_str(), stdout);
  std::printf("\n%s; %s\n", r.verdict().c_str(), g.verdict().c_str());
  return 0;
}

int cmd_paper(int argc, char** argv) {
  std::string scen_dir = SKID_SOURCE_DIR "/scenarios", out = "out/paper";
  bool plots = true, sweep = true;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) { return option_value(argc, argv, i, name); };
    if (a == "--scenarios") scen_dir = skid::cli::nonempty_option(a, value("--scenarios"));
    else if (a == "--out") out = skid::cli::nonempty_option(a, value("--out"));
    else if (a == "--no-plots") plots = false;
    else if (a == "--no-rate-sweep") sweep = false;
    else return usage_error("unknown argument " + a);
  }
  const char* names[] = {"paper-circle-w1", "paper-circle-w2", "paper-circle-w3", "paper-poly", "paper-sine"};
  std::vector<skid::sim::Scenario> scenarios;
  try {
    for (const char* n : names) scenarios.push_back(skid::sim::load_scenario(scen_dir + "/" + n + ".yaml"));
  } catch (const skid::sim::ScenarioError& e) {
    std::fprintf(stderr, "skid-sim: %s\n", e.what());
    return 2;
  }
  // The envelope's scenarios (atrv2-*.yaml and the example yard loop): firmware mode only, for its table.
  std::vector<skid::sim::Scenario> envelope_scenarios;
  try {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(scen_dir)) {
      const std::string f = e.path().filename().string();
      if ((f.rfind("atrv2-", 0) == 0 || f == "example-yard-loop.yaml") && e.path().extension() == ".yaml")
        files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) envelope_scenarios.push_back(skid::sim::load_scenario(f));
  } catch (const skid::sim::ScenarioError& e) {
    std::fprintf(stderr, "skid-sim: %s\n", e.what());
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    std::fprintf(stderr, "skid-sim: %s\n", e.what());
    return 2;
  }
  if (!make_output_dir(out)) return 1;

  // Every (scenario, controller) pair: paper mode, firmware mode and the rate sweep, spread over the cores.
  struct Job {
    const skid::sim::Scenario* sc;
    ControllerKind kind;
    skid::sim::NamedRun paper, firmware;
    skid::sim::RateSweep sweep;
    bool firmware_only = false;  ///< an envelope scenario
  };
  std::vector<Job> jobs;
  for (const auto& sc : scenarios)
    for (ControllerKind k : {ControllerKind::kDfl, ControllerKind::kBackstepping, ControllerKind::kIol})
      jobs.push_back({&sc, k, {}, {}, {}, false});
  for (const auto& sc : envelope_scenarios)
    for (ControllerKind k : {ControllerKind::kDfl, ControllerKind::kBackstepping, ControllerKind::kIol})
      jobs.push_back({&sc, k, {}, {}, {}, true});
  const std::string thread_error = run_parallel(jobs.size(), [&](std::size_t i) {
    Job* j = &jobs[i];
    if (!j->firmware_only) j->paper = skid::sim::run_one(*j->sc, j->kind, Mode::kPaper, out);
    j->firmware = skid::sim::run_one(*j->sc, j->kind, Mode::kFirmware, out);
    if (sweep && !j->firmware_only) j->sweep = skid::sim::lowest_stable_rate(*j->sc, j->kind);
  });
  if (!thread_error.empty()) {
    std::fprintf(stderr, "skid-sim: %s\n", thread_error.c_str());
    return 1;
  }

  skid::sim::PaperReportInput in;
  std::vector<skid::sim::NamedRun> envelope_runs;
  for (auto& j : jobs) {
    envelope_runs.push_back(j.firmware);
    if (j.firmware_only) continue;
    print_result(j.paper);
    print_result(j.firmware);
    in.paper_runs.push_back(j.paper);
    in.firmware_runs.push_back(j.firmware);
    if (sweep) in.rates.push_back({j.sc->robot.name, j.kind, j.sweep});
  }
  for (auto& j : jobs)
    if (j.firmware_only) print_result(j.firmware);
  const std::string md = skid::sim::paper_report_markdown(in) + skid::sim::envelope_table_markdown(envelope_runs);
  std::printf("\n%s", md.c_str());
  const std::string report = out + "/paper_report.md";
  std::ofstream(report) << md;
  std::printf("\nreport: %s\n", report.c_str());
  if (plots) {
    std::vector<std::string> stems;
    for (auto& j : jobs)
      if (!j.firmware_only) stems.push_back(j.paper.control_csv.substr(0, j.paper.control_csv.size() - 12));
    if (run_plot(out, stems, "paper") != 0) return 1;
    // The firmware-mode paths of every scenario and controller, one figure (docs/envelope.md).
    std::vector<std::string> firmware_stems;
    for (auto& j : jobs) firmware_stems.push_back(j.firmware.control_csv.substr(0, j.firmware.control_csv.size() - 12));
    if (run_plot(out, firmware_stems, "firmware-paths") != 0) return 1;
  }
  return 0;
}

int cmd_scalars(int argc, char** argv) {
  std::vector<std::string> files;
  std::string mode = "both", out;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--mode") mode = option_value(argc, argv, i, "--mode");
    else if (a == "--out") out = skid::cli::nonempty_option(a, option_value(argc, argv, i, "--out"));
    else if (!a.empty() && a[0] == '-') return usage_error("unknown option " + a);
    else files.push_back(a);
  }
  std::vector<Mode> modes;
  if (mode == "paper" || mode == "both") modes.push_back(Mode::kPaper);
  if (mode == "firmware" || mode == "both") modes.push_back(Mode::kFirmware);
  if (modes.empty()) return usage_error("--mode must be paper, firmware or both (got '" + mode + "')");
  if (files.empty()) {  // every scenario of the repository
    for (const auto& e : std::filesystem::directory_iterator(SKID_SOURCE_DIR "/scenarios"))
      if (e.path().extension() == ".yaml") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
  }
  std::vector<skid::sim::Scenario> scenarios;
  try {
    for (const auto& f : files) scenarios.push_back(skid::sim::load_scenario(f));
  } catch (const skid::sim::ScenarioError& e) {
    std::fprintf(stderr, "skid-sim: %s\n", e.what());
    return 2;
  }
  struct Job {
    const skid::sim::Scenario* sc;
    ControllerKind kind;
    Mode mode;
    skid::sim::ScalarComparison result;
  };
  std::vector<Job> jobs;
  for (Mode m : modes)
    for (const auto& sc : scenarios)
      for (ControllerKind k : {ControllerKind::kIol, ControllerKind::kDfl, ControllerKind::kBackstepping})
        jobs.push_back({&sc, k, m, {}});
  const std::string error = run_parallel(jobs.size(), [&](std::size_t i) {
    jobs[i].result = skid::sim::compare_scalars(*jobs[i].sc, jobs[i].kind, jobs[i].mode);
  });
  if (!error.empty()) {
    std::fprintf(stderr, "skid-sim: %s\n", error.c_str());
    return 1;
  }
  std::vector<skid::sim::ScalarComparison> rows;
  for (auto& j : jobs) rows.push_back(j.result);
  const std::string md = skid::sim::scalar_report_markdown(rows);
  std::printf("%s", md.c_str());
  if (!out.empty()) {
    std::ofstream f(out);
    f << md;
    f.close();
    if (!f) {
      std::fprintf(stderr, "skid-sim: cannot write %s\n", out.c_str());
      return 1;
    }
    std::printf("\nreport: %s\n", out.c_str());
  }
  return 0;
}

bool read_file(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !in.bad();
}

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  return static_cast<bool>(out);
}

int cmd_robot_config(int argc, char** argv) {
  std::string file, out;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out") out = skid::cli::nonempty_option(a, option_value(argc, argv, i, "--out"));
    else if (!a.empty() && a[0] == '-') return usage_error("unknown option " + a);
    else if (file.empty()) file = a;
    else return usage_error("more than one scenario file given");
  }
  if (file.empty()) return usage_error("robot-config needs a SCENARIO_FILE");
  skid::sim::Scenario sc;
  if (!load_one_scenario(file, "", sc)) return 2;
  warn_beyond_bus(sc);
  const std::string text = skid::config_file::robot_config_yaml(
      sc.robot, "Robot configuration of the scenario " + file + ", written by skid-sim robot-config.\n"
                "skid-fw runs on it; its keys: docs/robot-config.md.");
  if (out.empty()) {
    std::fputs(text.c_str(), stdout);
    return 0;
  }
  const std::size_t slash = out.rfind('/');
  if (slash != std::string::npos && slash > 0 && !make_output_dir(out.substr(0, slash))) return 1;
  if (!write_file(out, text)) {
    std::fprintf(stderr, "skid-sim: cannot write %s: %s\n", out.c_str(), std::strerror(errno));
    return 1;
  }
  return 0;
}

int cmd_config_doc(int argc, char** argv) {
  bool check = false, write = false;
  std::vector<std::string> files;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--check") check = true;
    else if (a == "--write") write = true;
    else if (!a.empty() && a[0] == '-') return usage_error("unknown option " + a);
    else files.push_back(a);
  }
  if (check == write || files.empty()) return usage_error("config-doc needs --check or --write and MARKDOWN files");
  std::string all;
  for (const auto& f : files) all += " " + f;
  int rc = 0;
  for (const auto& f : files) {
    std::string text;
    if (!read_file(f, text)) {
      std::fprintf(stderr, "skid-sim: cannot read %s\n", f.c_str());
      return 2;
    }
    const skid::sim::ConfigDocResult r = skid::sim::regenerate_config_doc(text);
    if (r.malformed || !r.unknown.empty()) {
      std::fprintf(stderr, "skid-sim: %s: %s\n", f.c_str(),
                   r.malformed ? "a BEGIN GENERATED marker without its END" : ("no generator for region '" + r.unknown.front() + "'").c_str());
      return 2;
    }
    if (r.changed.empty()) continue;
    if (write) {
      if (!write_file(f, r.text)) {
        std::fprintf(stderr, "skid-sim: cannot write %s: %s\n", f.c_str(), std::strerror(errno));
        return 1;
      }
      std::printf("skid-sim: %s: regenerated", f.c_str());
      for (const auto& n : r.changed) std::printf(" %s", n.c_str());
      std::printf("\n");
    } else {
      for (const auto& n : r.changed)
        std::fprintf(stderr, "skid-sim: %s: the generated region '%s' differs from the parameter tables\n", f.c_str(),
                     n.c_str());
      rc = 1;
    }
  }
  if (rc != 0) std::fprintf(stderr, "skid-sim: regenerate with: skid-sim config-doc --write%s\n", all.c_str());
  return rc;
}

/// Writes sweep.csv and summary.csv of rows into dir, prints the summary; plots if asked.
int write_sweep_report(const std::string& dir, const skid::sim::SweepMeta& meta, const std::vector<skid::sim::SweepRow>& rows,
                       bool plot) {
  if (!make_output_dir(dir)) return 1;
  const std::string csv = dir + "/sweep.csv", summary = dir + "/summary.csv";
  // The summary from the rows as written, so that a merge of shard CSVs reproduces it to the byte.
  const std::string csv_text = skid::sim::sweep_csv(meta, rows);
  skid::sim::SweepMeta written_meta;
  std::vector<skid::sim::SweepRow> written;
  const std::string err = skid::sim::parse_sweep_csv(csv_text, written_meta, written);
  if (!err.empty()) throw std::logic_error("sweep CSV does not read back: " + err);
  const std::string summary_text = skid::sim::sweep_summary_csv(written);
  if (!write_file(csv, csv_text) || !write_file(summary, summary_text)) {
    std::fprintf(stderr, "skid-sim: cannot write %s: %s\n", dir.c_str(), std::strerror(errno));
    return 1;
  }
  std::printf("%s\nrows: %s\nsummary: %s\n", summary_text.c_str(), csv.c_str(), summary.c_str());
  if (plot) {
    std::fflush(stdout);
    const std::string cmd = "/usr/bin/python3 '" SKID_SOURCE_DIR "/scripts/plot_sweep.py' '" + csv + "' '" + dir + "/sweep_rms.png'";
    if (std::system(cmd.c_str()) != 0) {
      std::fprintf(stderr, "skid-sim: plotting failed (%s)\n", cmd.c_str());
      return 1;
    }
  }
  return 0;
}

int cmd_sweep(int argc, char** argv) {
  skid::sim::SweepSpec spec;
  std::string controller = "all", mode = "firmware", out = "out/sweep";
  std::vector<std::string> vary;
  bool have_runs = false, have_seed = false, plot = false;
  spec.threads = std::max(1u, std::thread::hardware_concurrency());
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) { return option_value(argc, argv, i, name); };
    if (a == "--controller") controller = value("--controller");
    else if (a == "--mode") mode = value("--mode");
    else if (a == "--out") out = skid::cli::nonempty_option(a, value("--out"));
    else if (a == "--vary") vary.push_back(value("--vary"));
    else if (a == "--gains") spec.gains_file = skid::cli::nonempty_option(a, value("--gains"));
    else if (a == "--plot") plot = true;
    else if (a == "--quiet") spec.progress = false;
    else if (a == "--runs") {
      spec.runs = skid::cli::unsigned_option(a, value("--runs"), 1, 1000000000ull);
      have_runs = true;
    } else if (a == "--seed") {
      spec.seed = skid::cli::unsigned_option(a, value("--seed"), 0, UINT64_MAX);
      have_seed = true;
    } else if (a == "--threads") {
      spec.threads = static_cast<unsigned>(skid::cli::unsigned_option(a, value("--threads"), 1, 1024));
    } else if (a == "--run") {
      spec.only_run = static_cast<long long>(skid::cli::unsigned_option(a, value("--run"), 0, 999999999ull));
    } else if (a == "--shard") {
      const std::string v = value("--shard");
      const std::size_t slash = v.find('/');
      if (slash == std::string::npos) return usage_error("--shard must be K/N with 0 <= K < N (got '" + v + "')");
      const std::uint64_t k = skid::cli::unsigned_option("--shard K", v.substr(0, slash), 0, 999999ull);
      const std::uint64_t n = skid::cli::unsigned_option("--shard N", v.substr(slash + 1), 1, 1000000ull);
      if (k >= n) return usage_error("--shard must be K/N with 0 <= K < N (got '" + v + "')");
      spec.shard = k;
      spec.shards = n;
    } else if (!a.empty() && a[0] == '-') return usage_error("unknown option " + a);
    else if (spec.scenario_file.empty()) spec.scenario_file = a;
    else return usage_error("more than one scenario file given");
  }
  if (spec.scenario_file.empty()) return usage_error("sweep needs a SCENARIO_FILE");
  if (!have_runs || !have_seed) return usage_error("sweep needs --runs N and --seed S");
  if (vary.empty()) return usage_error("sweep needs at least one --vary KEY=LO:HI");
  if (spec.only_run >= 0 && spec.shards > 1) return usage_error("--run and --shard exclude each other");
  if (spec.only_run >= 0 && static_cast<std::uint64_t>(spec.only_run) >= spec.runs)
    return usage_error("--run must be below --runs (got " + std::to_string(spec.only_run) + ")");
  if (mode != "paper" && mode != "firmware") return usage_error("--mode must be paper or firmware (got '" + mode + "')");
  spec.mode = mode == "paper" ? Mode::kPaper : Mode::kFirmware;
  {
    std::size_t start = 0;
    const std::string list = controller == "all" ? "iol,dfl,backstepping" : controller;
    for (;;) {
      const std::size_t comma = list.find(',', start);
      const std::string name = list.substr(start, comma - start);
      ControllerKind k = ControllerKind::kIol;
      if (!skid::control::parse_controller_kind(name.c_str(), k))
        return usage_error("--controller must be iol, dfl, backstepping, all or a comma list of them (got '" + controller + "')");
      spec.controllers.push_back(k);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  skid::sim::Scenario sc;
  if (!load_one_scenario(spec.scenario_file, spec.gains_file, sc)) return 2;
  for (const auto& v : vary) {
    skid::sim::VaryRange r;
    const std::string err = skid::sim::parse_vary(v, sc, r);
    if (!err.empty()) {
      std::fprintf(stderr, "skid-sim: %s\n", err.c_str());
      return 2;
    }
    spec.ranges.push_back(r);
  }
  if (spec.mode == Mode::kFirmware) {
    warn_beyond_bus(sc);
    // As `skid-sim run` does. Beyond the envelope the governor slows the reference time, and each run's position
    // RMS measures that lag more than the tracking.
    if (const std::string w = skid::sim::envelope_warning(sc, spec.scenario_file); !w.empty())
      std::fprintf(stderr, "skid-sim: %sbeyond the envelope the runs' position RMS includes the reference time "
                   "governor's lag\n", w.c_str());
  }
  const std::vector<skid::sim::SweepRow> rows = skid::sim::run_sweep(sc, spec);
  return write_sweep_report(out, skid::sim::sweep_meta(spec), rows, plot && spec.shards == 1 && spec.only_run < 0);
}

int cmd_merge(int argc, char** argv) {
  std::string out;
  std::vector<std::string> files;
  bool plot = false;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--plot") plot = true;
    else if (!a.empty() && a[0] == '-') return usage_error("unknown option " + a);
    else if (out.empty()) out = a;
    else files.push_back(a);
  }
  if (out.empty() || files.empty()) return usage_error("merge needs OUT_DIR and at least one SHARD_CSV");
  skid::sim::SweepMeta meta;
  std::vector<skid::sim::SweepRow> rows;
  std::vector<std::string> order;
  for (std::size_t f = 0; f < files.size(); ++f) {
    std::string text;
    if (!read_file(files[f], text)) {
      std::fprintf(stderr, "skid-sim: cannot read %s\n", files[f].c_str());
      return 2;
    }
    skid::sim::SweepMeta m;
    std::vector<skid::sim::SweepRow> r;
    const std::string err = skid::sim::parse_sweep_csv(text, m, r);
    if (!err.empty()) {
      std::fprintf(stderr, "skid-sim: %s: %s\n", files[f].c_str(), err.c_str());
      return 2;
    }
    if (f == 0) meta = m;
    else if (m.lines != meta.lines || m.keys != meta.keys) {
      std::fprintf(stderr, "skid-sim: %s is of another sweep than %s (its header differs)\n", files[f].c_str(), files[0].c_str());
      return 2;
    }
    for (const auto& x : r)
      if (std::find(order.begin(), order.end(), x.controller) == order.end()) order.push_back(x.controller);
    rows.insert(rows.end(), r.begin(), r.end());
  }
  skid::sim::sort_rows(rows, order);
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (rows[i].run == rows[i - 1].run && rows[i].controller == rows[i - 1].controller) {
      std::fprintf(stderr, "skid-sim: run %llu with %s is in more than one shard CSV\n",
                   static_cast<unsigned long long>(rows[i].run), rows[i].controller.c_str());
      return 2;
    }
  // A shard left out (a failed job of the array, K counted from 1) would give percentiles of part of the sweep.
  if (const std::string m = skid::sim::missing_rows(meta, rows); !m.empty()) {
    std::fprintf(stderr, "skid-sim: merge: %s; nothing written (--shard K/N runs i %% N == K, K from 0 to "
                 "N - 1)\n", m.c_str());
    return 2;
  }
  return write_sweep_report(out, meta, rows, plot);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage_error("missing command");
  const std::string cmd = argv[1];
  try {
    if (cmd == "run") return cmd_run(argc - 2, argv + 2);
    if (cmd == "check") return cmd_check(argc - 2, argv + 2);
    if (cmd == "paper") return cmd_paper(argc - 2, argv + 2);
    if (cmd == "robot-config") return cmd_robot_config(argc - 2, argv + 2);
    if (cmd == "config-doc") return cmd_config_doc(argc - 2, argv + 2);
    if (cmd == "scalars") return cmd_scalars(argc - 2, argv + 2);
    if (cmd == "sweep") return cmd_sweep(argc - 2, argv + 2);
    if (cmd == "merge") return cmd_merge(argc - 2, argv + 2);
    if (cmd == "tune") {
#ifdef SKID_HAVE_TUNE
      return skid::sim::tune_command(argc - 2, argv + 2);
#else
      std::fprintf(stderr, "skid-sim: built without NLopt (apt-get install libnlopt-cxx-dev): no tune\n");
      return 2;
#endif
    }
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      std::printf("%s", kUsage);
      return 0;
    }
  } catch (const UsageError& e) {
    return usage_error(e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skid-sim: %s\n", e.what());
    return 1;
  }
  return usage_error("unknown command '" + cmd + "'");
}
