// The scenario parser: the built-in files parse with the paper's values; bad input is rejected with the
// key's path and the allowed range.
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "config_file/param_text.hpp"
#include "config_file/robot_file.hpp"
#include "config_file/yaml_params.hpp"
#include "scenario/scenario_parser.hpp"
#include "support/param_support.hpp"
#include "support/temp_dir.hpp"

#include <CppUTest/TestHarness.h>

using skid::sim::ScenarioError;

namespace {
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const char* kBase = R"(
name: t
duration_s: 5
initial_state: {X_m: 0, Y_m: 0, theta_rad: 0, vx_mps: 1, vy_mps: 0, omega_radps: 0}
trajectory: {type: sine}
)";

/// Message of the error parsing kBase + extra, or "" if it parses.
std::string error_of(const std::string& extra, const std::string& base = kBase) {
  try {
    skid::sim::parse_scenario(base + extra, "test.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_GROUP(ScenarioParser){};

TEST(ScenarioParser, BuiltInScenariosCarryThePapersValues) {
  const auto poly = skid::sim::load_scenario(SKID_SOURCE_DIR "/scenarios/paper-poly.yaml");
  DOUBLES_EQUAL(0.17, poly.initial_state[2], 0);
  DOUBLES_EQUAL(-2.2, poly.initial_state[5], 0);
  DOUBLES_EQUAL(40.0, poly.robot.controllers.iol.K0(1, 1), 0);
  DOUBLES_EQUAL(-10.0, poly.robot.controllers.iol.k12, 0);
  DOUBLES_EQUAL(13.0, poly.robot.controllers.dfl.Ka(1, 1), 0);
  DOUBLES_EQUAL(4.05, poly.robot.controllers.backstepping.k7, 0);
  DOUBLES_EQUAL(17.0, poly.metrics.rms_window_s[1], 0);
  const auto sine = skid::sim::load_scenario(SKID_SOURCE_DIR "/scenarios/paper-sine.yaml");
  DOUBLES_EQUAL(150.0, sine.robot.controllers.iol.Kp(1, 1), 0);
  DOUBLES_EQUAL(1.8, sine.terrain.at(10.0, 0.0).mu, 0);
  DOUBLES_EQUAL(0.9, sine.terrain.at(9.999, 0.0).mu, 0);
  for (const char* n : {"paper-circle-w1", "paper-circle-w2", "paper-circle-w3"}) {
    const auto c = skid::sim::load_scenario(std::string(SKID_SOURCE_DIR "/scenarios/") + n + ".yaml");
    DOUBLES_EQUAL(2.0, c.robot.controllers.iol.K0(0, 0), 0);
    DOUBLES_EQUAL(100.0, c.robot.controllers.iol.k22, 0);
  }
}

TEST(ScenarioParser, MinimalFileParses) { STRCMP_EQUAL("", error_of("").c_str()); }

TEST(ScenarioParser, UnknownKeysAreRejectedWithTheirPath) {
  STRCMP_CONTAINS("test.yaml: colour", error_of("colour: red\n").c_str());
  STRCMP_CONTAINS("unknown key; allowed keys here:", error_of("colour: red\n").c_str());
  STRCMP_CONTAINS("controllers.iol.k33: unknown key", error_of("controllers: {iol: {k33: 1}}\n").c_str());
  STRCMP_CONTAINS("timing.rate: unknown key", error_of("timing: {rate: 100}\n").c_str());
}

TEST(ScenarioParser, OutOfRangeValuesNameTheRange) {
  STRCMP_CONTAINS("controllers.iol.k11: must be [1e-3, 1e6]", error_of("controllers: {iol: {k11: -3}}\n").c_str());
  STRCMP_CONTAINS("vehicle.mass_kg", error_of("vehicle: {mass_kg: 0}\n").c_str());
  STRCMP_CONTAINS("must be [0.1, 1e5]", error_of("vehicle: {mass_kg: 0}\n").c_str());
  STRCMP_CONTAINS("timing.actuation_delay_periods", error_of("timing: {actuation_delay_periods: 2}\n").c_str());
  STRCMP_CONTAINS("[0, 1]", error_of("timing: {actuation_delay_periods: 2}\n").c_str());
  STRCMP_CONTAINS("vehicle.d0_m: must be < a_m (0 < d0_m < a_m", error_of("vehicle: {d0_m: 0.5}\n").c_str());
  STRCMP_CONTAINS("controllers.dfl", error_of("controllers: {dfl: {Kp: [300, 195], Kv: [1, 1], Ka: [1, 1]}}\n").c_str());
  STRCMP_CONTAINS("controllers.backstepping.k5", error_of("controllers: {backstepping: {k5: -1}}\n").c_str());
  STRCMP_CONTAINS("estimates.beta", error_of("estimates: {beta: -1}\n").c_str());
}

TEST(ScenarioParser, TimingMustFitTheSubstep) {
  STRCMP_CONTAINS("timing.rate_hz: must be such that the control period 1/rate_hz is a whole multiple",
                  error_of("timing: {rate_hz: 300}\n").c_str());
  STRCMP_EQUAL("", error_of("timing: {rate_hz: 250}\n").c_str());
  STRCMP_CONTAINS("timing.substep_s", error_of("timing: {substep_s: 1}\n").c_str());
}

TEST(ScenarioParser, TrajectoryAndTerrainErrors) {
  const std::string no_traj = "name: t\nduration_s: 5\ninitial_state: {X_m: 0}\n";
  STRCMP_CONTAINS("trajectory: missing", error_of("", no_traj).c_str());
  STRCMP_CONTAINS("trajectory.type: 'spiral' is not allowed",
                  error_of("", no_traj + "trajectory: {type: spiral}\n").c_str());
  STRCMP_CONTAINS("trajectory.waypoints", error_of("", no_traj + "trajectory: {type: spline, waypoints: [[0, 0, 0]]}\n").c_str());
  STRCMP_CONTAINS("trajectory.radius_m", error_of("", no_traj + "trajectory: {type: circle, radius_m: -1}\n").c_str());
  STRCMP_CONTAINS("terrain.step_x_m: only allowed with type: step",
                  error_of("terrain: {type: bump, step_x_m: 3}\n").c_str());
  STRCMP_CONTAINS("terrain.mu_values", error_of("terrain: {type: grid, x0_m: 0, y0_m: 0, dx_m: 1, dy_m: 1, nx: 2, ny: 2, "
                                                "mu_values: [1, 1, 1], fr_values: [0.1, 0.1, 0.1, 0.1]}\n")
                                           .c_str());
}

TEST(ScenarioParser, GridTerrainInterpolatesBilinearly) {
  const auto sc = skid::sim::parse_scenario(
      std::string(kBase) + "terrain: {type: grid, x0_m: 0, y0_m: 0, dx_m: 2, dy_m: 2, nx: 2, ny: 2, "
                           "mu_values: [0.2, 0.4, 0.6, 0.8], fr_values: [0.1, 0.1, 0.1, 0.3]}\n",
      "grid");
  DOUBLES_EQUAL(0.5, sc.terrain.at(1.0, 1.0).mu, 1e-12);    // mean of the four corners
  DOUBLES_EQUAL(0.3, sc.terrain.at(1.0, 0.0).mu, 1e-12);    // middle of the first row
  DOUBLES_EQUAL(0.8, sc.terrain.at(5.0, 5.0).mu, 1e-12);    // clamped outside
  DOUBLES_EQUAL(0.15, sc.terrain.at(1.0, 1.0).fr, 1e-12);
  // A diverged state's position: no friction (NaN, which the run's divergence check reports), never an index
  // computed from NaN (undefined behaviour, a wild read). Infinities clamp like any far position.
  CHECK_TRUE(std::isnan(sc.terrain.at(kNan, 1.0).mu));
  CHECK_TRUE(std::isnan(sc.terrain.at(1.0, kNan).fr));
  DOUBLES_EQUAL(0.8, sc.terrain.at(kInf, kInf).mu, 1e-12);
  DOUBLES_EQUAL(0.2, sc.terrain.at(-kInf, -kInf).mu, 1e-12);
}

TEST(ScenarioParser, NotANumberAndMissingFile) {
  STRCMP_CONTAINS("duration_s", error_of("", "name: t\nduration_s: soon\n").c_str());
  STRCMP_CONTAINS("is not a number", error_of("", "name: t\nduration_s: soon\n").c_str());
  try {
    skid::sim::load_scenario("/nonexistent/x.yaml");
    FAIL("expected an error");
  } catch (const ScenarioError& e) {
    STRCMP_CONTAINS("/nonexistent/x.yaml: cannot open", e.what());
  }
}

namespace {

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

/// The scenario's own keys (everything but the robot part) as YAML.
std::string plant_part_yaml(skid::sim::Scenario& sc) {
  std::string out;
  for (const skid::config::Param& p : skid::sim::Scenario::params()) {
    if (p.inlined || p.type != skid::config::ParamType::kSection) continue;
    out += std::string(p.key) + ":\n";
    std::istringstream lines(skid::config_file::write_yaml(*p.table, p.sub(&sc)));
    for (std::string line; std::getline(lines, line);) out += "  " + line + "\n";
  }
  return out;
}

const char* const kBuiltIn[] = {"paper-circle-w1", "paper-circle-w2", "paper-circle-w3", "paper-poly", "paper-sine",
                                "example-yard-loop"};

}  // namespace

TEST(ScenarioParser, AnIncludedRobotFileGivesTheSameScenarioAsTheEmbeddedKeys) {
  const skid::test::TempDir tmp("scenario");
  const std::string& dir = tmp.path();
  CHECK_FALSE(dir.empty());
  for (const char* name : kBuiltIn) {
    skid::sim::Scenario embedded = skid::sim::load_scenario(std::string(SKID_SOURCE_DIR "/scenarios/") + name + ".yaml");
    write(dir + "/robot.yaml", skid::config_file::robot_config_yaml(embedded.robot, "test"));
    write(dir + "/scenario.yaml", "robot: robot.yaml\n" + plant_part_yaml(embedded));
    skid::sim::Scenario included = skid::sim::load_scenario(dir + "/scenario.yaml");
    STRCMP_EQUAL("robot.yaml", included.robot_file.c_str());
    included.robot_file.clear();
    embedded.description.clear();  // free text, not part of the plant mappings written above
    STRCMP_EQUAL_TEXT("", skid::test::first_difference(skid::sim::Scenario::params(), &embedded, &included).c_str(), name);
  }
}

TEST(ScenarioParser, RobotKeysGivenInBothFilesAreAnErrorNamingBoth) {
  const skid::test::TempDir tmp("scenario");
  const std::string& dir = tmp.path();
  CHECK_FALSE(dir.empty());
  write(dir + "/robot.yaml", "name: r\nduration_s: 5\ntrajectory: {type: sine}\nvehicle:\n  mass_kg: 100\n");
  write(dir + "/a.yaml", "robot: robot.yaml\ninitial_state: {vx_mps: 1}\nvehicle: {mass_kg: 90}\n");
  try {
    skid::sim::load_scenario(dir + "/a.yaml");
    FAIL("expected an error");
  } catch (const ScenarioError& e) {
    STRCMP_CONTAINS("vehicle.mass_kg: given twice, in " , e.what());
    STRCMP_CONTAINS((dir + "/a.yaml (line 3) and in " + dir + "/robot.yaml (line 5); give it in one place").c_str(), e.what());
  }
  // Other keys of the same sections merge; the plant's timing.substep_s beside the robot's timing.rate_hz.
  write(dir + "/b.yaml", "robot: robot.yaml\ninitial_state: {vx_mps: 1}\nvehicle: {b_m: 0.6}\ntiming: {substep_s: 2.0e-4}\n");
  write(dir + "/robot.yaml", "name: r\nduration_s: 5\ntrajectory: {type: sine}\nvehicle: {mass_kg: 100}\ntiming: {rate_hz: 250}\n");
  const auto sc = skid::sim::load_scenario(dir + "/b.yaml");
  DOUBLES_EQUAL(100.0, sc.robot.vehicle.mass_kg, 0.0);
  DOUBLES_EQUAL(0.6, sc.robot.vehicle.b_m, 0.0);
  DOUBLES_EQUAL(250.0, sc.robot.timing.rate_hz, 0.0);
  DOUBLES_EQUAL(2.0e-4, sc.timing.substep_s, 0.0);
  // The robot file holds robot keys only.
  write(dir + "/robot.yaml", "name: r\nduration_s: 5\ntrajectory: {type: sine}\ntiming: {substep_s: 1.0e-4}\n");
  try {
    skid::sim::load_scenario(dir + "/b.yaml");
    FAIL("expected an error");
  } catch (const ScenarioError& e) {
    STRCMP_CONTAINS("robot.yaml: timing.substep_s: unknown key; allowed keys here: rate_hz, actuation_delay_periods",
                    e.what());
  }
  write(dir + "/robot.yaml", "name: r\nduration_s: 5\ntrajectory: {type: sine}\nterrain: {type: constant}\n");
  STRCMP_CONTAINS("robot.yaml: terrain: unknown key", [&] {
    try {
      skid::sim::load_scenario(dir + "/b.yaml");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  }().c_str());
  write(dir + "/c.yaml", "robot: missing.yaml\ninitial_state: {vx_mps: 1}\n");
  STRCMP_CONTAINS("missing.yaml: cannot open", [&] {
    try {
      skid::sim::load_scenario(dir + "/c.yaml");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  }().c_str());
}

TEST(ScenarioParser, ScenarioRulesBetweenRobotAndPlant) {
  STRCMP_CONTAINS("test.yaml: output.log_period_s: must be a whole multiple of timing.substep_s; got 0.00015",
                  error_of("output: {log_period_s: 1.5e-4}\n").c_str());
  STRCMP_CONTAINS("test.yaml: metrics.rms_window_s: must be t0 < t1 <= duration_s (line 6)",
                  error_of("metrics: {rms_window_s: [0, 6]}\n").c_str());
  STRCMP_CONTAINS("metrics.rms_window_s: must be", error_of("metrics: {rms_window_s: [3, 2]}\n").c_str());
  STRCMP_CONTAINS("test.yaml: metrics.rms_window_s[0]: must be a list of 2 numbers, each in [0, 3600]",
                  error_of("metrics: {rms_window_s: [-1, 2]}\n").c_str());
  STRCMP_CONTAINS("test.yaml: terrain.mu_values: must be nx * ny values (line 6)",
                  error_of("terrain: {type: grid, x0_m: 0, y0_m: 0, dx_m: 1, dy_m: 1, nx: 3, ny: 2, "
                           "mu_values: [1, 1, 1, 1], fr_values: [0.1, 0.1, 0.1, 0.1]}\n").c_str());
  STRCMP_CONTAINS("test.yaml: terrain.mu: only allowed with type: constant, bump or step",
                  error_of("terrain: {type: grid, mu: 1}\n").c_str());
  STRCMP_CONTAINS("test.yaml: terrain.x0_m: missing", error_of("terrain: {type: grid}\n").c_str());
  const auto sc = skid::sim::parse_scenario(kBase, "test.yaml");
  DOUBLES_EQUAL(0.0, sc.metrics.rms_window_s[0], 0.0);
  DOUBLES_EQUAL(5.0, sc.metrics.rms_window_s[1], 0.0);  // default: the whole run
  // A polynomial's heading table covers the run by default.
  const auto poly = skid::sim::parse_scenario("name: t\nduration_s: 200\ninitial_state: {X_m: 0}\ntrajectory: {type: polynomial}\n", "p.yaml");
  DOUBLES_EQUAL(201.0, poly.robot.trajectory.polynomial.heading_horizon_s, 0.0);
}

TEST(ScenarioParser, EveryBoundOfThePlantTablesIsEnforced) {
  // One scenario per terrain type, so that every terrain key applies once.
  std::vector<skid::sim::Scenario> variants(4);
  variants[1].terrain.type = skid::sim::TerrainType::kBump;
  variants[2].terrain.type = skid::sim::TerrainType::kStep;
  variants[3].terrain.type = skid::sim::TerrainType::kGrid;
  variants[3].terrain.mu_values.assign(4, 0.5);
  variants[3].terrain.fr_values.assign(4, 0.1);
  int tested = 0;
  for (skid::sim::Scenario& base : variants) {
    base.metrics.rms_window_s = {0.0, base.robot.duration_s};
    CHECK_TRUE(base.check().ok());
    for (const skid::config::Param& section : skid::sim::Scenario::params()) {
      if (section.inlined || section.type != skid::config::ParamType::kSection) continue;  // the robot: robot_file_tests
      skid::sim::Scenario shape = base;
      for (const auto& leaf : skid::config_file::param_leaves(*section.table, section.sub(&shape), false)) {
        const skid::config::Param& p = *leaf.param;
        const int n = skid::config::value_count(p, leaf.owner);
        for (int i = 0; i < (p.type == skid::config::ParamType::kList ? std::min(n, 1) : n); ++i) {
          const std::string set_path = std::string(section.key) + "." + leaf.path +
                                       (p.type == skid::config::ParamType::kList ? "[" + std::to_string(i) + "]" : "");
          for (const double bad : skid::test::just_outside(p.range, p.integral)) {
            skid::sim::Scenario c = base;
            const auto ref = skid::config::find_param(c, set_path.c_str());
            CHECK_TEXT(static_cast<bool>(ref), set_path.c_str());
            ref.set(bad);
            const std::string what = set_path + " = " + skid::config_file::format_number(bad);
            const skid::config::ConfigError e = c.check();
            STRCMP_EQUAL_TEXT(set_path.c_str(), skid::config_file::error_path(e).c_str(), what.c_str());
            STRCMP_EQUAL_TEXT(p.allowed, e.allowed, what.c_str());
            // Through a file: the scenario written and read back.
            std::string text = skid::config_file::write_yaml(skid::sim::Scenario::params(), &c);
            STRCMP_CONTAINS_TEXT(("test.yaml: " + set_path + ": must be " + p.allowed).c_str(),
                                 error_of("", text).c_str(), what.c_str());
            ++tested;
          }
        }
      }
    }
  }
  CHECK(tested > 20);
}

TEST(ScenarioParser, ThePlantsVehicleIsTheNominalOneButForTheKeysItGives) {
  const auto same = skid::sim::parse_scenario(std::string(kBase) + "vehicle: {mass_kg: 120, inertia_kgm2: 11}\n", "t.yaml");
  DOUBLES_EQUAL(120.0, same.plant.vehicle.mass_kg, 0);
  DOUBLES_EQUAL(11.0, same.plant.vehicle.inertia_kgm2, 0);
  DOUBLES_EQUAL(same.robot.vehicle.a_m, same.plant.vehicle.a_m, 0);
  const auto heavy = skid::sim::parse_scenario(
      std::string(kBase) + "vehicle: {mass_kg: 120, inertia_kgm2: 11}\nplant: {vehicle: {mass_kg: 140}}\n", "t.yaml");
  DOUBLES_EQUAL(140.0, heavy.plant.vehicle.mass_kg, 0);
  DOUBLES_EQUAL(120.0, heavy.robot.vehicle.mass_kg, 0);  // the controllers' nominal mass
  DOUBLES_EQUAL(11.0, heavy.plant.vehicle.inertia_kgm2, 0);
  CHECK(error_of("plant: {vehicle: {mass_kg: -1}}\n").find("plant.vehicle.mass_kg") != std::string::npos);
  CHECK(error_of("plant: {rel_tol: 1e-6}\n").find("plant.rel_tol") != std::string::npos);  // only with dopri5
  STRCMP_EQUAL("", error_of("plant: {integrator: dopri5, rel_tol: 1e-6, abs_tol: [1, 1, 1, 1, 1, 1]}\n").c_str());
}

TEST(ScenarioParser, FaultsAreReadEntryByEntryAndBadEntriesNameTheKey) {
  const auto sc = skid::sim::parse_scenario(
      std::string(kBase) +
          "faults: {seed: 7, drive_fault: [[1.5, 2, 8976]], heartbeat_kill: [[2, 3]], localization_jump: [[1, 0.5, "
          "-2]], duplicate: [[0, 5, 385, 0.25]], flood: [[1, 2, 2047, 4]]}\n",
      "test.yaml");
  CHECK_EQUAL(7u, sc.faults.seed);
  CHECK_EQUAL(1, sc.faults.drive_fault_count);
  DOUBLES_EQUAL(1.5, sc.faults.drive_fault[0].t_s, 0.0);
  DOUBLES_EQUAL(2, sc.faults.drive_fault[0].wheel, 0.0);
  DOUBLES_EQUAL(8976, sc.faults.drive_fault[0].error_code, 0.0);
  CHECK_EQUAL(1, sc.faults.heartbeat_kill_count);
  DOUBLES_EQUAL(-2.0, sc.faults.localization_jump[0].dy_m, 0.0);
  DOUBLES_EQUAL(0.25, sc.faults.duplicate[0].value, 0.0);
  DOUBLES_EQUAL(4, sc.faults.flood[0].value, 0.0);
  CHECK_FALSE(skid::sim::parse_scenario(kBase, "test.yaml").faults.any());

  STRCMP_CONTAINS("faults.drive_fault", error_of("faults: {drive_fault: [[1, 5, 1]]}\n").c_str());
  STRCMP_CONTAINS("[1, 4]", error_of("faults: {drive_fault: [[1, 5, 1]]}\n").c_str());
  STRCMP_CONTAINS("faults.drive_fault", error_of("faults: {drive_fault: [[1, 2.5, 1]]}\n").c_str());
  STRCMP_CONTAINS("whole numbers", error_of("faults: {drive_fault: [[1, 2.5, 1]]}\n").c_str());
  STRCMP_CONTAINS("faults.duplicate", error_of("faults: {duplicate: [[1, 0.5, 385, 1]]}\n").c_str());
  STRCMP_CONTAINS("faults.duplicate", error_of("faults: {duplicate: [[0, 1, 385, 1.5]]}\n").c_str());
  STRCMP_CONTAINS("faults.flood", error_of("faults: {flood: [[0, 1, 385, 65]]}\n").c_str());
  STRCMP_CONTAINS("faults.colour: unknown key", error_of("faults: {colour: 1}\n").c_str());
  STRCMP_CONTAINS("faults.heartbeat_kill", error_of(std::string("faults: {heartbeat_kill: [") +
                                                    "[1,1],[1,1],[1,1],[1,1],[1,1],[1,1],[1,1],[1,1],[1,1]]}\n")
                                               .c_str());
}
