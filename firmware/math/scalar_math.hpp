// Elementary functions used by the numeric core, gathered in one namespace so that every routine
// is written once on a scalar template parameter S. double and float resolve to <cmath>, the
// fixed-point scalar (math/fixed/q31_32.hpp) to its own overloads, brought in here by using-declarations
// (found by ordinary lookup from the core's qualified math:: calls, and by ADL from Eigen).
#pragma once

#include <cmath>
#include <limits>

#include "math/fixed/q31_32.hpp"

namespace skid::math {

using std::abs;
using std::atan2;
using std::cos;
using std::exp;
using std::floor;
using std::isfinite;
using std::sin;
using std::sqrt;
using std::tanh;

using fixed::abs;
using fixed::atan2;
using fixed::cos;
using fixed::floor;
using fixed::isfinite;
using fixed::sin;
using fixed::sqrt;
using fixed::tanh;

template <class S>
constexpr S pi() { return static_cast<S>(3.14159265358979323846); }

template <class S>
constexpr S two_pi() { return static_cast<S>(6.28318530717958647692); }

template <class S>
constexpr S quiet_nan() { return std::numeric_limits<S>::quiet_NaN(); }

template <class S>
constexpr S sq(S x) { return x * x; }

template <class S>
constexpr S clamp(S x, S lo, S hi) { return x < lo ? lo : (x > hi ? hi : x); }

/// Wraps an angle to [-pi, pi).
template <class S>
S wrap_pi(S angle_rad) {
  const S k = floor((angle_rad + pi<S>()) / two_pi<S>());
  return angle_rad - k * two_pi<S>();
}

/// Returns the angle equal to raw_rad modulo 2*pi that is nearest to near_rad (continuous unwrapping).
template <class S>
S unwrap_near(S raw_rad, S near_rad) {
  return near_rad + wrap_pi(raw_rad - near_rad);
}

}  // namespace skid::math
