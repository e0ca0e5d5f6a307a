// Every value the parser accepts runs: each numeric key of each built-in scenario is set, one at a time
// with the rest as the file gives it, to its lower and upper bound and to a point inside drawn at random
// (seeded; log-uniform over wide positive ranges); a value the scenario's check() refuses is a value the
// parser refuses and is skipped. Each accepted value runs a short run in paper and firmware mode with
// every controller the key concerns, which must complete or stop with a reason (the simulator's exit
// code 3), and every logged sample must be finite outside the diagnostics a controller documents as NaN
// (docs/baselines.md, docs/backstepping-substitute.md: DFL has no e, y, eta; backstepping no y, eta,
// det_kg), with no non-finite controller status.
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "config_file/param_text.hpp"
#include "scenario/scenario_parser.hpp"
#include "sim/controller_factory.hpp"
#include "sim/run.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;

namespace {

constexpr double kRunS = 0.2;  ///< length of each run (duration_s itself is sampled up to kMaxDurationS)
constexpr double kMaxDurationS = 0.5;

template <class M>
bool finite(const M& m) {
  return m.allFinite();
}

/// Checks every sample; counts the non-finite ones outside the documented NaN columns.
class FiniteRows final : public sim::RunObserver {
 public:
  explicit FiniteRows(control::ControllerKind kind) : kind_(kind) {}
  void on_sample(const sim::RunSample& s) override {
    const auto& c = s.control;
    bool ok = std::isfinite(s.t_s) && finite(s.ref.p) && finite(s.ref.dp) && finite(s.measured) && finite(c.u) &&
              finite(s.truth) && finite(s.p_tilde) && finite(s.u_applied) && std::isfinite(s.friction.mu) &&
              std::isfinite(s.friction.fr) && c.status != control::ControlStatus::kNonFinite;
    for (int w = 0; w < 4; ++w) ok = ok && std::isfinite(s.torque_command.nm[w]) && std::isfinite(s.torque_applied.nm[w]);
    if (kind_ == control::ControllerKind::kIol) ok = ok && finite(c.e) && finite(c.y) && std::isfinite(c.eta) && std::isfinite(c.det_kg);
    if (kind_ == control::ControllerKind::kDfl) ok = ok && std::isfinite(c.det_kg);
    if (kind_ == control::ControllerKind::kBackstepping) ok = ok && finite(c.e);
    ++rows;
    if (!ok) ++bad;
  }
  std::uint64_t rows = 0, bad = 0;

 private:
  control::ControllerKind kind_;
};

std::vector<double> samples(const config::Interval& r, std::mt19937_64& rng) {
  // Unbounded sides do not occur for numbers the file gives (every entry is bounded on both sides, the
  // ConfigBounds test checks it); a one-sided interval gets a wide stand-in.
  const double lo = r.has_lo ? (r.lo_open ? std::nextafter(r.lo, INFINITY) : r.lo) : -1e6;
  const double hi = r.has_hi ? (r.hi_open ? std::nextafter(r.hi, -INFINITY) : r.hi) : 1e6;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double inside;
  if (lo > 0 && hi / lo > 100) inside = std::exp(std::log(lo) + u(rng) * (std::log(hi) - std::log(lo)));
  else inside = lo + u(rng) * (hi - lo);
  return {lo, hi, inside};
}

std::vector<control::ControllerKind> kinds_for(const std::string& path) {
  using K = control::ControllerKind;
  if (path.rfind("controllers.iol.", 0) == 0) return {K::kIol};
  if (path.rfind("controllers.dfl.", 0) == 0) return {K::kDfl};
  if (path.rfind("controllers.backstepping.", 0) == 0) return {K::kBackstepping};
  return {K::kIol, K::kDfl, K::kBackstepping};
}

struct Tally {
  int accepted = 0, refused = 0, runs = 0, completed = 0, stopped = 0;
  std::vector<std::string> failures;
};

void shorten(sim::Scenario& sc, double duration) {
  sc.robot.duration_s = duration;
  sc.metrics.rms_window_s = {0.0, duration};
  sc.metrics.path_window_s = {0.0, duration};
}

void sample_scenario(const char* name, std::mt19937_64& rng, Tally& tally) {
  const sim::Scenario base = sim::load_scenario(std::string(SKID_SOURCE_DIR "/scenarios/") + name + ".yaml");
  sim::Scenario probe = base;
  for (const config_file::ParamLeaf& leaf : config_file::param_leaves(sim::Scenario::params(), &probe, false)) {
    const config::Param& p = *leaf.param;
    if (p.type != config::ParamType::kNumber && p.type != config::ParamType::kInteger &&
        p.type != config::ParamType::kList && p.type != config::ParamType::kMatrix)
      continue;
    const int n = config::value_count(p, leaf.owner);
    if (n == 0) continue;
    // Lists: the first and the last entry; matrices: the first diagonal entry.
    std::vector<int> indices{0};
    if (p.type == config::ParamType::kList && n > 1) indices.push_back(n - 1);
    for (int idx : indices) {
      const config::Interval range = p.column_info != nullptr ? p.column_info[idx % p.columns].range : p.range;
      for (double v : samples(range, rng)) {
        if (p.integral) v = std::round(v);
        if (leaf.path == "duration_s") v = std::fmin(v, kMaxDurationS);
        sim::Scenario sc = base;
        shorten(sc, kRunS);
        std::string key = leaf.path;
        if (p.type == config::ParamType::kList && (n > 1 || p.columns > 1))
          key += "[" + std::to_string(idx / p.columns) + "]" + (p.columns > 1 ? "[" + std::to_string(idx % p.columns) + "]" : "");
        if (p.type == config::ParamType::kMatrix) key += "[0][0]";
        const config::ParamRef ref = config::find_param(sc, key.c_str());
        if (!ref) {
          tally.failures.push_back(std::string(name) + ": no key " + key);
          continue;
        }
        ref.set(v);
        if (leaf.path == "duration_s") shorten(sc, v);
        if (leaf.path.rfind("metrics.", 0) == 0) continue;  // the window is set by shorten()
        if (!sc.check().ok()) {
          ++tally.refused;
          continue;
        }
        ++tally.accepted;
        for (control::ControllerKind k : kinds_for(leaf.path)) {
          for (sim::Mode mode : {sim::Mode::kPaper, sim::Mode::kFirmware}) {
            auto ctrl = sim::make_controller(sc, k);
            FiniteRows rows(k);
            const sim::RunResult r = sim::run_scenario(sc, mode, *ctrl, &rows);
            ++tally.runs;
            const std::string what = std::string(name) + " " + key + " = " + config_file::format_number(v) + " " +
                                     control::to_string(k) + " " + sim::to_string(mode);
            if (r.completed) {
              ++tally.completed;
              if (rows.bad != 0 || rows.rows == 0)
                tally.failures.push_back(what + ": " + std::to_string(rows.bad) + " of " + std::to_string(rows.rows) +
                                         " rows not finite");
            } else {
              ++tally.stopped;
              if (r.failure.empty()) tally.failures.push_back(what + ": stopped without a reason");
              // A stop may end on the row that shows the divergence; every row before it is finite.
              if (rows.bad > 1) tally.failures.push_back(what + ": " + std::to_string(rows.bad) + " rows not finite before the stop (" + r.failure + ")");
            }
          }
        }
      }
    }
  }
}

}  // namespace

TEST_GROUP(ParameterBounds){};

TEST(ParameterBounds, EveryNumberTheFileGivesIsBoundedOnBothSides) {
  sim::Scenario sc;
  std::string unbounded;
  for (const config_file::ParamLeaf& leaf : config_file::param_leaves(sim::Scenario::params(), &sc, true)) {
    const config::Param& p = *leaf.param;
    if (p.type == config::ParamType::kNumber || p.type == config::ParamType::kInteger ||
        (p.type == config::ParamType::kList && p.column_info == nullptr) || p.type == config::ParamType::kMatrix) {
      if (!(p.range.has_lo && p.range.has_hi)) unbounded += " " + leaf.path;
    } else if (p.type == config::ParamType::kList) {
      for (int c = 0; c < p.columns; ++c)
        if (!(p.column_info[c].range.has_lo && p.column_info[c].range.has_hi)) unbounded += " " + leaf.path;
    }
  }
  STRCMP_EQUAL("", unbounded.c_str());
}

namespace {

/// One scenario's sample (its own seed, so that each scenario is a CTest entry of its own and they run side
/// by side: tests/sim_host/sim/CMakeLists.txt).
void check_scenario(const char* name, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Tally tally;
  sample_scenario(name, rng, tally);
  std::string all;
  for (const std::string& f : tally.failures) all += f + "\n";
  std::printf("\nparameter bounds, %s: %d values accepted, %d refused by check(); %d runs: %d completed, %d stopped\n",
              name, tally.accepted, tally.refused, tally.runs, tally.completed, tally.stopped);
  STRCMP_EQUAL("", all.c_str());
  CHECK(tally.accepted > 80);  // the sampling reaches the keys
  CHECK(tally.refused > 0);    // and the check refuses some: the test can see a refusal
}

}  // namespace

TEST(ParameterBounds, EveryAcceptedValueRuns_paper_circle_w1) { check_scenario("paper-circle-w1", 20240601); }
TEST(ParameterBounds, EveryAcceptedValueRuns_paper_circle_w2) { check_scenario("paper-circle-w2", 20240602); }
TEST(ParameterBounds, EveryAcceptedValueRuns_paper_circle_w3) { check_scenario("paper-circle-w3", 20240603); }
TEST(ParameterBounds, EveryAcceptedValueRuns_paper_poly) { check_scenario("paper-poly", 20240604); }
TEST(ParameterBounds, EveryAcceptedValueRuns_paper_sine) { check_scenario("paper-sine", 20240605); }
TEST(ParameterBounds, EveryAcceptedValueRuns_example_yard_loop) { check_scenario("example-yard-loop", 20240606); }
