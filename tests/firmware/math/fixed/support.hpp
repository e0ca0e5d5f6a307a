// Helpers of the fixed-point tests: exact reference values in long double (64-bit mantissa on x86-64:
// every Q31.32 value converts exactly) and a deterministic random source.
#pragma once

#include <cfloat>
#include <cmath>
#include <cstdint>

#include "math/fixed/q31_32.hpp"

namespace skid::test {

using Q = math::fixed::Q31_32;

inline long double exact(Q q) { return std::ldexp(static_cast<long double>(q.raw()), -32); }

/// |q - ref| in LSB (2^-32).
inline long double lsb_error(Q q, long double ref) {
  return std::fabs(static_cast<long double>(q.raw()) - std::ldexp(ref, 32));
}

/// Where long double is not the x87 format (aarch64: IEEE quad in software, and these tests run under
/// qemu-user), the dense grids and the random samples are thinned by this factor; the extremes are always
/// covered.
#if LDBL_MANT_DIG == 64
inline constexpr int kGridThinning = 1;
#else
inline constexpr int kGridThinning = 64;
#endif

/// xorshift64*: reproducible raw words.
class Random {
 public:
  explicit Random(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    s_ ^= s_ >> 12;
    s_ ^= s_ << 25;
    s_ ^= s_ >> 27;
    return s_ * 0x2545F4914F6CDD1DULL;
  }
  /// A raw word with a random magnitude of 0..62 bits and a random sign (log-uniform over the range).
  std::int64_t raw_log_uniform() {
    const int bits = static_cast<int>(next() % 64u);
    const std::uint64_t m = bits == 0 ? 0 : (next() >> (64 - bits)) & 0x7FFFFFFFFFFFFFFFULL;
    const auto v = static_cast<std::int64_t>(m);
    return (next() & 1u) != 0 ? -v : v;
  }

 private:
  std::uint64_t s_;
};

}  // namespace skid::test
