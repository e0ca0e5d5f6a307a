// The sweep's draws and runs: the values of run i depend on (seed, i) alone and lie in their ranges; the
// controllers' keys and ranges beyond a key's allowed interval are refused with the reason; the relative range;
// the replay command's bounds; the same rows on 1 and 2 threads, for a shard and for one run alone; a drawn plant
// mass reaches the plant.
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "scenario/scenario_parser.hpp"
#include "sweep/sweep.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;
using namespace skid::sim;

namespace {

Scenario short_scenario() {
  Scenario sc = load_scenario(SKID_SOURCE_DIR "/scenarios/paper-poly.yaml");
  sc.robot.duration_s = 0.4;
  sc.metrics.rms_window_s = {0.0, 0.4};
  sc.metrics.path_window_s = {0.0, 0.4};
  return sc;
}

std::vector<VaryRange> ranges() { return {{"terrain.mu", 0.5, 0.9}, {"plant.vehicle.mass_kg", 90, 140}}; }

}  // namespace

TEST_GROUP(Sweep){};

TEST(Sweep, draws_depend_on_seed_and_index_alone_and_lie_in_their_ranges) {
  const auto r = ranges();
  std::set<double> seen;
  for (std::uint64_t i = 0; i < 200; ++i) {
    const std::vector<double> v = draw_run(7, i, r);
    CHECK_TRUE(v == draw_run(7, i, r));
    CHECK(v[0] >= 0.5 && v[0] < 0.9);
    CHECK(v[1] >= 90 && v[1] < 140);
    seen.insert(v[0]);
  }
  CHECK_EQUAL(200u, seen.size());
  CHECK_FALSE(draw_run(7, 3, r) == draw_run(8, 3, r));
  // uniform: the mean of 200 draws of mu within 4 standard errors (0.4 / sqrt(12 * 200) = 0.0082) of 0.7
  double sum = 0;
  for (double v : seen) sum += v;
  DOUBLES_EQUAL(0.7, sum / 200, 4 * 0.0082);
}

TEST(Sweep, refuses_the_controllers_keys_naming_them_and_why) {
  const Scenario sc = short_scenario();
  VaryRange r;
  const std::string gain = parse_vary("controllers.iol.k11=1:2", sc, r);
  CHECK(gain.find("controllers.iol.k11") != std::string::npos);
  CHECK(gain.find("controller's") != std::string::npos);
  CHECK(parse_vary("estimates.mu=0.5:0.9", sc, r).find("estimates.mu") != std::string::npos);
  const std::string nominal = parse_vary("vehicle.mass_kg=90:140", sc, r);
  CHECK(nominal.find("plant.vehicle.mass_kg") != std::string::npos);
  CHECK(parse_vary("plant.nope=1:2", sc, r).find("no such") != std::string::npos);
  CHECK(parse_vary("terrain.mu=0.9:0.5", sc, r).find("LO must be <= HI") != std::string::npos);
  CHECK(parse_vary("terrain.mu=0.5", sc, r).find("expected LO:HI") != std::string::npos);
  CHECK_EQUAL(std::string(""), parse_vary("initial_state.theta_rad=0:0.3", sc, r));
  // paper-poly's terrain is a bump: the step's keys do not apply
  CHECK(parse_vary("terrain.step_x_m=1:2", sc, r).find("not used with terrain.type: bump") != std::string::npos);
  CHECK_EQUAL(std::string(""), parse_vary("terrain.amplitude_per_m=0:0.2", sc, r));
}

// A range that reaches beyond the key's allowed interval is refused before any run, in each of the three forms,
// naming the range and the interval; one that touches its ends is not. A whole-number key is refused.
TEST(Sweep, refuses_a_range_beyond_what_the_key_allows) {
  const Scenario sc = short_scenario();  // paper-poly: terrain.mu 0.9 (a bump), f_r 0.1, 116 kg
  VaryRange r;
  CHECK_EQUAL(std::string("--vary terrain.mu: the range [0.5, 20] reaches beyond what the key allows: [0, 10]"),
              parse_vary("terrain.mu=0.5:20", sc, r));
  CHECK_EQUAL(std::string(""), parse_vary("terrain.mu=0:10", sc, r));
  CHECK_EQUAL(std::string("--vary terrain.mu: the range [-0.1, 1.9] reaches beyond what the key allows: [0, 10]"),
              parse_vary("terrain.mu=+-1", sc, r));
  CHECK_EQUAL(std::string(""), parse_vary("terrain.mu=+-0.9", sc, r));
  CHECK_EQUAL(std::string("--vary plant.vehicle.mass_kg: the range [0.05, 5] reaches beyond what the key allows: "
                          "[0.1, 1e5]"),
              parse_vary("plant.vehicle.mass_kg=0.05:5", sc, r));
  CHECK_EQUAL(std::string(""), parse_vary("plant.vehicle.mass_kg=+-99%", sc, r));
  const Scenario grid = load_scenario(SKID_SOURCE_DIR "/scenarios/example-yard-loop.yaml");
  CHECK_EQUAL(std::string("--vary terrain.nx: takes whole numbers; the sweep draws real values"),
              parse_vary("terrain.nx=2:4", grid, r));
}

TEST(Sweep, the_offset_ranges_are_about_the_scenario_value) {
  const Scenario sc = short_scenario();
  VaryRange r;
  CHECK_EQUAL(std::string(""), parse_vary("plant.vehicle.mass_kg=+-20%", sc, r));
  DOUBLES_EQUAL(0.8 * sc.robot.vehicle.mass_kg, r.lo, 1e-12);
  DOUBLES_EQUAL(1.2 * sc.robot.vehicle.mass_kg, r.hi, 1e-12);
  CHECK(parse_vary("plant.vehicle.mass_kg=+-120%", sc, r).find("0 <= P < 100") != std::string::npos);
  CHECK_EQUAL(std::string(""), parse_vary("initial_state.theta_rad=+-0.5", sc, r));  // paper-poly: theta = 0.17
  DOUBLES_EQUAL(0.17 - 0.5, r.lo, 1e-15);
  DOUBLES_EQUAL(0.17 + 0.5, r.hi, 1e-15);
  CHECK(parse_vary("initial_state.theta_rad=+-x", sc, r).find("+-D needs a number") != std::string::npos);
}

TEST(Sweep, rows_are_the_same_on_any_thread_count_in_a_shard_and_alone) {
  const Scenario sc = short_scenario();
  SweepSpec spec;
  spec.controllers = {control::ControllerKind::kIol, control::ControllerKind::kDfl};
  spec.ranges = ranges();
  spec.runs = 6;
  spec.seed = 11;
  spec.progress = false;
  spec.threads = 1;
  const std::vector<SweepRow> one = run_sweep(sc, spec);
  spec.threads = 2;
  const std::vector<SweepRow> two = run_sweep(sc, spec);
  const SweepMeta meta = sweep_meta(spec);
  CHECK_EQUAL(12u, one.size());
  CHECK_EQUAL(sweep_csv(meta, one), sweep_csv(meta, two));

  spec.shard = 1;
  spec.shards = 4;
  const std::vector<SweepRow> shard = run_sweep(sc, spec);  // runs 1 and 5
  CHECK_EQUAL(4u, shard.size());
  CHECK_EQUAL(sweep_csv(meta, {one[2], one[3], one[10], one[11]}), sweep_csv(meta, shard));

  spec.shard = 0;
  spec.shards = 1;
  spec.only_run = 4;
  const std::vector<SweepRow> alone = run_sweep(sc, spec);
  CHECK_EQUAL(sweep_csv(meta, {one[8], one[9]}), sweep_csv(meta, alone));
  CHECK_EQUAL(4u, alone[0].run);
}

TEST(Sweep, the_replay_command_gives_the_bounds_as_the_shortest_exact_text) {
  SweepSpec spec;
  spec.scenario_file = "s.yaml";
  spec.controllers = {control::ControllerKind::kDfl};
  spec.ranges = {{"terrain.fr", 0.05, 0.2}, {"plant.vehicle.mass_kg", 0.8 * 116, 1.2 * 116}};
  spec.runs = 1000;
  spec.seed = 1;
  // 0.8 * 116 is 92.800000000000011 as a double, not 92.8: its shortest exact text keeps the digits it needs.
  CHECK_EQUAL(std::string("skid-sim sweep s.yaml --controller dfl --vary terrain.fr=0.05:0.2 --vary "
                          "plant.vehicle.mass_kg=92.80000000000001:139.2 --runs 1000 --seed 1 --mode firmware"),
              sweep_meta(spec).lines.front());
}

TEST(Sweep, a_drawn_plant_mass_changes_the_run) {
  const Scenario sc = short_scenario();
  SweepSpec spec;
  spec.controllers = {control::ControllerKind::kDfl};
  spec.ranges = {{"plant.vehicle.mass_kg", 60, 60}, {"terrain.mu", 0.9, 0.9}};
  spec.runs = 1;
  spec.progress = false;
  const SweepRow light = run_sweep(sc, spec)[0];
  spec.ranges[0] = {"plant.vehicle.mass_kg", sc.robot.vehicle.mass_kg, sc.robot.vehicle.mass_kg};
  const SweepRow nominal = run_sweep(sc, spec)[0];
  CHECK_TRUE(light.completed && nominal.completed);
  CHECK(std::fabs(light.rms_position_m - nominal.rms_position_m) > 1e-6);
  CHECK_EQUAL(60.0, light.values[0]);
}
