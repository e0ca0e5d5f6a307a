// DurationHistogram: nearest-rank percentiles resolved to bins, against values computed by hand and by
// sorting the samples.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "app/duration_histogram.hpp"

#include <CppUTest/TestHarness.h>

using skid::app::DurationHistogram;

TEST_GROUP(DurationHistogram){};

TEST(DurationHistogram, EmptyReportsZero) {
  const DurationHistogram h(10);
  CHECK_EQUAL(0u, h.count());
  CHECK_EQUAL(0u, h.min_us());
  CHECK_EQUAL(0u, h.max_us());
  CHECK_EQUAL(0u, h.percentile_us(500));
  DOUBLES_EQUAL(0.0, h.mean_us(), 0.0);
}

TEST(DurationHistogram, UnitBinsGiveTheExactNearestRankPercentile) {
  // 1..100 in a scrambled order: the p-th percentile is ceil(p * 100) for p = 1 %, ..., 100 %.
  DurationHistogram h(1);
  for (std::uint64_t i = 0; i < 100; ++i) h.add((i * 37) % 100 + 1);
  CHECK_EQUAL(1u, h.min_us());
  CHECK_EQUAL(100u, h.max_us());
  DOUBLES_EQUAL(50.5, h.mean_us(), 1e-12);
  for (std::uint32_t pm = 10; pm <= 1000; pm += 10) CHECK_EQUAL(pm / 10, h.percentile_us(pm));
  CHECK_EQUAL(100u, h.percentile_us(999));  // rank ceil(99.9) = 100
  CHECK_EQUAL(1u, h.percentile_us(0));      // rank at least 1
}

TEST(DurationHistogram, WideBinsReportTheBinsLargestValueWithinMinAndMax) {
  // 7 samples; bins of 100 us. Sorted: 120 130 250 260 270 480 510.
  DurationHistogram h(100);
  for (std::uint64_t v : {250u, 120u, 510u, 270u, 130u, 480u, 260u}) h.add(v);
  CHECK_EQUAL(199u, h.percentile_us(200));   // rank ceil(1.4) = 2: 130 in [100, 200)
  CHECK_EQUAL(299u, h.percentile_us(500));   // rank 4: 260 in [200, 300)
  CHECK_EQUAL(499u, h.percentile_us(850));   // rank ceil(5.95) = 6: 480 in [400, 500)
  CHECK_EQUAL(510u, h.percentile_us(1000));  // rank 7: 510 in [500, 600), at most the maximum
  CHECK_EQUAL(120u, h.min_us());
}

TEST(DurationHistogram, NeverBelowTheTruePercentileNorMoreThanABinAbove) {
  // Pseudo-random samples (a linear congruential generator), brute force against the sorted list.
  DurationHistogram h(7);
  std::vector<std::uint64_t> v;
  std::uint64_t x = 12345;
  for (int i = 0; i < 5000; ++i) {
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    v.push_back((x >> 33) % 5000);
    h.add(v.back());
  }
  std::sort(v.begin(), v.end());
  for (std::uint32_t pm : {1u, 10u, 250u, 500u, 900u, 990u, 999u, 1000u}) {
    const std::size_t rank = std::max<std::size_t>(1, (pm * v.size() + 999) / 1000);
    const std::uint64_t truth = v[rank - 1];
    CHECK(h.percentile_us(pm) >= truth);
    CHECK(h.percentile_us(pm) < truth + 7);
  }
}

TEST(DurationHistogram, BeyondTheRangeTheMaximumIsReported) {
  DurationHistogram h(2);  // range 2048 us
  CHECK_EQUAL(2048u, h.range_us());
  h.add(10);
  h.add(5000);
  h.add(9000);
  CHECK_EQUAL(2u, h.overflow());
  CHECK_EQUAL(11u, h.percentile_us(100));  // rank 1: 10 in [10, 12)
  CHECK_EQUAL(9000u, h.percentile_us(500));
  CHECK_EQUAL(9000u, h.max_us());
  h.reset(4);
  CHECK_EQUAL(0u, h.count());
  CHECK_EQUAL(0u, h.overflow());
  CHECK_EQUAL(4u, h.bin_us());
}
