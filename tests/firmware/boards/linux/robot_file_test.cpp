// The robot file (config_file/robot_file.hpp) read through the parameter tables: defaults, every bound of
// every table enforced (iterating the tables), the cross-field rules, the errors' file, key, range and line,
// the writer's exact round trip, the lookup by key path, and the --node-ids option.
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/robot_config.hpp"
#include "config_file/param_text.hpp"
#include "config_file/robot_file.hpp"
#include "support/param_support.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using skid::app::RobotConfig;
using skid::config::Param;
using skid::config::ParamType;
using skid::config_file::ConfigFileError;
using skid::trajectory::TrajectoryKind;

const std::string kMinimal = "name: t\nduration_s: 5\ntrajectory: {type: sine}\n";

/// Message of the error loading text, "" if it loads.
std::string error_of(const std::string& text) {
  try {
    skid::config_file::parse_robot_config(text, "robot.yaml");
  } catch (const ConfigFileError& e) {
    return e.what();
  }
  return "";
}

/// Robot configurations that together make every entry apply: one per trajectory type.
std::vector<RobotConfig> variants() {
  std::vector<RobotConfig> out;
  for (const TrajectoryKind k :
       {TrajectoryKind::kCircle, TrajectoryKind::kPolynomial, TrajectoryKind::kSine, TrajectoryKind::kSpline}) {
    RobotConfig r;
    r.trajectory.type = k;
    if (k == TrajectoryKind::kSpline) {
      r.trajectory.spline.push_back(0.0, 0.0, 0.0);
      r.trajectory.spline.push_back(10.0, 5.0, 1.0);
      r.trajectory.spline.push_back(20.0, 10.0, 0.0);
      r.trajectory.spline.start_velocity_given = true;
      r.trajectory.spline.start_velocity_mps << 0.5, 0.0;
      r.trajectory.spline.end_velocity_given = true;  // both optional lists given: their bounds are walked
      r.trajectory.spline.end_velocity_mps << 0.5, 0.0;
    }
    out.push_back(r);
  }
  return out;
}

/// The bounded values of an entry: (path that sets it, path an error names, value index).
struct BoundedValue {
  std::string set_path, error_path;
  int index;
};

std::vector<BoundedValue> bounded_values(const skid::config_file::ParamLeaf& leaf) {
  const Param& p = *leaf.param;
  std::vector<BoundedValue> out;
  const int n = skid::config::value_count(p, leaf.owner);
  for (int i = 0; i < n; ++i) {
    if (!skid::test::interval_of(p, i).bounded()) continue;
    const std::string k = std::to_string(i);
    switch (p.type) {
      case ParamType::kNumber:
      case ParamType::kInteger:
        out.push_back({leaf.path, leaf.path, i});
        break;
      case ParamType::kList:
        if (p.columns == 1) {
          out.push_back({leaf.path + "[" + k + "]", leaf.path + "[" + k + "]", i});
        } else {
          const std::string e = std::to_string(i / p.columns), c = std::to_string(i % p.columns);
          out.push_back({leaf.path + "[" + e + "][" + c + "]",
                         leaf.path + "[" + e + "]." + p.column_info[i % p.columns].key, i});
        }
        break;
      case ParamType::kMatrix: {
        const int r = i / p.columns;
        if (r != i % p.columns) break;  // the interval applies to the diagonal
        const std::string rs = std::to_string(r);
        out.push_back({leaf.path + "[" + rs + "]",
                       p.diagonal ? leaf.path + "[" + rs + "]" : leaf.path + "[" + rs + "][" + rs + "]", i});
        break;
      }
      default:
        break;
    }
  }
  return out;
}

}  // namespace

TEST_GROUP(RobotFile){};

TEST(RobotFile, AMinimalFileTakesEveryOtherValueFromTheDefaults) {
  RobotConfig r = skid::config_file::parse_robot_config(kMinimal, "robot.yaml");
  STRCMP_EQUAL("t", r.name);
  DOUBLES_EQUAL(5.0, r.duration_s, 0.0);
  CHECK(r.trajectory.type == TrajectoryKind::kSine);
  RobotConfig expected;
  std::snprintf(expected.name, sizeof expected.name, "t");
  expected.duration_s = 5.0;
  expected.trajectory.type = TrajectoryKind::kSine;
  STRCMP_EQUAL("", skid::test::first_difference(RobotConfig::params(), &r, &expected).c_str());
  CHECK(r.controllers.active == skid::control::ControllerKind::kIol);
  LONGS_EQUAL(16, r.can.localization_node_id);
  STRCMP_EQUAL("vcan0", r.can.interface);
}

TEST(RobotFile, EveryBoundOfEveryTableIsEnforced) {
  int out_of_range = 0;
  for (const RobotConfig& base : variants()) {
    CHECK_TRUE(base.check().ok());
    RobotConfig shape = base;
    for (const auto& leaf : skid::config_file::param_leaves(RobotConfig::params(), &shape, false)) {
      for (const BoundedValue& bv : bounded_values(leaf)) {
        const skid::config::Interval& range = skid::test::interval_of(*leaf.param, bv.index);
        for (const double bad : skid::test::just_outside(range, leaf.param->integral)) {
          RobotConfig c = base;
          const auto ref = skid::config::find_param(c, bv.set_path.c_str());
          CHECK_TEXT(static_cast<bool>(ref), bv.set_path.c_str());
          ref.set(bad);
          // A value the member's type cannot hold (-1 for an unsigned count) is stored at the type's limit; the
          // loader refuses it by the range before storing (tested below through the file for the others).
          if (ref.get() != bad) continue;
          const skid::config::ConfigError e = c.check();
          const std::string what = bv.set_path + " = " + skid::config_file::format_number(bad);
          CHECK_TEXT(!e.ok(), what.c_str());
          STRCMP_EQUAL_TEXT(bv.error_path.c_str(), skid::config_file::error_path(e).c_str(), what.c_str());
          STRCMP_EQUAL_TEXT(leaf.param->allowed, e.allowed, what.c_str());
          // The same value through the file: written exactly, rejected by the loader with the key and range.
          const std::string text = skid::config_file::robot_config_yaml(c, "out of range");
          const std::string msg = error_of(text);
          STRCMP_CONTAINS_TEXT(("robot.yaml: " + bv.error_path + ": must be " + leaf.param->allowed).c_str(),
                               msg.c_str(), what.c_str());
          ++out_of_range;
        }
        for (const double good : skid::test::just_inside(range, leaf.param->integral)) {
          RobotConfig c = base;
          skid::config::find_param(c, bv.set_path.c_str()).set(good);
          const skid::config::ConfigError e = c.check();  // a cross-field rule may still object, the range not
          const std::string what = bv.set_path + " = " + skid::config_file::format_number(good);
          CHECK_TEXT(e.ok() || skid::config_file::error_path(e) != bv.error_path ||
                         std::string(e.allowed) != leaf.param->allowed,
                     what.c_str());
        }
      }
    }
  }
  CHECK(out_of_range > 60);  // the walk reached the tables
}

TEST(RobotFile, CrossFieldRulesNameTheKeyAsTheFileWritesIt) {
  auto expect = [](const std::string& extra, const char* text) {
    STRCMP_CONTAINS(text, error_of(kMinimal + extra).c_str());
  };
  expect("vehicle: {d0_m: 0.37}\n", "robot.yaml: vehicle.d0_m: must be < a_m");
  expect("motor: {rated_torque_nm: 30, peak_torque_nm: 20}\n", "motor.peak_torque_nm: must be >= rated_torque_nm");
  expect("motor: {rated_torque_nm: 1, peak_torque_nm: 33}\n", "motor.peak_torque_nm: must be >= rated_torque_nm and <= 32.767");
  expect("controllers: {iol: {Kp: [[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]}}\n",
         "controllers.iol.Kp: must be symmetric positive definite");
  expect("controllers: {iol: {K0: [[1, 2], [2, 1]]}}\n", "controllers.iol.K0: must be symmetric positive definite");
  expect("controllers: {iol: {alpha1: 0, alpha2: 0}}\n", "controllers.iol.alpha1: must be such that alpha1 + alpha2 > 0");
  expect("controllers: {dfl: {Kp: [300, 195], Kv: [100, 1], Ka: [20, 13]}}\n",
         "controllers.dfl.Kp[1]: must be < Ka * Kv entry by entry (Routh-Hurwitz");
  expect("controllers: {backstepping: {fr_min: 0.5, fr_max: 0.5}}\n", "controllers.backstepping.fr_max: must be > fr_min");
  expect("controllers: {backstepping: {k2: 0}}\n", "controllers.backstepping.k2: must be [1e-3, 1e4]; got 0");
  expect("can: {drive_node_ids: [1, 2, 3, 2]}\n", "can.drive_node_ids[3]: must be pairwise different");
  expect("can: {localization_node_id: 4}\n", "can.drive_node_ids[3]: must be pairwise different");
  expect("can: {bitrate_bps: 300000}\n", "can.bitrate_bps: must be a CiA 301 bit rate");
  expect("supervisor: {heartbeat_timeout_ms: 100}\n", "supervisor.heartbeat_timeout_ms: must be > can.heartbeat_producer_ms");
  // A rate so low that start-up cannot finish: the enable sequence takes 4 periods, the heartbeats are read
  // once a period. 1 Hz with the defaults (1000 ms, 250 ms) fails both; each rule is named.
  const std::string slow = "name: t\nduration_s: 20\ntrajectory: {type: sine}\n";
  STRCMP_CONTAINS("supervisor.heartbeat_timeout_ms: must be > can.heartbeat_producer_ms and >= one control period",
                  error_of(slow + "timing: {rate_hz: 1}\n").c_str());
  STRCMP_CONTAINS("supervisor.enable_timeout_ms: must be >= 5 control periods (5000 / timing.rate_hz ms)",
                  error_of(slow + "timing: {rate_hz: 1}\nsupervisor: {heartbeat_timeout_ms: 1000}\n").c_str());
  STRCMP_CONTAINS("supervisor.enable_timeout_ms: must be >= 5 control periods",
                  error_of(slow + "timing: {rate_hz: 2}\nsupervisor: {heartbeat_timeout_ms: 500}\n").c_str());
  STRCMP_EQUAL("", error_of(slow + "timing: {rate_hz: 1}\nsupervisor: {heartbeat_timeout_ms: 1000, "
                                   "enable_timeout_ms: 5000}\n").c_str());
  CHECK_EQUAL(std::string(), error_of(kMinimal + "timing: {rate_hz: 5}\n"));  // 1000 ms = 5 periods of 200 ms
  expect("timing: {rate_hz: 100000}\nsupervisor: {feedback_deadline_periods: 0.05}\n",
         "supervisor.feedback_deadline_periods: must be such that the deadline is at least 1 us; got 0.05");
  expect("timing: {rate_hz: 300}\n", "timing.rate_hz: must be such that 1e6 / rate_hz is a whole number of microseconds");
  // The circle's tangent heading needs a moving reference: the key named is one the file has.
  STRCMP_CONTAINS("robot.yaml: trajectory.rate_radps: must be such that radius_m * |rate_radps| >= 1e-3 m/s",
                  error_of("name: t\nduration_s: 5\ntrajectory: {type: circle, radius_m: 1e-4, heading: tangent}\n").c_str());
  STRCMP_CONTAINS("trajectory.vx_mps: must be such that |vx_mps| >= 1e-3",
                  error_of("name: t\nduration_s: 5\ntrajectory: {type: sine, vx_mps: 0}\n").c_str());
  STRCMP_CONTAINS("trajectory.heading_horizon_s: must be >= duration_s",
                  error_of("name: t\nduration_s: 50\ntrajectory: {type: polynomial, heading_horizon_s: 40}\n").c_str());
  STRCMP_CONTAINS("trajectory.waypoints[2].t_s: must be such that t_s increases strictly",
                  error_of("name: t\nduration_s: 5\ntrajectory: {type: spline, waypoints: [[0, 0, 0], [1, 1, 0], [1, 2, 0]]}\n").c_str());
  // Built once: a spline that stops is rejected naming the segment's first waypoint.
  STRCMP_CONTAINS("trajectory.waypoints[0]: must be such that the reference speed stays >= 1e-3 m/s",
                  error_of("name: t\nduration_s: 5\ntrajectory: {type: spline, waypoints: [[0, 0, 0], [1, 0, 0], [2, 1, 0]]}\n").c_str());
}

TEST(RobotFile, ReadingErrorsNameFileKeyAllowedAndLine) {
  STRCMP_EQUAL("robot.yaml: colour: unknown key; allowed keys here: name, duration_s, vehicle, estimates, motor, "
               "controllers, allocation, governor, trajectory, timing, can, supervisor, output (line 4)",
               error_of(kMinimal + "colour: red\n").c_str());
  STRCMP_CONTAINS("robot.yaml: name: missing; must be a name of letters", error_of("duration_s: 5\ntrajectory: {type: sine}\n").c_str());
  STRCMP_CONTAINS("robot.yaml: trajectory: missing", error_of("name: t\nduration_s: 5\n").c_str());
  STRCMP_CONTAINS("robot.yaml: trajectory.type: missing; must be one of: circle, polynomial, sine, spline",
                  error_of("name: t\nduration_s: 5\ntrajectory: {radius_m: 3}\n").c_str());
  STRCMP_CONTAINS("robot.yaml: trajectory.waypoints: only allowed with type: spline (line 3)",
                  error_of("name: t\nduration_s: 5\ntrajectory: {type: circle, waypoints: [[0, 0, 0]]}\n").c_str());
  STRCMP_CONTAINS("robot.yaml: duration_s: 'soon' is not a number; must be (0, 3600] (line 2)",
                  error_of("name: t\nduration_s: soon\ntrajectory: {type: sine}\n").c_str());
  STRCMP_CONTAINS("robot.yaml: name: must be a name of letters, digits, '-' and '_', 47 characters at most (line 1)",
                  error_of("name: a b\nduration_s: 5\ntrajectory: {type: sine}\n").c_str());
  STRCMP_CONTAINS("robot.yaml: timing.actuation_delay_periods: '0.5' is not a whole number; must be an integer in [0, 1]",
                  error_of(kMinimal + "timing: {actuation_delay_periods: 0.5}\n").c_str());
  STRCMP_CONTAINS("robot.yaml: can.drive_node_ids[1]: must be a list of 4 integers, each in [1, 127]; got 200 (line 4)",
                  error_of(kMinimal + "can: {drive_node_ids: [1, 200, 3, 4]}\n").c_str());
  STRCMP_CONTAINS("robot.yaml: can.drive_node_ids: has 3 entries; must be a list of 4 integers",
                  error_of(kMinimal + "can: {drive_node_ids: [1, 2, 3]}\n").c_str());
  STRCMP_CONTAINS("robot.yaml: controllers.iol.Kp: expected a list of 3 diagonal entries or a 3x3 list of rows",
                  error_of(kMinimal + "controllers: {iol: {Kp: [1, 2]}}\n").c_str());
  STRCMP_CONTAINS("robot.yaml: motor.enabled: expected true or false", error_of(kMinimal + "motor: {enabled: maybe}\n").c_str());
  STRCMP_CONTAINS("robot.yaml: controllers.active: 'pid' is not allowed; must be one of: iol, dfl, backstepping",
                  error_of(kMinimal + "controllers: {active: pid}\n").c_str());
  STRCMP_CONTAINS("robot.yaml: vehicle: expected a mapping", error_of(kMinimal + "vehicle: 3\n").c_str());
  STRCMP_CONTAINS("robot.yaml: not valid YAML", error_of("name: [t\n").c_str());
  STRCMP_CONTAINS("robot.yaml: vehicle.a_m: given twice in this mapping, first at line 5 (line 6)",
                  error_of(kMinimal + "vehicle:\n  a_m: 0.4\n  a_m: 0.5\n").c_str());
  STRCMP_CONTAINS("terrain: unknown key", error_of(kMinimal + "terrain: {type: constant}\n").c_str());  // a plant key
  try {
    skid::config_file::load_robot_config("/nonexistent/robot.yaml");
    FAIL("expected an error");
  } catch (const ConfigFileError& e) {
    STRCMP_CONTAINS("/nonexistent/robot.yaml: cannot open", e.what());
  }
}

TEST(RobotFile, WritingAndReadingBackGivesTheIdenticalStruct) {
  for (RobotConfig r : variants()) {
    // Values that need every digit, and non-defaults of every kind.
    r.vehicle.a_m = 0.1 + 0.2;
    r.estimates.mu = 1.0 / 3.0;
    r.controllers.iol.Kp(0, 1) = r.controllers.iol.Kp(1, 0) = 1e-17;
    r.controllers.active = skid::control::ControllerKind::kBackstepping;
    r.controllers.dfl.vx_min_mps = 1e-2 / 7.0;
    r.trajectory.polynomial.y_coeffs = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1e-300};
    r.motor.enabled = false;
    r.can.drive_node_ids = {9, 8, 7, 6};
    std::snprintf(r.can.interface, sizeof r.can.interface, "can1");
    r.supervisor.max_missing_cycles = 30000;  // (30000 + 2) T = 60 s: the drives' target deadline fits UNSIGNED16 ms
    r.output.log_period_s = 0.02;
    // The file holds the entries that apply (the active trajectory type's); those come back identical.
    const std::string text = skid::config_file::robot_config_yaml(r, "round trip");
    RobotConfig back = skid::config_file::parse_robot_config(text, "round-trip.yaml");
    STRCMP_EQUAL("", skid::test::first_difference(RobotConfig::params(), &r, &back, false).c_str());
    // load -> write -> load: the identical struct, all of it, and the identical text.
    const std::string again = skid::config_file::robot_config_yaml(back, "round trip");
    RobotConfig back2 = skid::config_file::parse_robot_config(again, "round-trip.yaml");
    STRCMP_EQUAL("", skid::test::first_difference(RobotConfig::params(), &back, &back2).c_str());
    STRCMP_EQUAL(text.c_str(), again.c_str());
  }
}

TEST(RobotFile, ParametersAreFoundAndSetByTheirFilePath) {
  RobotConfig r;
  auto k11 = skid::config::find_param(r, "controllers.iol.k11");
  CHECK_TRUE(static_cast<bool>(k11));
  STRCMP_EQUAL("[1e-3, 1e6]", k11.param->allowed);
  k11.set(42.0);
  DOUBLES_EQUAL(42.0, r.controllers.iol.k11, 0.0);
  skid::config::find_param(r, "trajectory.radius_m").set(3.0);  // the circle's while the type is circle
  DOUBLES_EQUAL(3.0, r.trajectory.circle.radius_m, 0.0);
  CHECK_FALSE(skid::config::find_param(r, "trajectory.vx_mps"));  // the sine's: not with type: circle
  r.trajectory.type = TrajectoryKind::kSine;
  skid::config::find_param(r, "trajectory.vx_mps").set(0.0);
  STRCMP_EQUAL("trajectory.vx_mps", skid::config_file::error_path(r.check()).c_str());
  skid::config::find_param(r, "controllers.dfl.Kp[1]").set(7.0);
  DOUBLES_EQUAL(7.0, r.controllers.dfl.Kp(1, 1), 0.0);
  DOUBLES_EQUAL(2.0, skid::config::find_param(r, "can.drive_node_ids[1]").get(), 0.0);
  CHECK_FALSE(skid::config::find_param(r, "controllers.iol.k33"));
}

TEST(RobotFile, NodeIdsOption) {
  skid::app::CanConfig can;
  CHECK_TRUE(skid::config_file::parse_node_ids("11,12,13,14,0x20", can));
  LONGS_EQUAL(11, can.drive_node_ids[0]);
  LONGS_EQUAL(14, can.drive_node_ids[3]);
  LONGS_EQUAL(32, can.localization_node_id);
  for (const char* bad : {"", "1,2,3,4", "1,2,3,4,5,6", "1,2,3,4,128", "1,2,,4,5", "1,2,3,4,x", "0,2,3,4,5"}) {
    skid::app::CanConfig c;
    CHECK_FALSE_TEXT(skid::config_file::parse_node_ids(bad, c), bad);
    LONGS_EQUAL(1, c.drive_node_ids[0]);  // unchanged
  }
}

TEST(RobotFile, TheDocsExampleIsAValidRobotFile) {
  std::ifstream in(SKID_SOURCE_DIR "/docs/robot-config.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const std::size_t example = doc.find("## Example");
  CHECK_TRUE(example != std::string::npos);
  const std::size_t begin = doc.find("```yaml\n", example);
  const std::size_t end = doc.find("```", begin + 8);
  CHECK_TRUE(begin != std::string::npos && end != std::string::npos);
  const RobotConfig r =
      skid::config_file::parse_robot_config(doc.substr(begin + 8, end - begin - 8), "docs/robot-config.md");
  STRCMP_EQUAL("can0", r.can.interface);
  CHECK(r.trajectory.circle.heading == skid::trajectory::CircleHeading::kTangent);
}
