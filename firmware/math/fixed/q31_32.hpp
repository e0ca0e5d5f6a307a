// Q31.32 fixed point: a signed 64-bit integer holding value * 2^32 (31 integer bits, 32 fractional bits),
// the scalar of the portable core on microcontrollers without a floating-point unit. The format comes
// from the range analysis of docs/fixed-point.md: inside the operating envelope the laws' intermediates
// reach 5e7 (the IOL demand is bounded by 1e9), while their sensitivity to the inputs (up to 2.3e6 N per
// m/s) asks for a resolution near 2^-32: a dynamic range of 2^62 that no 32-bit format offers.
//
// Arithmetic.
// - Range [-(2^63 - 1), 2^63 - 1] / 2^32, symmetric (negation and abs never overflow); resolution
//   2^-32 = 2.3e-10. The raw word INT64_MIN is never produced.
// - +, -, *, / and the conversions saturate: a result beyond the range is clamped to +-max and counted.
//   No operation has undefined behaviour, whatever the operands.
// - * and / round to nearest, ties away from zero (error <= 1/2 LSB); products use the full 128-bit
//   product (math/fixed/wide_uint.hpp).
// - x / 0 gives +-max (0 / 0 gives 0) and counts a division by zero.
// - Events go to the active sink (math/arithmetic_events.hpp): the counters of the controller whose
//   ArithmeticScope is open, else the per-thread fallback unscoped_events(). On hosted builds the active
//   sink is thread_local, so controllers running in different threads never share counters; on bare
//   metal (no threads) it is a plain static.
// - Everything is integer arithmetic, so every target computes the same bits (host and Cortex-M agree
//   word for word; firmware/boards/mps2).
//
// Elementary functions (declared here, defined in math/fixed/q31_32.cpp). Maximum errors over the whole
// input range, against long double (tests/firmware/math/fixed/elementary_test.cpp), in LSB = 2^-32:
// sin, cos, atan2, tanh <= 0.51 (measured 0.50004: the final rounding plus ~4e-5 of their own); sqrt,
// *, / <= 0.5 (correctly rounded); floor, abs: exact. The core needs no exp, so none is provided.
#pragma once

#include <concepts>
#include <cstdint>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "math/arithmetic_events.hpp"
#include "math/fixed/wide_uint.hpp"

namespace skid::math::fixed {

class Q31_32;

namespace detail {
/// Event reporting (cold paths, out of line).
void note_saturation();
void note_division_by_zero();
void note_domain_error();
ArithmeticEvents* exchange_active_events(ArithmeticEvents* sink);
}  // namespace detail

/// Where events go while no ArithmeticScope is open (per thread on hosted builds).
ArithmeticEvents& unscoped_events();

class Q31_32 {
 public:
  using Raw = std::int64_t;
  static constexpr int kFracBits = 32;
  static constexpr Raw kOneRaw = Raw{1} << kFracBits;
  static constexpr Raw kMaxRaw = std::numeric_limits<Raw>::max();
  static constexpr Raw kMinRaw = -kMaxRaw;

  constexpr Q31_32() = default;

  /// Integers: exact for |v| < 2^31, saturated beyond.
  template <std::integral I>
    requires(!std::same_as<I, bool>)
  constexpr explicit Q31_32(I v) : raw_(from_integer(v)) {}

  /// Floating point: rounded to nearest (ties away from zero); saturated beyond the range; NaN -> 0
  /// (counted as a domain error).
  template <std::floating_point F>
  constexpr explicit Q31_32(F v) : raw_(from_floating(static_cast<double>(v))) {}

  /// The value whose raw word is r (INT64_MIN, outside the symmetric range, saturates to kMinRaw).
  static constexpr Q31_32 from_raw(Raw r) {
    Q31_32 q;
    if (r == std::numeric_limits<Raw>::min()) {
      saturation_event();
      r = kMinRaw;
    }
    q.raw_ = r;
    return q;
  }
  static constexpr Q31_32 max() { return from_raw(kMaxRaw); }
  static constexpr Q31_32 lowest() { return from_raw(kMinRaw); }
  /// One LSB, 2^-32.
  static constexpr Q31_32 epsilon() { return from_raw(1); }

  constexpr Raw raw() const { return raw_; }

  /// Exact for |value| < 2^21, rounded to double beyond.
  template <std::floating_point F>
  constexpr explicit operator F() const {
    return static_cast<F>(static_cast<double>(raw_) * (1.0 / 4294967296.0));
  }
  /// Truncation toward zero (as for float -> int).
  template <std::integral I>
    requires(!std::same_as<I, bool>)
  constexpr explicit operator I() const {
    const Raw t = raw_ / kOneRaw;
    if (t > static_cast<Raw>(std::numeric_limits<I>::max())) return std::numeric_limits<I>::max();
    if (t < static_cast<Raw>(std::numeric_limits<I>::min())) return std::numeric_limits<I>::min();
    return static_cast<I>(t);
  }

  constexpr Q31_32 operator-() const { return from_raw(-raw_); }
  constexpr Q31_32 operator+() const { return *this; }

  friend constexpr bool operator==(Q31_32 a, Q31_32 b) { return a.raw_ == b.raw_; }
  friend constexpr auto operator<=>(Q31_32 a, Q31_32 b) { return a.raw_ <=> b.raw_; }

  friend constexpr Q31_32 operator+(Q31_32 a, Q31_32 b) {
    Raw r = 0;
    if (__builtin_add_overflow(a.raw_, b.raw_, &r)) return saturated(a.raw_ > 0);
    return from_raw(r);
  }
  friend constexpr Q31_32 operator-(Q31_32 a, Q31_32 b) {
    Raw r = 0;
    if (__builtin_sub_overflow(a.raw_, b.raw_, &r)) return saturated(a.raw_ > 0);
    return from_raw(r);
  }
  friend constexpr Q31_32 operator*(Q31_32 a, Q31_32 b) {
    const bool negative = (a.raw_ < 0) != (b.raw_ < 0);
    // |a| |b| / 2^32, rounded: add 2^31 to the 128-bit product, keep bits 32..95.
    const detail::U128 p = detail::add(detail::mul_u64(magnitude(a.raw_), magnitude(b.raw_)), std::uint64_t{1} << 31);
    if ((p.hi >> 31) != 0) return saturated(!negative);
    const auto m = static_cast<Raw>((p.hi << 32) | (p.lo >> 32));
    return from_raw(negative ? -m : m);
  }
  friend Q31_32 operator/(Q31_32 a, Q31_32 b);

  constexpr Q31_32& operator+=(Q31_32 b) { return *this = *this + b; }
  constexpr Q31_32& operator-=(Q31_32 b) { return *this = *this - b; }
  constexpr Q31_32& operator*=(Q31_32 b) { return *this = *this * b; }
  Q31_32& operator/=(Q31_32 b) { return *this = *this / b; }

  static constexpr std::uint64_t magnitude(Raw r) {
    return r < 0 ? std::uint64_t{0} - static_cast<std::uint64_t>(r) : static_cast<std::uint64_t>(r);
  }
  /// +-max, counted.
  static constexpr Q31_32 saturated(bool positive) {
    saturation_event();
    Q31_32 q;
    q.raw_ = positive ? kMaxRaw : kMinRaw;
    return q;
  }

 private:
  static constexpr void saturation_event() {
    if (!std::is_constant_evaluated()) detail::note_saturation();
  }

  template <class I>
  static constexpr Raw from_integer(I v) {
    if constexpr (std::is_signed_v<I>) {
      const auto w = static_cast<long long>(v);
      if (w > 0x7FFFFFFFLL) return saturated(true).raw_;
      if (w < -0x7FFFFFFFLL) return saturated(false).raw_;
      return static_cast<Raw>(w) * kOneRaw;
    } else {
      const auto w = static_cast<unsigned long long>(v);
      if (w > 0x7FFFFFFFULL) return saturated(true).raw_;
      return static_cast<Raw>(w) * kOneRaw;
    }
  }

  static constexpr Raw from_floating(double v) {
    if (v != v) {
      if (!std::is_constant_evaluated()) detail::note_domain_error();
      return 0;
    }
    const double scaled = v * 4294967296.0;                   // exact (power of two), or +-inf
    constexpr double kLimit = 9223372036854775807.0;            // rounds to 2^63
    if (scaled >= kLimit) return saturated(true).raw_;
    if (scaled <= -kLimit) return saturated(false).raw_;
    constexpr double kIntegral = 4503599627370496.0;            // 2^52: from here on every double is an integer
    if (scaled >= kIntegral || scaled <= -kIntegral) return static_cast<Raw>(scaled);
    return static_cast<Raw>(scaled < 0 ? scaled - 0.5 : scaled + 0.5);  // exact below 2^52, then truncated
  }

  Raw raw_ = 0;
};

Q31_32 sin(Q31_32 x);
Q31_32 cos(Q31_32 x);
/// Angle of (x, y) in [-pi, pi]; atan2(0, 0) = 0, atan2(0, x < 0) = pi.
Q31_32 atan2(Q31_32 y, Q31_32 x);
Q31_32 tanh(Q31_32 x);
/// sqrt(x) for x >= 0; sqrt of a negative x is 0 and counts a domain error.
Q31_32 sqrt(Q31_32 x);

constexpr Q31_32 abs(Q31_32 x) { return x.raw() < 0 ? -x : x; }
/// Largest integer <= x (saturates below -2^31 + 2^-32, i.e. only for the lowest values).
constexpr Q31_32 floor(Q31_32 x) {
  const Q31_32::Raw r = x.raw() & ~(Q31_32::kOneRaw - 1);
  return Q31_32::from_raw(r);
}
/// Fixed-point values are always finite.
constexpr bool isfinite(Q31_32) { return true; }

}  // namespace skid::math::fixed

namespace skid::math {

/// Makes `sink` the active event sink of the fixed-point arithmetic of this thread until destruction.
template <>
class ArithmeticScope<fixed::Q31_32> {
 public:
  explicit ArithmeticScope(ArithmeticEvents& sink) : previous_(fixed::detail::exchange_active_events(&sink)) {}
  ~ArithmeticScope() { (void)fixed::detail::exchange_active_events(previous_); }
  ArithmeticScope(const ArithmeticScope&) = delete;
  ArithmeticScope& operator=(const ArithmeticScope&) = delete;

 private:
  ArithmeticEvents* previous_;
};

}  // namespace skid::math

template <>
class std::numeric_limits<skid::math::fixed::Q31_32> {
  using Q = skid::math::fixed::Q31_32;

 public:
  static constexpr bool is_specialized = true;
  static constexpr bool is_signed = true;
  static constexpr bool is_integer = false;
  static constexpr bool is_exact = true;
  static constexpr bool has_infinity = false;
  static constexpr bool has_quiet_NaN = false;
  static constexpr bool has_signaling_NaN = false;
  static constexpr bool is_bounded = true;
  static constexpr bool is_modulo = false;
  static constexpr int radix = 2;
  static constexpr int digits = 63;
  static constexpr int digits10 = 18;
  static constexpr Q min() { return Q::epsilon(); }
  static constexpr Q max() { return Q::max(); }
  static constexpr Q lowest() { return Q::lowest(); }
  static constexpr Q epsilon() { return Q::epsilon(); }
  static constexpr Q round_error() { return Q::from_raw(Q::kOneRaw / 2); }
  /// No NaN: zero, as numeric_limits gives for every type without one.
  static constexpr Q quiet_NaN() { return Q(); }
  static constexpr Q infinity() { return Q(); }
  static constexpr Q signaling_NaN() { return Q(); }
  static constexpr Q denorm_min() { return Q::epsilon(); }
};

namespace Eigen {

/// Q31.32 as an Eigen scalar (Eigen's "Using custom scalar types"): a real, signed, non-integer type.
template <>
struct NumTraits<skid::math::fixed::Q31_32> : GenericNumTraits<skid::math::fixed::Q31_32> {
  using Q = skid::math::fixed::Q31_32;
  using Real = Q;
  using NonInteger = Q;
  using Literal = Q;
  using Nested = Q;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,  // the default constructor sets zero
    ReadCost = 1,
    AddCost = 2,
    MulCost = 8,
  };
  static constexpr Q epsilon() { return Q::epsilon(); }
  static constexpr Q dummy_precision() { return Q::from_raw(1 << 12); }  // ~1e-6
  static constexpr Q highest() { return Q::max(); }
  static constexpr Q lowest() { return Q::lowest(); }
  static constexpr int digits10() { return 9; }
};

}  // namespace Eigen
