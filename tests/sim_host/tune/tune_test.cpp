// skid-sim tune: on a short firmware-mode scenario a small budget lowers the cost below the hand-set gains'; the
// gains file it writes, read back over the scenario, gives the reported cost exactly; the same seed gives the same
// gains; the boxes follow the parameter tables; the unit cube maps its ends and the hand-set point to the boxes'
// ends and the hand-set values exactly; a start point is evaluated as given and the result is the better of it and
// the hand-set gains; an allocation priority searched with the gains is kept only where it beats the hand-set gains
// as written, and the file then carries it; a gains file changes only the keys it gives; the repository's tuned
// gains files (scenarios/tuned) still give the RMS their headers report.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "scenario/gains_file.hpp"
#include "scenario/scenario_parser.hpp"
#include "tune/tune.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;

namespace {

/// atrv2-poly cut to its first 6 s (the robot starts 0.1 rad off the heading).
sim::Scenario short_poly() {
  sim::Scenario sc = sim::load_scenario(SKID_SOURCE_DIR "/scenarios/atrv2-poly.yaml");
  sc.robot.duration_s = 6;
  sc.metrics.rms_window_s = {0, 6};
  sc.metrics.path_window_s = {0, 6};
  CHECK_TRUE(sc.check().ok());
  return sc;
}

sim::TuneSpec spec_for(const sim::Scenario& sc, control::ControllerKind kind, int evals) {
  sim::TuneSpec s;
  s.scenarios = {sc};
  s.controller = kind;
  s.mode = sim::Mode::kFirmware;
  s.keys = sim::default_keys(sc, kind);
  s.evals = evals;
  s.seed = 7;
  s.threads = 1;
  s.progress = false;
  return s;
}

}  // namespace

TEST_GROUP(Tune){};

TEST(Tune, ABudgetLowersTheCostAndTheGainsFileReproducesIt) {
  const sim::Scenario sc = short_poly();
  const sim::TuneSpec spec = spec_for(sc, control::ControllerKind::kIol, 24);
  const sim::TuneResult r = sim::tune(spec);
  CHECK_EQUAL(24, r.evaluations);
  CHECK_TRUE(r.best_cost < r.hand_cost);
  // The hand-set cost is the scenario's own.
  const sim::ScenarioCost hand = sim::scenario_cost(sc, control::ControllerKind::kIol, spec.mode, spec.weights, true);
  DOUBLES_EQUAL(hand.cost, r.hand_cost, 0);
  // The gains file over the scenario gives the tuned cost, to the bit.
  sim::Scenario again = sc;
  sim::apply_gains_text(again, sim::gains_fragment(r.tuned, control::ControllerKind::kIol, "tuned"), "tuned.yaml");
  const sim::ScenarioCost tuned = sim::scenario_cost(again, control::ControllerKind::kIol, spec.mode, spec.weights, true);
  DOUBLES_EQUAL(r.best_cost, tuned.cost, 0);
  DOUBLES_EQUAL(r.best_terms.front().rms_position_m, tuned.rms_position_m, 0);
}

TEST(Tune, TheSameSeedGivesTheSameGains) {
  const sim::Scenario sc = short_poly();
  const sim::TuneSpec spec = spec_for(sc, control::ControllerKind::kBackstepping, 12);
  const sim::TuneResult a = sim::tune(spec);
  const sim::TuneResult b = sim::tune(spec);
  CHECK_EQUAL(a.best.size(), b.best.size());
  for (std::size_t i = 0; i < a.best.size(); ++i) DOUBLES_EQUAL(a.best[i], b.best[i], 0);
  DOUBLES_EQUAL(a.best_cost, b.best_cost, 0);
}

TEST(Tune, JointCostIsTheMeanTheLargestOrTheWorstRatio) {
  std::vector<sim::ScenarioCost> t(3), own(3);
  t[0].cost = 1;
  t[1].cost = 4;
  t[2].cost = 2.5;
  own[0].cost = 0.5;  // ratios 2, 1.6, 0.5: the first scenario is made worse the most
  own[1].cost = 2.5;
  own[2].cost = 5;
  DOUBLES_EQUAL(2.5, sim::joint_cost(t, sim::JointCost::kMean), 1e-15);
  DOUBLES_EQUAL(4, sim::joint_cost(t, sim::JointCost::kMax), 0);
  DOUBLES_EQUAL(2, sim::joint_cost(t, sim::JointCost::kWorstRatio, own), 1e-15);
  CHECK_THROWS(std::invalid_argument, sim::joint_cost(t, sim::JointCost::kWorstRatio));
  // the mean ratio counts only while no scenario is worse: here one is (2), so the largest ratio
  DOUBLES_EQUAL(2, sim::joint_cost(t, sim::JointCost::kMeanRatio, own), 1e-15);
  own[0].cost = 1.25;  // ratios 0.8, 1.6 -> 1.6 still
  DOUBLES_EQUAL(1.6, sim::joint_cost(t, sim::JointCost::kMeanRatio, own), 1e-15);
  own[1].cost = 5;  // ratios 0.8, 0.8, 0.5: every scenario better, their mean
  DOUBLES_EQUAL(2.1 / 3, sim::joint_cost(t, sim::JointCost::kMeanRatio, own), 1e-15);
  CHECK_THROWS(std::invalid_argument, sim::joint_cost(t, sim::JointCost::kMeanRatio));
}

TEST(Tune, BoxesComeFromTheTables) {
  const sim::Scenario sc = short_poly();
  const std::vector<sim::TuneKey> keys = sim::default_keys(sc, control::ControllerKind::kIol);
  // Kp = 4 I: [0.4, 40] in log space; k12 = -10: [-100, 100] linear (the table allows negative values).
  STRCMP_EQUAL("controllers.iol.Kp[0][0]", keys.front().key.c_str());
  DOUBLES_EQUAL(0.4, keys.front().lo, 1e-12);
  DOUBLES_EQUAL(40, keys.front().hi, 1e-12);
  CHECK_TRUE(keys.front().log);
  bool k12 = false;
  for (const auto& k : keys)
    if (k.key == "controllers.iol.k12") {
      k12 = true;
      DOUBLES_EQUAL(-100, k.lo, 0);
      DOUBLES_EQUAL(100, k.hi, 0);
      CHECK_FALSE(k.log);
    }
  CHECK_TRUE(k12);
  sim::TuneKey k;
  STRCMP_EQUAL("", sim::parse_box("controllers.iol.K0[1][1]=2:30", sc, control::ControllerKind::kIol, k).c_str());
  DOUBLES_EQUAL(2, k.lo, 0);
  DOUBLES_EQUAL(30, k.hi, 0);
  STRCMP_EQUAL("--box controllers.iol.K0[1][1]: LO and HI must lie in (0, 1e4] (got '0:30')",
               sim::parse_box("controllers.iol.K0[1][1]=0:30", sc, control::ControllerKind::kIol, k).c_str());
  STRCMP_EQUAL("--box controllers.dfl.Kp[0][0]: only the tuned controller's keys controllers.iol.* and "
               "allocation.thrust_weight_m2 can be searched",
               sim::parse_box("controllers.dfl.Kp[0][0]=1:2", sc, control::ControllerKind::kIol, k).c_str());
  STRCMP_EQUAL("--box controllers.iol.alpha1: LO must be <= HI (got '3:1')",
               sim::parse_box("controllers.iol.alpha1=3:1", sc, control::ControllerKind::kIol, k).c_str());
}

TEST(Tune, TheUnitCubeGivesTheEndsAndTheHandSetValuesExactly) {
  // The atrv2 gains in their default boxes; 4 in [0.4, 40] is one whose round trip through the logarithms is an
  // ulp off (3.999999999999999), 27 in [2.7, 270] one whose upper end is (270.00000000000006).
  const std::vector<sim::TuneKey> keys = {{"a", 0.4, 40, true}, {"b", 2.7, 270, true}, {"c", 0.0005, 0.05, true},
                                          {"d", -100, 100, false}, {"e", 1.5, 150, true}};
  const std::vector<double> hand = {4, 27, 0.005, -10, 15};
  const sim::UnitCube cube(keys, hand);
  const std::vector<double> u = cube.unit(hand);
  const std::vector<double> back = cube.values(u);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    DOUBLES_EQUAL(hand[i], back[i], 0);
    CHECK_TRUE(u[i] > 0 && u[i] < 1);
  }
  const std::vector<double> lo = cube.values(std::vector<double>(keys.size(), 0.0));
  const std::vector<double> hi = cube.values(std::vector<double>(keys.size(), 1.0));
  const std::vector<double> out = cube.values(std::vector<double>(keys.size(), 7.0));  // clipped to the upper end
  for (std::size_t i = 0; i < keys.size(); ++i) {
    DOUBLES_EQUAL(keys[i].lo, lo[i], 0);
    DOUBLES_EQUAL(keys[i].hi, hi[i], 0);
    DOUBLES_EQUAL(keys[i].hi, out[i], 0);
  }
  // Inside: the log map is lo (hi / lo)^u, the linear one lo + u (hi - lo).
  std::vector<double> mid = u;
  mid[0] = 0.25;
  mid[3] = 0.25;
  const std::vector<double> v = cube.values(mid);
  DOUBLES_EQUAL(0.4 * std::pow(100.0, 0.25), v[0], 1e-12);
  DOUBLES_EQUAL(-50, v[3], 1e-12);
  DOUBLES_EQUAL(27, v[1], 0);
  // A hand-set value outside its box comes back clipped into it.
  const sim::UnitCube outside({{"a", 0.4, 40, true}}, {55});
  DOUBLES_EQUAL(40, outside.values(outside.unit({55})).front(), 0);
}

TEST(Tune, AStartIsEvaluatedAsGivenAndNeverMakesTheResultWorseThanTheHandSetGains) {
  // Two evaluations: the hand-set gains and the start, nothing else; the result is the better of the two, each
  // exactly as given (the start's values are not their round trip through the cube). The whole 40 s of atrv2-poly:
  // over its first 6 s the effort term outweighs what the stiffer gains gain.
  const sim::Scenario sc = sim::load_scenario(SKID_SOURCE_DIR "/scenarios/atrv2-poly.yaml");
  auto with_start = [&](const char* iol_gains) {
    sim::Scenario start = sc;
    sim::apply_gains_text(start, std::string("controllers:\n  iol: ") + iol_gains + "\n", "start.yaml");
    sim::TuneSpec spec = spec_for(sc, control::ControllerKind::kIol, 2);
    spec.keys = sim::default_keys(sc, control::ControllerKind::kIol, &start);  // the boxes span both
    spec.start = sim::key_values(start, spec.keys);
    const sim::TuneResult r = sim::tune(spec);
    CHECK_EQUAL(2, r.evaluations);
    const sim::ScenarioCost own = sim::scenario_cost(start, control::ControllerKind::kIol, spec.mode, spec.weights, true);
    DOUBLES_EQUAL(own.cost, r.start_cost, 0);
    return std::make_pair(spec, r);
  };
  // The paper's Kp = K0 = 40 I remove the start's offset faster than the hand-set 4 I and 15 I.
  const auto [faster, a] = with_start("{Kp: [40, 40, 40], K0: [40, 40]}");
  CHECK_TRUE(a.start_cost < a.hand_cost);
  DOUBLES_EQUAL(a.start_cost, a.best_cost, 0);
  for (std::size_t i = 0; i < a.best.size(); ++i) DOUBLES_EQUAL(faster.start[i], a.best[i], 0);
  DOUBLES_EQUAL(40, a.tuned.iol.Kp(0, 0), 0);
  // Kp[0][0]'s box spans the hand-set 4 and the start's 40: [4 / 10, 10 x 40].
  STRCMP_EQUAL("controllers.iol.Kp[0][0]", faster.keys[0].key.c_str());
  DOUBLES_EQUAL(0.4, faster.keys[0].lo, 1e-15);
  DOUBLES_EQUAL(400, faster.keys[0].hi, 1e-12);
  // Kp = I, K0 = 2 I leave it: the hand-set gains stay.
  const auto [slower, b] = with_start("{Kp: [1, 1, 1], K0: [2, 2]}");
  CHECK_TRUE(b.start_cost > b.hand_cost);
  DOUBLES_EQUAL(b.hand_cost, b.best_cost, 0);
  for (std::size_t i = 0; i < b.best.size(); ++i) DOUBLES_EQUAL(b.hand[i], b.best[i], 0);
  DOUBLES_EQUAL(4, b.tuned.iol.Kp(0, 0), 0);
  // One start value per key.
  sim::TuneSpec bad = faster;
  bad.start.pop_back();
  CHECK_THROWS(std::invalid_argument, sim::tune(bad));
}

TEST(Tune, AnAllocationPriorityIsPartOfTheResultOnlyWhereItBeatsTheHandSetGains) {
  // One key in a box of one point: every point searched is the hand-set gains, with the thrust priority. The
  // reference is the scenario as written (yaw priority).
  auto tuned_with_thrust = [](const sim::Scenario& sc) {
    sim::TuneSpec spec = spec_for(sc, control::ControllerKind::kBackstepping, 2);
    const double k1 = sc.robot.controllers.backstepping.k1;
    spec.keys = {{"controllers.backstepping.k1", k1, k1, true}};
    spec.allocation = control::AllocationPriority::kThrust;
    const sim::TuneResult r = sim::tune(spec);
    const sim::ScenarioCost as_written =
        sim::scenario_cost(sc, control::ControllerKind::kBackstepping, spec.mode, spec.weights, true);
    DOUBLES_EQUAL(as_written.cost, r.hand_cost, 0);
    sim::Scenario thrust = sc;
    thrust.robot.allocation.priority = control::AllocationPriority::kThrust;
    const sim::ScenarioCost with_thrust =
        sim::scenario_cost(thrust, control::ControllerKind::kBackstepping, spec.mode, spec.weights, true);
    return std::make_tuple(spec, r, as_written, with_thrust);
  };
  // Gains that ask for more than the drives give at the start (atrv2-poly's offset): the allocation limits u, and
  // keeping F1 removes the offset sooner than keeping the yaw moment.
  sim::Scenario stiff = short_poly();
  sim::apply_gains_text(stiff, "controllers:\n  backstepping: {k1: 80, k2: 33, k3: 6.4, k4: 25, k6: 250, k7: 400}\n",
                        "stiff.yaml");
  const auto [spec, r, yaw, thrust] = tuned_with_thrust(stiff);
  CHECK_TRUE(yaw.saturated_share > 0);
  CHECK_TRUE(thrust.rms_position_m < 0.9 * yaw.rms_position_m);
  DOUBLES_EQUAL(thrust.cost, r.best_cost, 0);
  CHECK_TRUE(r.tuned_allocation.has_value());
  CHECK_TRUE(r.tuned_allocation->priority == control::AllocationPriority::kThrust);
  DOUBLES_EQUAL(stiff.robot.allocation.thrust_weight_m2, r.tuned_allocation->thrust_weight_m2, 0);
  // The file carries the priority: read back over the scenario as written, it gives the tuned cost to the bit.
  const std::string text = sim::gains_fragment(r.tuned, control::ControllerKind::kBackstepping, "tuned",
                                               &*r.tuned_allocation);
  CHECK_TRUE(text.find("allocation:\n  priority: thrust\n") != std::string::npos);
  sim::Scenario again = stiff;
  sim::apply_gains_text(again, text, "tuned.yaml");
  CHECK_TRUE(again.robot.allocation.priority == control::AllocationPriority::kThrust);
  DOUBLES_EQUAL(r.best_cost, sim::scenario_cost(again, control::ControllerKind::kBackstepping, spec.mode,
                                                spec.weights, true).cost, 0);
  // The hand-set gains never meet the drives' bounds: the allocation inverts (9) exactly whatever its priority, the
  // costs are equal, and the result is the hand-set gains without a priority.
  const auto [spec2, r2, yaw2, thrust2] = tuned_with_thrust(short_poly());
  DOUBLES_EQUAL(0, yaw2.saturated_share, 0);
  DOUBLES_EQUAL(yaw2.cost, thrust2.cost, 0);
  DOUBLES_EQUAL(r2.hand_cost, r2.best_cost, 0);
  CHECK_FALSE(r2.tuned_allocation.has_value());
  // The weighted fit's weight is searched only with that fit (the file would not carry it otherwise).
  sim::TuneSpec weight = spec2;
  weight.keys = {{"controllers.backstepping.k1", 3, 3, true}, {"allocation.thrust_weight_m2", 0.01, 10, true}};
  CHECK_THROWS(std::invalid_argument, sim::tune(weight));
  weight.allocation = control::AllocationPriority::kWeighted;
  weight.evals = 2;
  CHECK_TRUE(sim::tune(weight).evaluations == 2);
}

TEST(Tune, GainsFileChangesOnlyTheKeysItGives) {
  sim::Scenario sc = short_poly();
  const control::ControllersConfig<double> before = sc.robot.controllers;
  sim::apply_gains_text(sc, "controllers:\n  iol: {K0: [20, 30]}\n", "g.yaml");
  DOUBLES_EQUAL(20, sc.robot.controllers.iol.K0(0, 0), 0);
  DOUBLES_EQUAL(30, sc.robot.controllers.iol.K0(1, 1), 0);
  DOUBLES_EQUAL(before.iol.Kp(0, 0), sc.robot.controllers.iol.Kp(0, 0), 0);
  DOUBLES_EQUAL(before.dfl.Kp(0, 0), sc.robot.controllers.dfl.Kp(0, 0), 0);
  // A bad key or value is refused, naming it from the file's root; the scenario keeps its gains.
  try {
    sim::apply_gains_text(sc, "controllers:\n  iol: {K0: [0, 1]}\n", "bad.yaml");
    FAIL("accepted K0 = 0");
  } catch (const sim::ScenarioError& e) {
    CHECK_TRUE(std::string(e.what()).find("controllers.iol.K0") != std::string::npos);
  }
  DOUBLES_EQUAL(20, sc.robot.controllers.iol.K0(0, 0), 0);
  CHECK_THROWS(sim::ScenarioError, sim::apply_gains_text(sc, "controllers:\n  iol: {Kq: 1}\n", "bad.yaml"));
  // The allocation's keys, as the file writes them; a bad one changes neither section.
  sim::apply_gains_text(sc, "allocation: {priority: weighted, thrust_weight_m2: 2}\n", "a.yaml");
  CHECK_TRUE(sc.robot.allocation.priority == control::AllocationPriority::kWeighted);
  DOUBLES_EQUAL(2, sc.robot.allocation.thrust_weight_m2, 0);
  DOUBLES_EQUAL(before.dfl.Kp(0, 0), sc.robot.controllers.dfl.Kp(0, 0), 0);
  try {
    sim::apply_gains_text(sc, "controllers:\n  iol: {K0: [7, 7]}\nallocation: {priority: steer}\n", "bad.yaml");
    FAIL("accepted priority: steer");
  } catch (const sim::ScenarioError& e) {
    const std::string what = e.what();
    CHECK_TEXT(what.find("allocation.priority") != std::string::npos, what.c_str());
    CHECK_TEXT(what.find("yaw, thrust, weighted") != std::string::npos, what.c_str());
  }
  CHECK_TRUE(sc.robot.allocation.priority == control::AllocationPriority::kWeighted);
  DOUBLES_EQUAL(20, sc.robot.controllers.iol.K0(0, 0), 0);
  CHECK_THROWS(sim::ScenarioError, sim::apply_gains_text(sc, "trajectory: {type: sine}\n", "bad.yaml"));
}

TEST(Tune, TheRepositorysTunedGainsFilesGiveTheRmsTheirHeadersReport) {
  // Each file's header: "# command: skid-sim tune SCENARIO... --controller C ...", then "# NAME: RMS |p~_xy|
  // hand-set H m, tuned T m ..." per scenario. The first scenario with the file's gains must give T again (H where
  // tools/tune-joint's gate refused the result and the file holds the hand-set gains); a change of the firmware's
  // behaviour that moves it means the file is stale (re-run the command in its header).
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(SKID_SOURCE_DIR "/scenarios/tuned")) {
    if (e.path().extension() != ".yaml") continue;
    std::ifstream in(e.path());
    std::string command, line;
    std::getline(in, command);
    std::istringstream words(command);
    std::string w, scenario_path, controller;
    bool after_tune = false;
    while (words >> w) {
      if (w == "--controller") words >> controller;
      else if (after_tune && scenario_path.empty() && w.rfind("--", 0) != 0) scenario_path = w;
      if (w == "tune") after_tune = true;
    }
    const std::string what = e.path().filename().string();
    CHECK_TEXT(!scenario_path.empty() && !controller.empty(), what.c_str());
    sim::Scenario sc = sim::load_scenario(std::string(SKID_SOURCE_DIR) + "/" + scenario_path);
    sim::apply_gains_file(sc, e.path().string());
    double reported = -1, hand = -1;
    bool holds_hand_set = false;
    const std::string prefix = "# " + std::string(sc.robot.name) + ": RMS |p~_xy| hand-set ";
    while (std::getline(in, line)) {
      if (reported < 0 && line.rfind(prefix, 0) == 0) {
        const std::size_t at = line.find(", tuned ");
        hand = std::stod(line.substr(prefix.size()));
        if (at != std::string::npos) reported = std::stod(line.substr(at + 8));
      }
      if (line.rfind("# this file holds the hand-set gains", 0) == 0) holds_hand_set = true;
    }
    if (holds_hand_set) reported = hand;
    CHECK_TEXT(reported > 0, what.c_str());
    control::ControllerKind kind{};
    CHECK_TEXT(control::parse_controller_kind(controller.c_str(), kind), what.c_str());
    const sim::ScenarioCost c = sim::scenario_cost(sc, kind, sim::Mode::kFirmware, sim::CostWeights{}, false);
    CHECK_TEXT(c.completed, what.c_str());
    if (!(std::fabs(c.rms_position_m - reported) <= 0.02 * reported + 1e-4))
      std::printf("%s: RMS %.6g m, header %.6g m\n", what.c_str(), c.rms_position_m, reported);
    CHECK_TEXT(std::fabs(c.rms_position_m - reported) <= 0.02 * reported + 1e-4, what.c_str());
    ++files;
  }
  CHECK(files >= 15);
}
