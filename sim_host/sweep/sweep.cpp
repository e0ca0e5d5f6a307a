#include "sweep/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <random>
#include <thread>

#include "config/param_table.hpp"
#include "config_file/param_text.hpp"
#include "sim/controller_factory.hpp"
#include "sim/run.hpp"
#include "sweep/progress_bar.hpp"

namespace skid::sim {
namespace {

std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

bool starts_with(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(v);
}

void apply(Scenario& sc, const std::vector<VaryRange>& ranges, const std::vector<double>& values) {
  for (std::size_t i = 0; i < ranges.size(); ++i) config::find_param(sc, ranges[i].key.c_str()).set(values[i]);
  // plant.vehicle follows the nominal vehicle only at load time; a drawn plant.vehicle.* is already in place
}

}  // namespace

std::string check_vary_key(const std::string& key, const Scenario& sc) {
  Scenario copy = sc;
  if (starts_with(key, "controllers.") || starts_with(key, "estimates."))
    return "--vary " + key + ": the key is the controller's (its gains and estimates are what it believes); the sweep "
           "varies the plant, the initial state and the terrain";
  if (starts_with(key, "vehicle."))
    return "--vary " + key + ": vehicle.* is the controllers' nominal model; vary the plant's truth plant." + key;
  if (!starts_with(key, "plant.") && !starts_with(key, "initial_state.") && !starts_with(key, "terrain."))
    return "--vary " + key + ": only plant.*, initial_state.* and terrain.* keys can be varied";
  const config::ParamRef ref = config::find_param(copy, key.c_str());
  if (!ref) return "--vary " + key + ": no such scenario key";
  if (ref.size() != 1) return "--vary " + key + ": names " + std::to_string(ref.size()) + " values; give one element, e.g. " + key + "[0]";
  const bool whole = ref.param->type == config::ParamType::kInteger ||
                     (ref.param->type == config::ParamType::kList && ref.param->integral);
  if (whole)
    return "--vary " + key + ": takes whole numbers; the sweep draws real values";
  if (ref.param->type != config::ParamType::kNumber && ref.param->type != config::ParamType::kList)
    return "--vary " + key + ": not a number";
  if (ref.param->when_key != nullptr) {  // an entry that applies only with some value of a sibling choice
    const std::size_t dot = key.rfind('.', key.find('['));
    const std::string sibling = key.substr(0, dot + 1) + ref.param->when_key;
    const config::ParamRef choice = config::find_param(copy, sibling.c_str());
    const auto value = static_cast<unsigned>(choice ? choice.get() : 0);
    if (choice && ((ref.param->when_mask >> value) & 1u) == 0)
      return "--vary " + key + ": not used with " + sibling + ": " +
             (choice.param->choices != nullptr && value < choice.param->choice_count ? choice.param->choices[value] : "?") +
             " of this scenario";
  }
  return "";
}

namespace {

/// Every draw lies in [lo, hi]; both ends within the key's allowed interval puts every draw there (the intervals of
/// the parameter tables are convex), so a range beyond it is refused before any run rather than failing its runs.
std::string check_within_allowed(const VaryRange& r, const config::Interval& allowed) {
  if (allowed.contains(r.lo) && allowed.contains(r.hi)) return "";
  char range[80];
  std::snprintf(range, sizeof range, "[%.6g, %.6g]", r.lo, r.hi);
  return "--vary " + r.key + ": the range " + range + " reaches beyond what the key allows: " + allowed.text;
}

}  // namespace

std::string parse_vary(const std::string& text, const Scenario& sc, VaryRange& out) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) return "--vary " + text + ": expected KEY=LO:HI or KEY=+-P%";
  out.key = text.substr(0, eq);
  const std::string err = check_vary_key(out.key, sc);
  if (!err.empty()) return err;
  Scenario copy = sc;  // find_param addresses a mutable struct; the key exists (check_vary_key)
  const config::ParamRef ref = config::find_param(copy, out.key.c_str());
  const double nominal = ref.get();
  const config::Interval& allowed = ref.param->range;
  const std::string range = text.substr(eq + 1);
  if (starts_with(range, "+-") && range.size() > 3 && range.back() == '%') {
    double pct = 0;
    if (!parse_number(range.substr(2, range.size() - 3), pct) || !(pct >= 0 && pct < 100))
      return "--vary " + out.key + ": the relative range +-P% needs 0 <= P < 100 (got '" + range + "')";
    out.lo = nominal * (1 - pct / 100);
    out.hi = nominal * (1 + pct / 100);
    if (out.lo > out.hi) std::swap(out.lo, out.hi);
    return check_within_allowed(out, allowed);
  }
  if (starts_with(range, "+-")) {  // an absolute offset about the scenario's value
    double d = 0;
    if (!parse_number(range.substr(2), d) || !(d >= 0))
      return "--vary " + out.key + ": the offset range +-D needs a number D >= 0 (got '" + range + "')";
    out.lo = nominal - d;
    out.hi = nominal + d;
    return check_within_allowed(out, allowed);
  }
  const std::size_t colon = range.find(':');
  if (colon == std::string::npos || !parse_number(range.substr(0, colon), out.lo) ||
      !parse_number(range.substr(colon + 1), out.hi))
    return "--vary " + out.key + ": expected LO:HI, +-D or +-P% after '=' (got '" + range + "')";
  if (!(out.lo <= out.hi)) return "--vary " + out.key + ": LO must be <= HI (got '" + range + "')";
  return check_within_allowed(out, allowed);
}

std::vector<double> draw_run(std::uint64_t seed, std::uint64_t index, const std::vector<VaryRange>& ranges) {
  std::mt19937_64 gen(splitmix64(seed + splitmix64(index)));
  std::vector<double> v;
  v.reserve(ranges.size());
  for (const auto& r : ranges) {
    const double u = static_cast<double>(gen() >> 11) * 0x1.0p-53;
    v.push_back(r.lo + (r.hi - r.lo) * u);
  }
  return v;
}

std::vector<std::uint64_t> sweep_indices(const SweepSpec& spec) {
  std::vector<std::uint64_t> idx;
  if (spec.only_run >= 0) {
    idx.push_back(static_cast<std::uint64_t>(spec.only_run));
    return idx;
  }
  for (std::uint64_t i = spec.shard; i < spec.runs; i += spec.shards) idx.push_back(i);
  return idx;
}

SweepMeta sweep_meta(const SweepSpec& spec) {
  SweepMeta m;
  std::string cmd = "skid-sim sweep " + spec.scenario_file;
  if (!spec.gains_file.empty()) cmd += " --gains " + spec.gains_file;
  cmd += " --controller ";
  for (std::size_t i = 0; i < spec.controllers.size(); ++i)
    cmd += std::string(i ? "," : "") + control::to_string(spec.controllers[i]);
  for (const auto& r : spec.ranges) {
    // The shortest text that reads back as the bound: the replay command gives the same draws (0.05, not
    // 0.050000000000000003).
    cmd += " --vary " + r.key + "=" + config_file::format_number(r.lo) + ":" + config_file::format_number(r.hi);
    m.keys.push_back(r.key);
  }
  cmd += " --runs " + std::to_string(spec.runs) + " --seed " + std::to_string(spec.seed) + " --mode " + to_string(spec.mode);
  m.lines.push_back(cmd);
  m.lines.push_back("run i alone: the same command with --run i");
  return m;
}

namespace {

SweepRow run_one_row(const Scenario& base, const SweepSpec& spec, std::uint64_t index, control::ControllerKind kind,
                     const std::vector<double>& values) {
  SweepRow row;
  row.run = index;
  row.controller = control::to_string(kind);
  row.values = values;
  Scenario sc = base;
  apply(sc, spec.ranges, values);
  const config::ConfigError e = sc.check();
  if (!e.ok()) {
    char path[128];
    e.write_path(path, sizeof path);
    row.failure = std::string("drawn scenario invalid: ") + path + " must be " + (e.allowed ? e.allowed : "valid");
    return row;
  }
  auto ctrl = make_controller(sc, kind);
  const RunResult r = run_scenario(sc, spec.mode, *ctrl, nullptr);
  row.completed = r.completed;
  row.failure = r.failure;
  for (int k = 0; k < 3; ++k) row.rms[k] = r.rms[k];
  row.rms_position_m = std::hypot(r.rms[0], r.rms[1]);
  row.peak_F1_n = r.peak_abs_F1_n;
  row.peak_F2_nm = r.peak_abs_F2_nm;
  return row;
}

}  // namespace

std::vector<SweepRow> run_sweep(const Scenario& sc, const SweepSpec& spec) {
  const std::vector<std::uint64_t> idx = sweep_indices(spec);
  std::vector<std::vector<SweepRow>> rows(idx.size());
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0;
  std::mutex m;
  std::string error;
  ProgressBar progress(idx.size(), spec.progress, "skid-sim sweep", "runs");
  auto worker = [&] {
    for (;;) {
      const std::size_t j = next.fetch_add(1);
      if (j >= idx.size()) return;
      try {
        const std::vector<double> values = draw_run(spec.seed, idx[j], spec.ranges);
        for (auto kind : spec.controllers) rows[j].push_back(run_one_row(sc, spec, idx[j], kind, values));
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(m);
        if (error.empty()) error = "run " + std::to_string(idx[j]) + ": " + e.what();
      }
      std::lock_guard<std::mutex> lock(m);
      progress.done(++finished);
    }
  };
  const unsigned n = std::max(1u, std::min<unsigned>(spec.threads, static_cast<unsigned>(std::max<std::size_t>(1, idx.size()))));
  std::vector<std::thread> pool;
  for (unsigned i = 0; i + 1 < n; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (!error.empty()) throw std::runtime_error(error);
  std::vector<SweepRow> out;
  for (auto& r : rows)
    for (auto& x : r) out.push_back(std::move(x));
  return out;
}

}  // namespace skid::sim
