#include "tune/tune.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>

#include <nlopt.hpp>

#include "check/gain_check.hpp"
#include "config/param_table.hpp"
#include "sim/controller_factory.hpp"
#include "sim/run.hpp"
#include "sweep/progress_bar.hpp"

namespace skid::sim {
namespace {

bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

std::string prefix(control::ControllerKind kind) { return std::string("controllers.") + control::to_string(kind) + "."; }

/// The table's interval of key as closed bounds (an open bound moved inwards by a relative 1e-9).
bool table_bounds(const Scenario& sc, const std::string& key, double& lo, double& hi) {
  Scenario copy = sc;
  const config::ParamRef ref = config::find_param(copy, key.c_str());
  if (!ref || ref.size() != 1) return false;
  const config::Interval& iv = ref.param->range;
  lo = iv.has_lo ? iv.lo : -1e6;
  hi = iv.has_hi ? iv.hi : 1e6;
  if (iv.has_lo && iv.lo_open) lo = lo == 0 ? 1e-9 : lo + 1e-9 * std::fabs(lo);
  if (iv.has_hi && iv.hi_open) hi = hi - 1e-9 * std::fabs(hi);
  return true;
}

double value_of(const Scenario& sc, const std::string& key) {
  Scenario copy = sc;
  return config::find_param(copy, key.c_str()).get();
}

double to_value(const TuneKey& k, double u) {
  if (!(u > 0.0)) return k.lo;  // the ends exactly (exp(log(hi)) may round off hi)
  if (!(u < 1.0)) return k.hi;
  if (k.log) return std::exp(std::log(k.lo) + u * (std::log(k.hi) - std::log(k.lo)));
  return k.lo + u * (k.hi - k.lo);
}

double to_unit(const TuneKey& k, double v) {
  if (k.hi == k.lo) return 0.5;
  const double u = k.log ? (std::log(v) - std::log(k.lo)) / (std::log(k.hi) - std::log(k.lo)) : (v - k.lo) / (k.hi - k.lo);
  return std::clamp(u, 0.0, 1.0);
}

/// The allocation's one number that shapes u with the gains (priority: weighted).
const std::string kAllocationWeightKey = "allocation.thrust_weight_m2";

const char* kIolKeys[] = {"Kp[0][0]", "Kp[1][1]", "Kp[2][2]", "K0[0][0]", "K0[1][1]", "k12", "alpha1", "k_lateral"};
const char* kDflKeys[] = {"Kp[0][0]", "Kp[1][1]", "Kv[0][0]", "Kv[1][1]", "Ka[0][0]", "Ka[1][1]"};
const char* kBacksteppingKeys[] = {"k1", "k2", "k3", "k4", "k6"};

}  // namespace

UnitCube::UnitCube(std::vector<TuneKey> keys, const std::vector<double>& hand, const std::vector<double>& start)
    : keys_(std::move(keys)) {
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    hand_u_.push_back(to_unit(keys_[i], hand[i]));
    hand_v_.push_back(std::clamp(hand[i], keys_[i].lo, keys_[i].hi));
    if (!start.empty()) {
      start_u_.push_back(to_unit(keys_[i], start[i]));
      start_v_.push_back(std::clamp(start[i], keys_[i].lo, keys_[i].hi));
    }
  }
}

std::vector<double> UnitCube::unit(const std::vector<double>& values) const {
  std::vector<double> u(keys_.size());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = to_unit(keys_[i], values[i]);
  return u;
}

std::vector<double> UnitCube::values(const std::vector<double>& u) const {
  std::vector<double> v(keys_.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    v[i] = u[i] == hand_u_[i]                         ? hand_v_[i]
           : !start_u_.empty() && u[i] == start_u_[i] ? start_v_[i]
                                                      : to_value(keys_[i], u[i]);
  return v;
}

std::vector<double> key_values(const Scenario& sc, const std::vector<TuneKey>& keys) {
  std::vector<double> v;
  for (const TuneKey& k : keys) v.push_back(value_of(sc, k.key));
  return v;
}

std::vector<TuneKey> default_keys(const Scenario& sc, control::ControllerKind kind, const Scenario* start) {
  std::vector<const char*> names;
  switch (kind) {
    case control::ControllerKind::kIol: names.assign(std::begin(kIolKeys), std::end(kIolKeys)); break;
    case control::ControllerKind::kDfl: names.assign(std::begin(kDflKeys), std::end(kDflKeys)); break;
    case control::ControllerKind::kBackstepping:
      names.assign(std::begin(kBacksteppingKeys), std::end(kBacksteppingKeys));
      break;
  }
  std::vector<TuneKey> keys;
  for (const char* n : names) {
    TuneKey k;
    k.key = prefix(kind) + n;
    double lo = 0, hi = 0;
    if (!table_bounds(sc, k.key, lo, hi)) throw std::logic_error("tune: no key " + k.key);
    const double v = value_of(sc, k.key);
    const double s = start != nullptr ? value_of(*start, k.key) : v;  // the box spans both
    if (lo > 0 || v > 0) {
      // the smaller and the larger of the positive ones (the table's top if neither is)
      double base_lo = hi, base_hi = 0;
      for (const double x : {v, s})
        if (x > 0) {
          base_lo = std::min(base_lo, x);
          base_hi = std::max(base_hi, x);
        }
      if (!(base_hi > 0)) base_hi = hi;
      k.lo = std::max(lo > 0 ? lo : base_lo * 1e-3, base_lo / 10);
      k.hi = std::min(hi, base_hi * 10);
      k.log = true;
    } else {  // a signed gain (k12): a decade either side of zero
      const double a = std::max({1.0, std::fabs(v), std::fabs(s)}) * 10;
      k.lo = std::max(lo, -a);
      k.hi = std::min(hi, a);
    }
    keys.push_back(k);
  }
  return keys;
}

std::string parse_box(const std::string& text, const Scenario& sc, control::ControllerKind kind, TuneKey& out) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) return "--box " + text + ": expected KEY=LO:HI";
  out.key = text.substr(0, eq);
  if (!starts_with(out.key, prefix(kind)) && out.key != kAllocationWeightKey)
    return "--box " + out.key + ": only the tuned controller's keys " + prefix(kind) + "* and " + kAllocationWeightKey +
           " can be searched";
  double tlo = 0, thi = 0;  // the table's bounds; the check below is against the interval as written
  if (!table_bounds(sc, out.key, tlo, thi)) return "--box " + out.key + ": no such single number (give one element, e.g. Kp[0][0])";
  {
    Scenario copy = sc;
    const config::ParamRef ref = config::find_param(copy, out.key.c_str());
    if (ref.param->type != config::ParamType::kNumber && ref.param->type != config::ParamType::kMatrix &&
        ref.param->type != config::ParamType::kList)
      return "--box " + out.key + ": not a number";
  }
  const std::string range = text.substr(eq + 1);
  const std::size_t colon = range.find(':');
  char* end = nullptr;
  if (colon == std::string::npos) return "--box " + out.key + ": expected LO:HI after '=' (got '" + range + "')";
  const std::string a = range.substr(0, colon), b = range.substr(colon + 1);
  out.lo = std::strtod(a.c_str(), &end);
  const bool ok_a = !a.empty() && end == a.c_str() + a.size();
  out.hi = std::strtod(b.c_str(), &end);
  const bool ok_b = !b.empty() && end == b.c_str() + b.size();
  if (!ok_a || !ok_b || !std::isfinite(out.lo) || !std::isfinite(out.hi))
    return "--box " + out.key + ": expected LO:HI after '=' (got '" + range + "')";
  if (!(out.lo <= out.hi)) return "--box " + out.key + ": LO must be <= HI (got '" + range + "')";
  Scenario copy = sc;
  const config::ParamRef ref = config::find_param(copy, out.key.c_str());
  if (!ref.param->range.contains(out.lo) || !ref.param->range.contains(out.hi))
    return "--box " + out.key + ": LO and HI must lie in " + ref.param->range.text + " (got '" + range + "')";
  out.log = out.lo > 0;
  return "";
}

std::string apply_values(Scenario& sc, const std::vector<TuneKey>& keys, const std::vector<double>& values) {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    // The default keys of a matrix are its diagonal entries, which keep a symmetric matrix symmetric.
    config::find_param(sc, keys[i].key.c_str()).set(values[i]);
  }
  const config::ConfigError e = sc.robot.controllers.check();
  if (!e.ok()) {
    char path[128];
    e.write_path(path, sizeof path);
    return std::string("controllers.") + path + " must be " + (e.allowed ? e.allowed : "valid");
  }
  return "";
}

ScenarioCost scenario_cost(const Scenario& sc, control::ControllerKind kind, Mode mode, const CostWeights& w,
                           bool gain_checks) {
  ScenarioCost c;
  c.scenario = sc.robot.name;
  auto ctrl = make_controller(sc, kind);
  const RunResult r = run_scenario(sc, mode, *ctrl, nullptr);
  c.completed = r.completed;
  c.failure = r.failure;
  const double T = sc.robot.duration_s;
  if (!r.completed) {
    c.cost = w.failure_m * (2 - std::clamp(r.t_end_s / T, 0.0, 1.0));
    return c;
  }
  const model::VehicleParams<double>& vp = sc.robot.vehicle;
  const double mg = vp.mass_kg * vp.gravity_mps2;
  c.rms_position_m = std::hypot(r.rms[0], r.rms[1]);
  c.saturated_share = r.saturated_s / T;
  c.effort = r.peak_abs_F1_n / mg + r.peak_abs_F2_nm / (mg * vp.tau_m);
  if (gain_checks && kind == control::ControllerKind::kIol) {
    GainCheckOptions o;
    o.step_s = std::max(o.step_s, T / 400);
    const GainReport g = check_gains(sc, o);
    const GainReason which = mode == Mode::kFirmware ? GainReason::kSampledLoop : GainReason::kClosedLoop;
    std::size_t bad = 0;
    for (const GainPoint& p : g.points) bad += (p.reasons >> static_cast<unsigned>(which)) & 1u;
    c.no_margin_share = g.points.empty() ? 0 : static_cast<double>(bad) / static_cast<double>(g.points.size());
  }
  c.cost = c.rms_position_m + w.saturation_m * c.saturated_share + w.effort_m * c.effort + w.margin_m * c.no_margin_share;
  return c;
}

double joint_cost(const std::vector<ScenarioCost>& terms, JointCost joint, const std::vector<ScenarioCost>& own) {
  const bool ratios = is_ratio(joint);
  if (ratios && own.size() != terms.size()) throw std::invalid_argument("joint_cost: the ratio needs each scenario's own cost");
  double sum = 0, worst = 0, ratio_sum = 0, worst_ratio = 0;
  for (std::size_t i = 0; i < terms.size(); ++i) {
    sum += terms[i].cost;
    worst = std::max(worst, terms[i].cost);
    if (!ratios) continue;
    const double r = terms[i].cost / std::max(own[i].cost, 1e-12);
    ratio_sum += r;
    worst_ratio = std::max(worst_ratio, r);
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, terms.size()));
  switch (joint) {
    case JointCost::kMax: return worst;
    case JointCost::kWorstRatio: return worst_ratio;
    case JointCost::kMeanRatio: return worst_ratio > 1 ? worst_ratio : ratio_sum / n;  // any mean <= 1 beats it
    case JointCost::kMean: break;
  }
  return sum / n;
}

namespace {

class Objective {
 public:
  Objective(const TuneSpec& spec, const std::vector<ScenarioCost>& own, const UnitCube& cube)
      : spec_(spec), own_(own), cube_(cube),
        progress_(static_cast<std::size_t>(spec.evals), spec.progress, "skid-sim tune", "evaluations") {}

  /// The joint cost at the unit point u; records the best.
  double operator()(const std::vector<double>& u) {
    const std::vector<double> v = cube_.values(u);
    std::vector<ScenarioCost> terms = evaluate(v);
    const double J = joint_cost(terms, spec_.joint, own_);
    ++count_;
    if (count_ == 1 || J < best_cost_) {
      best_cost_ = J;
      best_ = v;
      best_terms_ = terms;
    }
    char extra[64];
    std::snprintf(extra, sizeof extra, "best cost %.5g", best_cost_);
    progress_.done(static_cast<std::size_t>(std::min(count_, spec_.evals)), extra);
    return J;
  }

  /// What evaluate() sets in each scenario: nothing (its own gains), the keys (the hand-set reference), or the
  /// keys and the spec's allocation priority (a point of the search).
  enum class Apply { kNothing, kKeys, kPoint };

  /// Each scenario's cost with the keys set to v (see Apply).
  std::vector<ScenarioCost> evaluate(const std::vector<double>& v, Apply apply = Apply::kPoint) const {
    const std::size_t n = spec_.scenarios.size();
    std::vector<ScenarioCost> terms(n);
    std::vector<std::string> errors(n);
    auto job = [&](std::size_t i) {
      Scenario sc = spec_.scenarios[i];
      if (apply == Apply::kPoint && spec_.allocation) sc.robot.allocation.priority = *spec_.allocation;
      const std::string refused = apply != Apply::kNothing ? apply_values(sc, spec_.keys, v) : std::string();
      if (!refused.empty()) {
        terms[i].scenario = sc.robot.name;
        terms[i].failure = "gains refused: " + refused;
        terms[i].cost = 3 * spec_.weights.failure_m;
        return;
      }
      try {
        terms[i] = scenario_cost(sc, spec_.controller, spec_.mode, spec_.weights, spec_.gain_checks);
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
    };
    const unsigned nt = std::max(1u, std::min<unsigned>(spec_.threads, static_cast<unsigned>(n)));
    std::size_t next = 0;
    std::mutex m;
    auto worker = [&] {
      for (;;) {
        std::size_t i;
        {
          std::lock_guard<std::mutex> lock(m);
          if (next >= n) return;
          i = next++;
        }
        job(i);
      }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 0; t + 1 < nt; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    for (const std::string& e : errors)
      if (!e.empty()) throw std::runtime_error(e);
    return terms;
  }

  int count() const { return count_; }
  double best_cost() const { return best_cost_; }
  const std::vector<double>& best() const { return best_; }
  const std::vector<ScenarioCost>& best_terms() const { return best_terms_; }
  bool exhausted() const { return count_ >= spec_.evals; }

 private:
  const TuneSpec& spec_;
  const std::vector<ScenarioCost>& own_;
  const UnitCube& cube_;
  ProgressBar progress_;
  int count_ = 0;
  double best_cost_ = 0;
  std::vector<double> best_;
  std::vector<ScenarioCost> best_terms_;
};

double nlopt_objective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  auto* obj = static_cast<Objective*>(data);
  if (obj->exhausted()) throw nlopt::forced_stop();
  return (*obj)(std::vector<double>(x, x + n));
}

void run_stage(nlopt::algorithm algo, std::vector<double>& u, int maxeval, Objective& obj, double step) {
  if (maxeval <= 0) return;
  nlopt::opt opt(algo, static_cast<unsigned>(u.size()));
  opt.set_lower_bounds(std::vector<double>(u.size(), 0.0));
  opt.set_upper_bounds(std::vector<double>(u.size(), 1.0));
  opt.set_min_objective(nlopt_objective, &obj);
  opt.set_maxeval(maxeval);
  if (step > 0) opt.set_initial_step(step);
  double f = 0;
  try {
    opt.optimize(u, f);
  } catch (const nlopt::forced_stop&) {
  } catch (const nlopt::roundoff_limited&) {
  }
}

}  // namespace

TuneResult tune(const TuneSpec& spec) {
  if (spec.scenarios.empty()) throw std::invalid_argument("tune needs at least one scenario");
  if (spec.keys.empty()) throw std::invalid_argument("tune needs at least one key");
  for (const TuneKey& k : spec.keys)  // the file would not carry a weight searched without the weighted fit
    if (k.key == kAllocationWeightKey && spec.allocation != control::AllocationPriority::kWeighted)
      throw std::invalid_argument("--box " + kAllocationWeightKey +
                                  " needs --allocation weighted (the weight acts in the weighted fit only)");
  const std::size_t n = spec.keys.size();
  TuneResult res;
  if (!spec.start.empty() && spec.start.size() != n) throw std::invalid_argument("tune: one start value per key");
  res.hand = key_values(spec.scenarios.front(), spec.keys);
  const UnitCube cube(spec.keys, res.hand, spec.start);
  const std::vector<double> u = cube.unit(res.hand);
  Objective obj(spec, res.own_terms, cube);
  // Each scenario with its own gains (the ratio's references), then the hand-set gains (the first scenario's,
  // clipped into the boxes): the reference cost, and (with the spec's allocation priority, if any) a member of the
  // population.
  if (is_ratio(spec.joint)) res.own_terms = obj.evaluate({}, Objective::Apply::kNothing);
  res.hand_terms = obj.evaluate(res.hand, Objective::Apply::kKeys);
  res.hand_cost = joint_cost(res.hand_terms, spec.joint, res.own_terms);
  obj(u);
  std::vector<double> ug = u;  // the global stage's first point: the start, or the hand-set gains
  if (!spec.start.empty()) {
    ug = cube.unit(spec.start);
    res.start_cost = obj(ug);
  }
  nlopt::srand(spec.seed);
  const int global = std::max(0, static_cast<int>(std::lround(spec.global_share * spec.evals)) - obj.count());
  run_stage(nlopt::GN_CRS2_LM, ug, global, obj, 0);
  res.global_evaluations = obj.count();
  std::vector<double> ul = cube.unit(obj.best());
  run_stage(n >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_SBPLX, ul, spec.evals - obj.count(), obj, 0.05);
  res.evaluations = obj.count();
  const bool searched_point_won = obj.best_cost() < res.hand_cost;
  if (searched_point_won) {
    res.best = obj.best();
    res.best_cost = obj.best_cost();
    res.best_terms = obj.best_terms();
  } else {  // nothing beat the hand-set gains as given (their clipped copy included)
    res.best = res.hand;
    res.best_cost = res.hand_cost;
    res.best_terms = res.hand_terms;
  }
  Scenario sc = spec.scenarios.front();
  const std::string refused = apply_values(sc, spec.keys, res.best);
  if (!refused.empty()) throw std::logic_error("tune: the best gains are refused: " + refused);
  res.tuned = sc.robot.controllers;
  if (spec.allocation && searched_point_won) {
    res.tuned_allocation = sc.robot.allocation;
    res.tuned_allocation->priority = *spec.allocation;
  }
  return res;
}

}  // namespace skid::sim
