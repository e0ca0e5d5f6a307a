// The sweep's report: one CSV row per (run, controller), and the summary per controller computed from the rows
// (so that `skid-sim merge` of shard CSVs and a single-process sweep give the same bytes).
//   sweep.csv:    "# " header lines (the sweep's command), a column line, then the rows sorted by run index and
//                 controller; values printed with %.17g (drawn values) / %.9g (figures);
//   summary.csv:  per controller: runs, failed, failure rate, p50, p95 and max of the RMS p~x, p~y, p~theta and
//                 of the position RMS over the completed runs.
// Percentiles: linear interpolation between order statistics, rank h = (n - 1) p of the sorted values x_0..x_{n-1},
//   q = x_floor(h) + (h - floor(h)) (x_floor(h)+1 - x_floor(h))   (numpy's default, Hyndman-Fan type 7).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace skid::sim {

struct SweepRow {
  std::uint64_t run = 0;
  std::string controller;
  std::vector<double> values;  ///< the drawn values, in the order of the --vary keys
  bool completed = false;
  std::string failure;         ///< why not completed
  double rms[3] = {0, 0, 0};   ///< p~x [m], p~y [m], p~theta [rad]
  double rms_position_m = 0;   ///< sqrt(rms_x^2 + rms_y^2)
  double peak_F1_n = 0, peak_F2_nm = 0;
};

struct SweepMeta {
  std::vector<std::string> lines;  ///< the "# " header lines (without "# ")
  std::vector<std::string> keys;   ///< the --vary keys
};

/// Percentile p in [0, 1] of values (type 7 above); 0 for none.
double percentile(std::vector<double> values, double p);

std::string sweep_csv(const SweepMeta& meta, const std::vector<SweepRow>& rows);
/// Parses a sweep CSV; returns "" or what is wrong (with the line number).
std::string parse_sweep_csv(const std::string& text, SweepMeta& meta, std::vector<SweepRow>& rows);

std::string sweep_summary_csv(const std::vector<SweepRow>& rows);

/// Whether rows hold the whole sweep: each run 0..N-1 with each controller, where N and the controllers are the
/// `--runs N` and `--controller C1,C2` of the command in meta's first header line (as sweep_meta() writes it).
/// "" when they do; else what is missing or not of the sweep, the first few rows of it by run and controller.
/// A row twice is not checked here (merge names it before).
std::string missing_rows(const SweepMeta& meta, const std::vector<SweepRow>& rows);

/// Sorts by run index, then by the order in which the controllers first appear in `order` (stable).
void sort_rows(std::vector<SweepRow>& rows, const std::vector<std::string>& order);

}  // namespace skid::sim
