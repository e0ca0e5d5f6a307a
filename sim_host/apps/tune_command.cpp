#include "apps/tune_command.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "apps/envelope_warning.hpp"
#include "cli/cli_options.hpp"
#include "scenario/gains_file.hpp"
#include "scenario/scenario_parser.hpp"
#include "tune/tune.hpp"

namespace skid::sim {
namespace {

int usage(const std::string& msg) {
  std::fprintf(stderr, "skid-sim tune: %s\n", msg.c_str());
  return 2;
}

std::string fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

int tune_command(int argc, char** argv) {
  TuneSpec spec;
  std::vector<std::string> files, boxes;
  bool only_boxes = false;
  std::string controller, mode = "paper", out, joint = "mean", start_file, allocation;
  spec.threads = std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
  std::string command = "skid-sim tune";
  try {
    for (int i = 0; i < argc; ++i) {
      const std::string a = argv[i];
      command += std::string(" ") + argv[i];
      auto value = [&](const char* name) {
        const std::string v = cli::option_value(argc, argv, i, name);
        command += " " + v;
        return v;
      };
      if (a == "--controller") controller = value("--controller");
      else if (a == "--mode") mode = value("--mode");
      else if (a == "--evals") spec.evals = static_cast<int>(cli::integer_option(a, value("--evals"), 2, 1000000));
      else if (a == "--seed") spec.seed = cli::unsigned_option(a, value("--seed"), 0, UINT64_MAX);
      else if (a == "--box") boxes.push_back(value("--box"));
      else if (a == "--joint") joint = value("--joint");
      else if (a == "--threads") spec.threads = static_cast<unsigned>(cli::integer_option(a, value("--threads"), 1, 256));
      else if (a == "--global-share")
        spec.global_share = cli::number_option(a, value("--global-share"), config::Interval{"[0, 1]", 0, 1, true, true});
      else if (a == "--no-gain-checks") spec.gain_checks = false;
      else if (a == "--w-saturation")
        spec.weights.saturation_m = cli::number_option(a, value("--w-saturation"), config::Interval{"[0, 1e3]", 0, 1e3, true, true});
      else if (a == "--w-effort")
        spec.weights.effort_m = cli::number_option(a, value("--w-effort"), config::Interval{"[0, 1e3]", 0, 1e3, true, true});
      else if (a == "--w-margin")
        spec.weights.margin_m = cli::number_option(a, value("--w-margin"), config::Interval{"[0, 1e3]", 0, 1e3, true, true});
      else if (a == "--out") out = cli::nonempty_option(a, value("--out"));
      else if (a == "--start") start_file = cli::nonempty_option(a, value("--start"));
      else if (a == "--allocation") allocation = value("--allocation");
      else if (a == "--quiet") spec.progress = false;
      else if (a == "--only-boxes") only_boxes = true;
      else if (!a.empty() && a[0] == '-') return usage("unknown option " + a);
      else files.push_back(a);
    }
  } catch (const cli::OptionError& e) {
    return usage(e.what());
  }
  if (files.empty()) return usage("tune needs at least one SCENARIO_FILE");
  if (controller.empty()) return usage("tune needs --controller iol|dfl|backstepping");
  if (!control::parse_controller_kind(controller.c_str(), spec.controller))
    return usage("--controller must be one of iol, dfl, backstepping (got '" + controller + "')");
  if (mode != "paper" && mode != "firmware") return usage("--mode must be paper or firmware (got '" + mode + "')");
  spec.mode = mode == "paper" ? Mode::kPaper : Mode::kFirmware;
  if (joint != "mean" && joint != "max" && joint != "ratio" && joint != "ratio-mean")
    return usage("--joint must be mean, max, ratio or ratio-mean (got '" + joint + "')");
  spec.joint = joint == "max"          ? JointCost::kMax
               : joint == "ratio"      ? JointCost::kWorstRatio
               : joint == "ratio-mean" ? JointCost::kMeanRatio
                                       : JointCost::kMean;
  for (const std::string& f : files) {
    try {
      spec.scenarios.push_back(load_scenario(f));
      // As `skid-sim run` does; beyond the envelope the cost's RMS includes the reference time governor's lag.
      if (spec.mode == Mode::kFirmware)
        if (const std::string w = envelope_warning(spec.scenarios.back(), f); !w.empty())
          std::fprintf(stderr, "skid-sim tune: %sbeyond the envelope the cost's position RMS includes the reference "
                       "time governor's lag\n", w.c_str());
    } catch (const ScenarioError& e) {
      std::fprintf(stderr, "skid-sim: %s\n", e.what());
      return 2;
    }
  }
  if (!allocation.empty()) {
    bool known = false;
    for (std::size_t i = 0; i < std::size(control::kAllocationPriorityNames); ++i)
      if (allocation == control::kAllocationPriorityNames[i]) {
        spec.allocation = static_cast<control::AllocationPriority>(i);
        known = true;
      }
    if (!known) return usage("--allocation must be one of yaw, thrust, weighted (got '" + allocation + "')");
    if (spec.mode != Mode::kFirmware) return usage("--allocation needs --mode firmware (paper mode has no allocation)");
  }
  if (only_boxes && boxes.empty()) return usage("--only-boxes needs at least one --box");
  // The default boxes span the hand-set gains and the --start file's (over the first scenario).
  Scenario start = spec.scenarios.front();
  if (!start_file.empty()) {
    try {
      apply_gains_file(start, start_file);
    } catch (const ScenarioError& e) {
      std::fprintf(stderr, "skid-sim: %s\n", e.what());
      return 2;
    }
  }
  if (!only_boxes) spec.keys = default_keys(spec.scenarios.front(), spec.controller, start_file.empty() ? nullptr : &start);
  for (const std::string& b : boxes) {
    TuneKey k;
    const std::string err = parse_box(b, spec.scenarios.front(), spec.controller, k);
    if (!err.empty()) return usage(err);
    bool replaced = false;
    for (TuneKey& d : spec.keys)
      if (d.key == k.key) {
        d = k;
        replaced = true;
      }
    if (!replaced) spec.keys.push_back(k);
  }
  if (!start_file.empty()) spec.start = key_values(start, spec.keys);
  if (out.empty()) out = "out/tune/" + std::string(control::to_string(spec.controller)) + ".gains.yaml";

  TuneResult r;
  try {
    r = tune(spec);
  } catch (const std::invalid_argument& e) {  // a spec tune() refuses before any run (the allocation's weight)
    return usage(e.what());
  }

  std::string report;
  report += "command: " + command + "\n";
  const char* how = spec.joint == JointCost::kMax          ? "largest"
                    : spec.joint == JointCost::kWorstRatio ? "largest ratio to each scenario's own gains"
                    : spec.joint == JointCost::kMeanRatio
                        ? "mean ratio to each scenario's own gains, none above 1"
                        : "mean";
  report += "cost: " + std::string(how) + " over the scenarios; hand-set " +
            fmt(r.hand_cost) + ", tuned " + fmt(r.best_cost) + " (" + std::to_string(r.evaluations) +
            " evaluations, " + std::to_string(r.global_evaluations) + " in the global stage)\n";
  if (!start_file.empty()) report += "start: " + start_file + ", cost " + fmt(r.start_cost) + "\n";
  if (spec.allocation) {
    const std::string p = control::kAllocationPriorityNames[static_cast<int>(*spec.allocation)];
    report += "allocation.priority: " + p + " at every point searched (the hand-set gains as the scenarios give " +
              "them); " + (r.tuned_allocation ? "this file carries it with the gains" : "none beat them, so this file does not") +
              "\n";
  }
  for (std::size_t i = 0; i < r.best_terms.size(); ++i) {
    const ScenarioCost& h = r.hand_terms[i];
    const ScenarioCost& b = r.best_terms[i];
    report += b.scenario + ": RMS |p~_xy| hand-set " + (h.completed ? fmt(h.rms_position_m) + " m" : "stopped") +
              ", tuned " + (b.completed ? fmt(b.rms_position_m) + " m" : "stopped (" + b.failure + ")");
    if (h.completed && b.completed && h.rms_position_m > 0)
      report += " (" + fmt(b.rms_position_m / h.rms_position_m) + " x)";
    report += "; cost " + fmt(h.cost) + " -> " + fmt(b.cost);
    if (i < r.own_terms.size()) {
      const ScenarioCost& o = r.own_terms[i];
      report += "; own gains RMS " + (o.completed ? fmt(o.rms_position_m) + " m" : "stopped") + ", cost " + fmt(o.cost);
    }
    report += "\n";
  }
  for (std::size_t i = 0; i < spec.keys.size(); ++i)
    report += spec.keys[i].key + ": " + fmt(r.hand[i]) + " -> " + fmt(r.best[i]) + " in [" + fmt(spec.keys[i].lo) +
              ", " + fmt(spec.keys[i].hi) + "]" + (spec.keys[i].log ? " (log)" : "") +
              (spec.start.empty() ? "" : "; start " + fmt(spec.start[i])) + "\n";
  std::fputs(report.c_str(), stdout);

  const std::string text =
      gains_fragment(r.tuned, spec.controller, report, r.tuned_allocation ? &*r.tuned_allocation : nullptr);
  const std::filesystem::path p(out);
  std::error_code ec;
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path(), ec);
  std::ofstream f(out, std::ios::binary | std::ios::trunc);
  f << text;
  f.close();
  if (!f) {
    std::fprintf(stderr, "skid-sim: cannot write %s\n", out.c_str());
    return 1;
  }
  std::printf("gains: %s (skid-sim run SCENARIO --gains %s)\n", out.c_str(), out.c_str());
  return 0;
}

}  // namespace skid::sim
