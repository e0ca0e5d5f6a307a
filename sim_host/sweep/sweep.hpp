// Monte Carlo over the plant: `skid-sim sweep` (docs/sweeps.md). Each run draws the values of the --vary keys
// from (seed, run index) alone, runs the scenario so changed with each controller, and gives one report row per
// (run, controller) (sweep_report.hpp).
//   - the keys are those of the plant's truth, the initial state and the terrain (plant.*, initial_state.*,
//     terrain.*); the controllers' keys (controllers.*, estimates.*, the nominal vehicle.*) are refused: the sweep
//     varies what the robot meets, not what its controller believes;
//   - a range is KEY=LO:HI, KEY=+-D (D about the scenario's value) or KEY=+-P% (P percent about it); draws are
//     uniform on [LO, HI);
//   - run i's generator is std::mt19937_64 seeded with splitmix64(seed + splitmix64(i)); the draws are taken in
//     the order of the --vary options, each u = (next() >> 11) 2^-53 in [0, 1), value = LO + (HI - LO) u;
//     so run i alone (--run I) or in a shard (index % N == K) gets the values of the full sweep.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "control/tracking_controller.hpp"
#include "scenario/scenario.hpp"
#include "sweep/sweep_report.hpp"

namespace skid::sim {

struct VaryRange {
  std::string key;  ///< dotted path as the scenario file writes it
  double lo = 0, hi = 0;
};

/// Parses KEY=LO:HI, KEY=+-D or KEY=+-P% against sc (whose value of KEY the offset forms are about). Returns "" or why not,
/// naming the key.
std::string parse_vary(const std::string& text, const Scenario& sc, VaryRange& out);

/// "" when the sweep may vary key in sc, else why not (naming the key).
std::string check_vary_key(const std::string& key, const Scenario& sc);

/// The values of run `index` for the ranges, in their order.
std::vector<double> draw_run(std::uint64_t seed, std::uint64_t index, const std::vector<VaryRange>& ranges);

struct SweepSpec {
  std::string scenario_file;
  std::string gains_file;  ///< a gains file over the scenario's controllers ("" none; docs/tuning.md)
  std::vector<control::ControllerKind> controllers;
  std::vector<VaryRange> ranges;
  std::uint64_t runs = 0;
  std::uint64_t seed = 0;
  Mode mode = Mode::kFirmware;
  unsigned threads = 1;
  std::uint64_t shard = 0, shards = 1;  ///< the runs with index % shards == shard
  long long only_run = -1;              ///< >= 0: that run alone
  bool progress = true;                 ///< on stderr
};

/// The runs' indices of spec (its shard, or its one run), ascending.
std::vector<std::uint64_t> sweep_indices(const SweepSpec& spec);

/// Runs them on spec.threads threads; the rows sorted by (run, controller in spec order).
std::vector<SweepRow> run_sweep(const Scenario& sc, const SweepSpec& spec);

/// What the report's header records of the sweep (the same in every shard).
SweepMeta sweep_meta(const SweepSpec& spec);

}  // namespace skid::sim
