// `skid-sim tune`: a search of one controller's gains over one or several scenarios (docs/tuning.md).
//
// The gains are the entries of the controller's parameter table (controllers.<c>.*) named by TuneKey; each lies in
// a box within the table's interval, searched in log space when the box is positive (the gains act by their order
// of magnitude), linearly otherwise. The search runs on the unit cube [0, 1]^n mapped onto the boxes, in two stages
// with NLopt: a derivative-free global stage (GN_CRS2_LM, controlled random search with local mutation, from a
// population that contains the hand-set gains) for a share of the evaluation budget, then a local stage
// (LN_BOBYQA; LN_SBPLX for one key) from the best point found, for the rest. The result is never worse than the
// hand-set gains: the best point evaluated is kept.
//
// The cost of one scenario (CostWeights; lengths in metres so that the terms add):
//   J = RMS |p~_xy| + w_sat * t_saturated / T_run + w_effort * (max |F1| / (m g) + max |F2| / (m g tau))
//       + w_margin * (share of the reference where the gain checks find growth: the sampled loop in firmware mode,
//         the continuous loop in paper mode; IOL only)
// A run that diverges or stops costs failure_m * (2 - t_end / T_run) (large, finite, and smaller the longer it
// lasted); gains that the table's ranges or rules refuse cost 3 failure_m. Over several scenarios (JointCost)
// the cost is their mean (robust tuning on average), their largest (the worst case), or the largest ratio of a
// scenario's cost to its cost with its own gains as the file gives them (no scenario made worse: a ratio <= 1
// everywhere is what "not worse than the hand-set gains" means scenario by scenario).
// With an allocation priority (TuneSpec::allocation) every point the search evaluates runs with that priority of
// the torque allocation (control/wheel_allocation.hpp: which of F1 and F2 is kept while the drives cannot give
// both), and the hand-set reference runs as the scenarios give it: the result is gains and priority together.
// Every evaluation is deterministic; the global stage's random draws are NLopt's, seeded with the seed: the same
// command gives the same gains.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "control/controllers_config.hpp"
#include "control/tracking_controller.hpp"
#include "control/wheel_allocation.hpp"
#include "scenario/scenario.hpp"

namespace skid::sim {

struct TuneKey {
  std::string key;  ///< the scenario file's dotted path, e.g. controllers.iol.Kp[0][0]
  double lo = 0, hi = 0;
  bool log = false;  ///< searched in log space (lo > 0)
};

struct CostWeights {
  double saturation_m = 0.05;  ///< w_sat [m] per unit share of the run saturated
  double effort_m = 0.005;     ///< w_effort [m] per unit of the normalised peak forces
  double margin_m = 0.1;       ///< w_margin [m] per unit share of the reference without margin
  double failure_m = 100;      ///< the cost scale of a run that stops [m]
};

/// The terms of one scenario's cost.
struct ScenarioCost {
  std::string scenario;
  bool completed = false;
  std::string failure;
  double rms_position_m = 0;  ///< RMS |p~_xy| over metrics.rms_window_s
  double saturated_share = 0, effort = 0, no_margin_share = 0;
  double cost = 0;
};

enum class JointCost { kMean, kMax, kWorstRatio, kMeanRatio };
/// Whether the joint cost compares each scenario with its own gains (needs their costs).
inline bool is_ratio(JointCost j) { return j == JointCost::kWorstRatio || j == JointCost::kMeanRatio; }

struct TuneSpec {
  std::vector<Scenario> scenarios;
  control::ControllerKind controller = control::ControllerKind::kIol;
  Mode mode = Mode::kPaper;
  std::vector<TuneKey> keys;
  CostWeights weights;
  int evals = 200;               ///< evaluation budget of both stages (the hand-set gains' evaluation included)
  double global_share = 0.6;     ///< the global stage's share of it
  std::uint64_t seed = 1;
  unsigned threads = 2;          ///< scenarios evaluated in parallel
  JointCost joint = JointCost::kMean;  ///< how the scenarios' costs combine
  bool gain_checks = true;       ///< the margin term (IOL)
  bool progress = true;          ///< the progress bar on stderr
  /// Where the search starts: the keys' values (clipped into the boxes), e.g. another design's gains; empty: the
  /// hand-set gains. Both are evaluated first; the result is still never worse than the hand-set gains.
  std::vector<double> start;
  /// The allocation's priority at every point searched (the hand-set gains included), where the drives' bounds
  /// shape the result (a start's offset removed at the drives' peak); empty: the scenarios'. The hand-set
  /// reference keeps the scenarios' own.
  std::optional<control::AllocationPriority> allocation;
};

struct TuneResult {
  std::vector<double> hand, best;  ///< the keys' values: the hand-set (of the first scenario) and the tuned
  double hand_cost = 0, best_cost = 0;
  double start_cost = 0;  ///< the joint cost at TuneSpec::start (when given)
  std::vector<ScenarioCost> hand_terms, best_terms;  ///< per scenario
  std::vector<ScenarioCost> own_terms;  ///< per scenario, with its own gains (the references of the ratio costs)
  int evaluations = 0;
  int global_evaluations = 0;
  control::ControllersConfig<double> tuned;  ///< the first scenario's controllers with the tuned values
  /// The first scenario's allocation with TuneSpec::allocation's priority, when that is part of the result (a
  /// point searched beat the hand-set reference); empty when the result is the hand-set gains as given.
  std::optional<control::AllocationConfig<double>> tuned_allocation;
};

/// The map between the search's unit cube [0, 1]^n and the keys' boxes: per key lo + u (hi - lo), or lo (hi / lo)^u
/// for a log box. The ends map to lo and hi exactly, and the hand-set point's coordinates (unit(hand)) map back to
/// the hand-set values themselves, clipped into their boxes: a gain the search leaves where it was stays as the file
/// wrote it, not its round trip through the logarithms (4 -> 3.999999999999999). So does a start point's (when not
/// empty), where its coordinate differs from the hand-set point's.
class UnitCube {
 public:
  UnitCube(std::vector<TuneKey> keys, const std::vector<double>& hand, const std::vector<double>& start = {});
  /// The point of the cube for the keys' values (each clipped into [0, 1]).
  std::vector<double> unit(const std::vector<double>& values) const;
  /// The keys' values at a point of the cube (each coordinate clipped into [0, 1]).
  std::vector<double> values(const std::vector<double>& u) const;

 private:
  std::vector<TuneKey> keys_;
  std::vector<double> hand_u_, hand_v_;    ///< the hand-set point in the cube and in the boxes
  std::vector<double> start_u_, start_v_;  ///< the start point's (empty without one)
};

/// The default keys of a controller and their boxes: the gains of its table (IOL: the diagonals of Kp and K0,
/// k12, alpha1, k_lateral; DFL: the diagonals of Kp, Kv, Ka; backstepping: k1, k2, k3, k4, k6), each box the decade
/// on either side of the scenario's value within the table's interval ([v / 10, 10 v]; a gain that is 0 or signed,
/// k12 or k_lateral = 0: [-10 a, 10 a] with a = max(1, |v|), cut to the table's interval, so [0, 10] for k_lateral =
/// 0). With a start (TuneSpec::start's scenario), each box spans both values: [min(v, s) / 10, 10 max(v, s)], and
/// a = max(1, |v|, |s|).
std::vector<TuneKey> default_keys(const Scenario& sc, control::ControllerKind kind, const Scenario* start = nullptr);

/// Parses KEY=LO:HI (KEY a number of controllers.<kind>.*, or allocation.thrust_weight_m2, LO <= HI within the
/// table's interval) into out; "" or why not, naming the key.
std::string parse_box(const std::string& text, const Scenario& sc, control::ControllerKind kind, TuneKey& out);

/// The keys' values in sc.
std::vector<double> key_values(const Scenario& sc, const std::vector<TuneKey>& keys);
/// The scenario with the keys set to values; "" or why the result is refused (the key and its rule).
std::string apply_values(Scenario& sc, const std::vector<TuneKey>& keys, const std::vector<double>& values);

/// One scenario's cost with its controllers as they are.
ScenarioCost scenario_cost(const Scenario& sc, control::ControllerKind kind, Mode mode, const CostWeights& w,
                           bool gain_checks);

/// The joint cost of per-scenario costs: their mean, their largest, (kWorstRatio) the largest ratio terms[i].cost /
/// own[i].cost, own being each scenario's cost with its own gains (same order and size as terms), or (kMeanRatio)
/// the mean of those ratios while none is above 1, else the largest (> 1, so above every admissible mean).
double joint_cost(const std::vector<ScenarioCost>& terms, JointCost joint,
                  const std::vector<ScenarioCost>& own = {});

/// Runs the two stages. Throws std::invalid_argument on a spec that cannot run (no scenario, no key, the allocation's
/// weight searched without TuneSpec::allocation = kWeighted).
TuneResult tune(const TuneSpec& spec);

}  // namespace skid::sim
