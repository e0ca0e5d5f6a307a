// The sweep report: percentiles against hand-computed values (type 7: rank (n - 1) p, linear between order
// statistics), the CSV read back to the same rows and bytes, the summary of failed runs, the row order.
#include <cstdint>
#include <string>
#include <vector>

#include "sweep/sweep_report.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid::sim;

TEST_GROUP(SweepReport){};

TEST(SweepReport, percentiles_by_hand) {
  // sorted 1 2 3 4 10: p50 rank 2 -> 3; p95 rank 3.8 -> 4 + 0.8 (10 - 4) = 8.8; p0 -> 1; p100 -> 10
  const std::vector<double> v{10, 3, 1, 4, 2};
  DOUBLES_EQUAL(3.0, percentile(v, 0.5), 1e-15);
  DOUBLES_EQUAL(8.8, percentile(v, 0.95), 1e-12);
  DOUBLES_EQUAL(1.0, percentile(v, 0.0), 0);
  DOUBLES_EQUAL(10.0, percentile(v, 1.0), 0);
  // even count 1 2 3 4: p50 rank 1.5 -> 2.5; p95 rank 2.85 -> 3.85
  DOUBLES_EQUAL(2.5, percentile({4, 1, 3, 2}, 0.5), 1e-15);
  DOUBLES_EQUAL(3.85, percentile({4, 1, 3, 2}, 0.95), 1e-12);
  DOUBLES_EQUAL(7.0, percentile({7}, 0.95), 0);
  DOUBLES_EQUAL(0.0, percentile({}, 0.5), 0);
}

namespace {

std::vector<SweepRow> sample_rows() {
  SweepRow a;
  a.run = 0;
  a.controller = "iol";
  a.values = {0.1, 123.456789012345678};
  a.completed = true;
  a.rms[0] = 1;
  a.rms[1] = 2;
  a.rms[2] = 0.5;
  a.rms_position_m = 2.2360679775;
  a.peak_F1_n = 100;
  a.peak_F2_nm = 50;
  SweepRow b = a;
  b.run = 1;
  b.completed = false;
  b.failure = "diverged at t = 1 s: speed, too high";
  SweepRow c = a;
  c.run = 2;
  c.rms[0] = 3;
  c.rms_position_m = 3.6055512755;
  return {a, b, c};
}

}  // namespace

TEST(SweepReport, the_csv_reads_back_to_the_same_rows_and_bytes) {
  SweepMeta meta;
  meta.lines = {"skid-sim sweep x.yaml --runs 3 --seed 1"};
  meta.keys = {"terrain.mu", "plant.vehicle.mass_kg"};
  const std::string text = sweep_csv(meta, sample_rows());
  SweepMeta m2;
  std::vector<SweepRow> r2;
  CHECK_EQUAL(std::string(""), parse_sweep_csv(text, m2, r2));
  CHECK_TRUE(m2.lines == meta.lines);
  CHECK_TRUE(m2.keys == meta.keys);
  CHECK_EQUAL(3u, r2.size());
  DOUBLES_EQUAL(123.456789012345678, r2[0].values[1], 0);  // %.17g: the drawn value exactly
  CHECK_FALSE(r2[1].completed);
  CHECK_EQUAL(std::string("diverged at t = 1 s: speed; too high"), r2[1].failure);  // no comma inside a cell
  CHECK_EQUAL(text, sweep_csv(m2, r2));
}

TEST(SweepReport, the_summary_counts_failures_and_takes_percentiles_over_completed_runs) {
  const std::string s = sweep_summary_csv(sample_rows());
  // completed runs 0 and 2: rms_x {1, 3}: p50 2, p95 1 + 0.95 * 2 = 2.9, max 3
  CHECK(s.find("iol,3,1,0.333333,rms_x_m,2,2.9,3\n") != std::string::npos);
  CHECK(s.find("iol,3,1,0.333333,rms_y_m,2,2,2\n") != std::string::npos);
}

TEST(SweepReport, rows_sort_by_run_then_controller_order) {
  std::vector<SweepRow> rows(4);
  rows[0].run = 1, rows[0].controller = "dfl";
  rows[1].run = 0, rows[1].controller = "dfl";
  rows[2].run = 1, rows[2].controller = "iol";
  rows[3].run = 0, rows[3].controller = "iol";
  sort_rows(rows, {"iol", "dfl"});
  CHECK_EQUAL(0u, rows[0].run);
  CHECK_EQUAL(std::string("iol"), rows[0].controller);
  CHECK_EQUAL(std::string("dfl"), rows[1].controller);
  CHECK_EQUAL(1u, rows[2].run);
  CHECK_EQUAL(std::string("iol"), rows[2].controller);
}

// The rows of a merge are the whole sweep of the header's command: each run 0..N-1 with each controller.
TEST(SweepReport, missing_rows_names_what_a_left_out_shard_leaves_out) {
  SweepMeta meta;
  meta.lines = {"skid-sim sweep x.yaml --controller iol,dfl --vary terrain.mu=0.5:1 --runs 4 --seed 1 --mode firmware"};
  std::vector<SweepRow> rows;
  for (std::uint64_t i = 0; i < 4; ++i)
    for (const char* c : {"iol", "dfl"}) {
      SweepRow r;
      r.run = i;
      r.controller = c;
      rows.push_back(r);
    }
  CHECK_EQUAL(std::string(""), missing_rows(meta, rows));
  // shard 0/2 left out: runs 0 and 2
  std::vector<SweepRow> odd;
  for (const SweepRow& r : rows)
    if (r.run % 2 == 1) odd.push_back(r);
  CHECK_EQUAL(std::string("the rows are 4 of the sweep's 8 (4 runs x 2 controllers); missing run 0 with iol, run 0 "
                          "with dfl, run 2 with iol and 1 more"),
              missing_rows(meta, odd));
  std::vector<SweepRow> one_less(rows.begin(), rows.end() - 1);
  CHECK_EQUAL(std::string("the rows are 7 of the sweep's 8 (4 runs x 2 controllers); missing run 3 with dfl"),
              missing_rows(meta, one_less));
  // a row beyond --runs, or of a controller the command does not name
  std::vector<SweepRow> more = rows;
  more.push_back(rows[0]);
  more.back().run = 4;
  CHECK_EQUAL(std::string("run 4 with iol is not of the sweep (--runs 4 --controller iol,dfl)"), missing_rows(meta, more));
  more.back().run = 0;
  more.back().controller = "backstepping";
  CHECK_EQUAL(std::string("run 0 with backstepping is not of the sweep (--runs 4 --controller iol,dfl)"),
              missing_rows(meta, more));
  // a header without the command's extent
  SweepMeta bare;
  bare.lines = {"skid-sim sweep x.yaml --seed 1"};
  CHECK_EQUAL(std::string("the header's command names no --runs N and --controller C"), missing_rows(bare, rows));
  CHECK_EQUAL(std::string("no header line with the sweep's command"), missing_rows(SweepMeta{}, rows));
}
