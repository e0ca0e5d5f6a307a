// A distribution of durations in microseconds in fixed memory, for the real-time loop's statistics
// (SYNC jitter, cycle latency): kBins bins of bin_us() each from 0, an overflow bin above
// kBins * bin_us(), and the exact count, minimum, maximum and sum. add() is O(1), allocation-free and
// never fails; a bin's count saturates at 2^32 - 1 (some 99 days at 500 Hz).
//
// Percentiles are nearest-rank: the p-th is the smallest sample v such that at least p of all samples
// are <= v. The histogram resolves it to the bin holding it and reports that bin's largest value,
// (b + 1) bin_us - 1, clamped to [min_us(), max_us()]: never below the true percentile, at most one bin
// above it, exact with bin_us() = 1; in the overflow bin it reports max_us().
#pragma once

#include <cstddef>
#include <cstdint>

namespace skid::app {

class DurationHistogram {
 public:
  static constexpr std::size_t kBins = 1024;

  explicit DurationHistogram(std::uint32_t bin_us = 1) { reset(bin_us); }

  /// Forgets every sample; bin_us 0 is taken as 1.
  void reset(std::uint32_t bin_us) {
    bin_us_ = bin_us == 0 ? 1 : bin_us;
    for (std::uint32_t& b : bins_) b = 0;
    overflow_ = 0;
    count_ = sum_us_ = max_us_ = 0;
    min_us_ = UINT64_MAX;
  }

  void add(std::uint64_t value_us) {
    const std::uint64_t b = value_us / bin_us_;
    std::uint32_t& slot = b < kBins ? bins_[b] : overflow_;
    if (slot != UINT32_MAX) ++slot;
    ++count_;
    sum_us_ += value_us;
    if (value_us < min_us_) min_us_ = value_us;
    if (value_us > max_us_) max_us_ = value_us;
  }

  std::uint64_t count() const { return count_; }
  std::uint64_t min_us() const { return count_ == 0 ? 0 : min_us_; }  ///< 0 when empty
  std::uint64_t max_us() const { return max_us_; }                    ///< 0 when empty
  double mean_us() const { return count_ == 0 ? 0.0 : static_cast<double>(sum_us_) / static_cast<double>(count_); }
  std::uint32_t bin_us() const { return bin_us_; }
  std::uint64_t range_us() const { return static_cast<std::uint64_t>(kBins) * bin_us_; }  ///< first overflow value
  std::uint64_t overflow() const { return overflow_; }  ///< samples >= range_us()

  /// The per_mille / 1000 percentile (see above), per_mille in 0..1000 (larger is taken as 1000);
  /// 0 when empty.
  std::uint64_t percentile_us(std::uint32_t per_mille) const {
    if (count_ == 0) return 0;
    if (per_mille > 1000) per_mille = 1000;
    std::uint64_t rank = (static_cast<std::uint64_t>(per_mille) * count_ + 999) / 1000;  // ceil
    if (rank == 0) rank = 1;
    std::uint64_t seen = 0;
    for (std::size_t b = 0; b < kBins; ++b) {
      seen += bins_[b];
      if (seen >= rank) {
        const std::uint64_t top = (static_cast<std::uint64_t>(b) + 1) * bin_us_ - 1;
        return top > max_us_ ? max_us_ : (top < min_us_ ? min_us_ : top);
      }
    }
    return max_us_;
  }

 private:
  std::uint32_t bin_us_ = 1;
  std::uint32_t bins_[kBins];
  std::uint32_t overflow_ = 0;
  std::uint64_t count_ = 0;
  std::uint64_t sum_us_ = 0;
  std::uint64_t min_us_ = UINT64_MAX;
  std::uint64_t max_us_ = 0;
};

}  // namespace skid::app
