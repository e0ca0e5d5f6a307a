// Hostile scenario and robot files: each class of bad file is refused with the file, the key and what is
// allowed, before anything large is built (the size, node and list limits of the loader, docs/scenario-
// format.md "File limits"); nothing of it is taken as a default. One test per class.
#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "config_file/robot_file.hpp"
#include "config_file/yaml_params.hpp"
#include "scenario/scenario_parser.hpp"
#include "support/temp_dir.hpp"

#include <CppUTest/TestHarness.h>

using skid::sim::ScenarioError;

namespace {

const std::string kBase =
    "name: t\n"
    "duration_s: 5\n"
    "initial_state: {X_m: 0, Y_m: 0, theta_rad: 0, vx_mps: 1, vy_mps: 0, omega_radps: 0}\n"
    "trajectory: {type: sine}\n";

std::string error_of_text(const std::string& text) {
  try {
    skid::sim::parse_scenario(text, "test.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

std::string error_of_file(const std::string& path) {
  try {
    skid::sim::load_scenario(path);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

}  // namespace

TEST_GROUP(HostileFiles){};

TEST(HostileFiles, TheBaseFileLoads) {
  STRCMP_EQUAL("", error_of_text(kBase).c_str());
  const skid::test::TempDir tmp("hostile");
  const std::string& dir = tmp.path();
  write(dir + "/ok.yaml", kBase);
  STRCMP_EQUAL("", error_of_file(dir + "/ok.yaml").c_str());
}

TEST(HostileFiles, OnlyRegularFilesAreRead) {
  const skid::test::TempDir tmp("hostile");
  const std::string& dir = tmp.path();
  // A FIFO without a writer: opening must not wait for one, and nothing is read.
  const std::string fifo = dir + "/fifo.yaml";
  CHECK_EQUAL(0, mkfifo(fifo.c_str(), 0600));
  STRCMP_CONTAINS("fifo.yaml: not a regular file (a FIFO)", error_of_file(fifo).c_str());
  STRCMP_CONTAINS("/dev/zero: not a regular file (a character device)", error_of_file("/dev/zero").c_str());
  STRCMP_CONTAINS(": not a regular file (a directory)", error_of_file(dir).c_str());
  // The include form goes through the same reader.
  write(dir + "/inc.yaml", "robot: /dev/zero\n" "initial_state: {vx_mps: 1}\n");
  STRCMP_CONTAINS("/dev/zero: not a regular file", error_of_file(dir + "/inc.yaml").c_str());
}

TEST(HostileFiles, AFileOverTheSizeLimitIsRefusedBeforeItIsRead) {
  const skid::test::TempDir tmp("hostile");
  const std::string& dir = tmp.path();
  std::string big = kBase;
  while (big.size() <= skid::config_file::kMaxConfigFileBytes) big += "# padding padding padding padding padding\n";
  write(dir + "/big.yaml", big);
  STRCMP_CONTAINS("big.yaml: " , error_of_file(dir + "/big.yaml").c_str());
  STRCMP_CONTAINS("bytes; a configuration file has at most 1048576 bytes", error_of_file(dir + "/big.yaml").c_str());
  STRCMP_CONTAINS("a configuration file has at most", error_of_text(big).c_str());
}

TEST(HostileFiles, TooManyNodesAreRefusedWhileCountingNamingTheKey) {
  // 300000 waypoint numbers in 600 kB: within the size limit, over the node limit, refused by the counting
  // pass before a node tree is built.
  std::string list = "[0";
  for (int i = 1; i < 300000; ++i) list += ",0";
  list += "]";
  const std::string e =
      error_of_text("name: t\nduration_s: 5\ninitial_state: {vx_mps: 1}\ntrajectory:\n  type: spline\n  waypoints: " +
                    list + "\n");
  STRCMP_CONTAINS("test.yaml: trajectory.waypoints[", e.c_str());
  STRCMP_CONTAINS("more than 262144 YAML nodes", e.c_str());
}

TEST(HostileFiles, AListLongerThanItsKeyAllowsIsRefusedByItsLength) {
  std::string many = "[";
  for (int i = 0; i < 70000; ++i) many += i == 0 ? "0.9" : ",0.9";
  many += "]";
  const std::string e = error_of_text(kBase + "terrain: {type: grid, x0_m: 0, y0_m: 0, dx_m: 1, dy_m: 1, nx: 256, "
                                              "ny: 256, mu_values: " + many + ", fr_values: [0.1, 0.1, 0.1, 0.1]}\n");
  STRCMP_CONTAINS("terrain.mu_values: has 70000 entries; must be a list of 4 to 65536 numbers", e.c_str());
  // 10^6 waypoints are far beyond the size limit already.
  STRCMP_CONTAINS("nx: must be an integer in [2, 256]",
                  error_of_text(kBase + "terrain: {type: grid, x0_m: 0, y0_m: 0, dx_m: 1, dy_m: 1, nx: 4096, ny: 2, "
                                        "mu_values: [1, 1, 1, 1], fr_values: [1, 1, 1, 1]}\n").c_str());
}

TEST(HostileFiles, StringsAreNotNumbers) {
  STRCMP_CONTAINS("vehicle.mass_kg: '116' is quoted, so it is a text, not a number",
                  error_of_text(kBase + "vehicle: {mass_kg: \"116\"}\n").c_str());
  STRCMP_CONTAINS("vehicle.mass_kg: '116' is quoted", error_of_text(kBase + "vehicle: {mass_kg: '116'}\n").c_str());
  STRCMP_CONTAINS("vehicle.mass_kg: '116' is tagged tag:yaml.org,2002:str, not a number",
                  error_of_text(kBase + "vehicle: {mass_kg: !!str 116}\n").c_str());
  STRCMP_CONTAINS("vehicle.mass_kg: '116' is tagged !kg", error_of_text(kBase + "vehicle: {mass_kg: !kg 116}\n").c_str());
  STRCMP_CONTAINS("trajectory.center_m[1]: '2' is quoted",
                  error_of_text("name: t\nduration_s: 5\ninitial_state: {vx_mps: 1}\n"
                                "trajectory: {type: circle, radius_m: 1, rate_radps: 1, center_m: [0, '2']}\n").c_str());
  STRCMP_CONTAINS("motor.enabled: 'true' is quoted", error_of_text(kBase + "motor: {enabled: \"true\"}\n").c_str());
  STRCMP_CONTAINS("trajectory.type: 'sine' is tagged !foo",
                  error_of_text("name: t\nduration_s: 5\ninitial_state: {vx_mps: 1}\ntrajectory: {type: !foo sine}\n").c_str());
  // The core schema's own tags are numbers.
  STRCMP_EQUAL("", error_of_text(kBase + "vehicle: {mass_kg: !!float 116, inertia_kgm2: !!int 20}\n").c_str());
}

TEST(HostileFiles, NullIsAnErrorNotTheDefault) {
  STRCMP_CONTAINS("vehicle.mass_kg: has no value (null)", error_of_text(kBase + "vehicle: {mass_kg: ~}\n").c_str());
  STRCMP_CONTAINS("vehicle.mass_kg: has no value (null)", error_of_text(kBase + "vehicle: {mass_kg: null}\n").c_str());
  STRCMP_CONTAINS("vehicle.mass_kg: has no value (null)", error_of_text(kBase + "vehicle:\n  mass_kg:\n").c_str());
  STRCMP_CONTAINS("vehicle: has no value (null); write a mapping", error_of_text(kBase + "vehicle: ~\n").c_str());
  STRCMP_CONTAINS("divergence: has no value", error_of_text(kBase + "divergence:\n").c_str());
  STRCMP_CONTAINS("robot: has no value", error_of_text(kBase + "robot: ~\n").c_str());
}

TEST(HostileFiles, ASecondDocumentIsAnError) {
  STRCMP_CONTAINS("test.yaml: a second YAML document at line 5", error_of_text(kBase + "---\nname: u\n").c_str());
  STRCMP_CONTAINS("a second YAML document", error_of_text("---\n" + kBase + "...\n---\n").c_str());
  STRCMP_EQUAL("", error_of_text("---\n" + kBase + "...\n").c_str());
}

TEST(HostileFiles, AMappingOrAListWhereAScalarBelongsNamesTheKey) {
  const std::string rest = "name: t\ninitial_state: {vx_mps: 1}\ntrajectory: {type: sine}\n";
  STRCMP_CONTAINS("duration_s: expected a number, not a mapping", error_of_text(rest + "duration_s: {a: 1}\n").c_str());
  STRCMP_CONTAINS("duration_s: expected a number, not a list", error_of_text(rest + "duration_s: [1]\n").c_str());
  STRCMP_CONTAINS("vehicle.mass_kg: expected a number, not a list", error_of_text(kBase + "vehicle: {mass_kg: [1]}\n").c_str());
  STRCMP_CONTAINS("name: expected a text", error_of_text("name: [a]\nduration_s: 5\ninitial_state: {vx_mps: 1}\ntrajectory: {type: sine}\n").c_str());
  STRCMP_CONTAINS("trajectory.type: expected a name",
                  error_of_text("name: t\nduration_s: 5\ninitial_state: {vx_mps: 1}\ntrajectory: {type: [sine]}\n").c_str());
  STRCMP_CONTAINS("motor.enabled: expected true or false", error_of_text(kBase + "motor: {enabled: {a: 1}}\n").c_str());
  STRCMP_CONTAINS("vehicle: expected a mapping", error_of_text(kBase + "vehicle: [1, 2]\n").c_str());
  STRCMP_CONTAINS("vehicle: a key must be a name", error_of_text(kBase + "vehicle: {[a]: 1}\n").c_str());
  STRCMP_CONTAINS("document: expected a mapping", error_of_text("[1, 2]\n").c_str());
  STRCMP_CONTAINS("document: expected a mapping", error_of_text("").c_str());
  STRCMP_CONTAINS("robot: expected the name of a robot file", error_of_text(kBase + "robot: {a: 1}\n").c_str());
}

// A row of a table key (columns named in its parameter table) of the wrong length, or a number in its place,
// names the row and the columns it must have.
TEST(HostileFiles, ATableRowOfTheWrongShapeNamesTheRowAndItsColumns) {
  const std::string head = "name: t\nduration_s: 5\ninitial_state: {vx_mps: 1}\ntrajectory: {type: spline, waypoints: ";
  STRCMP_CONTAINS("test.yaml: trajectory.waypoints[1]: expected [t_s, x_m, y_m] (line 4)",
                  error_of_text(head + "[[0, 0, 0], [1, 2], [2, 2, 0]]}\n").c_str());
  STRCMP_CONTAINS("trajectory.waypoints[0]: expected [t_s, x_m, y_m]",
                  error_of_text(head + "[3, [1, 2, 0], [2, 2, 0]]}\n").c_str());
}

TEST(HostileFiles, AMissingGridListIsNamed) {
  STRCMP_CONTAINS("test.yaml: terrain.mu_values: missing",
                  error_of_text(kBase + "terrain: {type: grid, x0_m: 0, y0_m: 0, dx_m: 1, dy_m: 1, nx: 2, ny: 2, "
                                        "fr_values: [0.1, 0.1, 0.1, 0.1]}\n").c_str());
}

TEST(HostileFiles, ANameTooLongForAnOutputFileNameIsRefused) {
  // The name goes into the CSV file names; 300 characters exceed NAME_MAX (255) of Linux file systems.
  const std::string e = error_of_text("name: " + std::string(300, 'a') +
                                      "\nduration_s: 5\ninitial_state: {vx_mps: 1}\ntrajectory: {type: sine}\n");
  STRCMP_CONTAINS("test.yaml: name: must be a name of letters, digits, '-' and '_', 47 characters at most", e.c_str());
  STRCMP_CONTAINS("name: must be a name", error_of_text("name: ../up\nduration_s: 5\ninitial_state: {vx_mps: 1}\n"
                                                        "trajectory: {type: sine}\n").c_str());
}

TEST(HostileFiles, AFileCutOffMidLineIsRefused) {
  const skid::test::TempDir tmp("hostile");
  const std::string& dir = tmp.path();
  write(dir + "/cut.yaml", kBase + "vehicle: {mass_kg: 11");
  STRCMP_CONTAINS("cut.yaml: the last line (line 5) does not end with a newline", error_of_file(dir + "/cut.yaml").c_str());
  // Cut between keys: the required keys that follow are missing.
  write(dir + "/cut2.yaml", "name: t\nduration_s: 5\n");
  STRCMP_CONTAINS("cut2.yaml: trajectory: missing", error_of_file(dir + "/cut2.yaml").c_str());
}

TEST(HostileFiles, DuplicateKeysInNestedMappingsAndAcrossTheInclude) {
  STRCMP_CONTAINS("trajectory: given twice in this mapping, first at line 4",
                  error_of_text(kBase + "trajectory: {type: circle}\n").c_str());
  STRCMP_CONTAINS("controllers.iol.k11: given twice in this mapping",
                  error_of_text(kBase + "controllers:\n  iol:\n    k11: 100\n    k11: 50\n").c_str());
  STRCMP_CONTAINS("terrain.mu: given twice in this mapping",
                  error_of_text(kBase + "terrain: {type: constant, mu: 0.9, mu: 0.8}\n").c_str());
  const skid::test::TempDir tmp("hostile");
  const std::string& dir = tmp.path();
  write(dir + "/robot.yaml", "name: r\nduration_s: 5\ntrajectory: {type: sine}\nvehicle: {a_m: 0.4, a_m: 0.5}\n");
  write(dir + "/s.yaml", "robot: robot.yaml\ninitial_state: {vx_mps: 1}\n");
  STRCMP_CONTAINS("robot.yaml: vehicle.a_m: given twice in this mapping", error_of_file(dir + "/s.yaml").c_str());
}

TEST(HostileFiles, ARunTooShortOrALogTooLongIsRefused) {
  STRCMP_CONTAINS("duration_s: must be at least 10 control periods", error_of_text(
      "name: t\nduration_s: 1.0e-9\ninitial_state: {vx_mps: 1}\ntrajectory: {type: sine}\n").c_str());
  STRCMP_CONTAINS("duration_s: must be at least 10 control periods", error_of_text(
      "name: t\nduration_s: 0.019\ninitial_state: {vx_mps: 1}\ntrajectory: {type: sine}\n").c_str());
  STRCMP_EQUAL("", error_of_text("name: t\nduration_s: 0.02\ninitial_state: {vx_mps: 1}\ntrajectory: {type: sine}\n").c_str());
  STRCMP_CONTAINS("output.log_period_s: must be such that duration_s / log_period_s <= 1e6 rows",
                  error_of_text(kBase + "output: {log_period_s: 1.0e-6}\ntiming: {substep_s: 1.0e-6}\n").c_str());
}

TEST(HostileFiles, TheRobotFileLoaderHasTheSameLimits) {
  const skid::test::TempDir tmp("hostile");
  const std::string& dir = tmp.path();
  const std::string robot = "name: r\nduration_s: 5\ntrajectory: {type: sine}\n";
  auto error_of_robot = [](const std::string& path) {
    try {
      skid::config_file::load_robot_config(path);
    } catch (const skid::config_file::ConfigFileError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  write(dir + "/r.yaml", robot);
  STRCMP_EQUAL("", error_of_robot(dir + "/r.yaml").c_str());
  STRCMP_CONTAINS("not a regular file", error_of_robot("/dev/zero").c_str());
  write(dir + "/q.yaml", robot + "vehicle: {mass_kg: '1'}\n");
  STRCMP_CONTAINS("vehicle.mass_kg: '1' is quoted", error_of_robot(dir + "/q.yaml").c_str());
  write(dir + "/d.yaml", robot + "---\n");
  STRCMP_CONTAINS("a second YAML document", error_of_robot(dir + "/d.yaml").c_str());
}
