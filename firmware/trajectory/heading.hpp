// Tangent heading theta_r = atan2(Ydot_zr, Xdot_zr) of a planar path, its analytic first and second time
// derivatives, and the fixed-size table that makes the heading continuous under random-access sampling.
//
// Unwrapping. atan2 returns the heading modulo 2*pi; a reference that turns several times needs the
// continuous (unwrapped) angle, and sample(t) may be called for any t in any order (Runge-Kutta stages,
// tests). At start-up a trajectory walks its path on a grid of cells, unwraps the heading sequentially and
// stores one unwrapped angle per cell boundary. At sample(t) the raw atan2 is unwrapped relative to the
// nearest stored entry (math::unwrap_near), which is exact as long as the heading changes by less than pi
// within half a cell. The walk enforces |theta_dot| * cell <= max_turn_per_cell_rad() = pi/2 at
// kDenseSamplesPerCell points per cell, which leaves a factor of two (or four between dense samples) for
// rate peaks the dense samples miss, and rejects any step of the heading larger than pi/4 between two
// dense samples (a missed peak, or a velocity reversal: the speed passed through zero between samples). Outside the table's span the nearest entry is the first or last one,
// so the heading stays continuous only while it remains within pi of that entry (docs/trajectories.md).
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "math/rotation.hpp"
#include "math/scalar_math.hpp"

namespace skid::trajectory {

/// Smallest reference speed |z_r_dot| accepted where the heading is the tangent: at zero speed atan2 and the
/// rate formulas below are undefined [m/s].
template <class S>
constexpr S min_reference_speed_mps() { return static_cast<S>(1e-3); }

/// Dense samples per heading-table cell used by the start-up walk (speed and turn-rate checks).
inline constexpr int kDenseSamplesPerCell = 4;

/// Largest accepted |theta_dot| * cell duration during the start-up walk [rad].
template <class S>
constexpr S max_turn_per_cell_rad() { return math::pi<S>() / S(2); }

/// First three time derivatives of z_r = (X_zr, Y_zr).
template <class S>
struct PathDerivatives {
  math::Vec2<S> dz;    ///< [m/s]
  math::Vec2<S> ddz;   ///< [m/s^2]
  math::Vec2<S> dddz;  ///< [m/s^3]
};

/// theta_r (as returned by atan2, in (-pi, pi]) and its time derivatives.
template <class S>
struct TangentHeading {
  S theta_raw_rad;
  S dtheta_radps;
  S ddtheta_radps2;
};

/// theta_r = atan2(Yd, Xd) (the tangent heading of paper 4.2) and its analytic derivatives. With
///   N = Xd*Ydd - Yd*Xdd,  D = Xd^2 + Yd^2:
///   theta_dot  = N / D
///   N_dot      = Xdd*Ydd + Xd*Yddd - Ydd*Xdd - Yd*Xddd = Xd*Yddd - Yd*Xddd   (the Xdd*Ydd terms cancel)
///   D_dot      = 2 (Xd*Xdd + Yd*Ydd)
///   theta_ddot = (N_dot*D - N*D_dot) / D^2 = (Xd*Yddd - Yd*Xddd) / D - 2 theta_dot (Xd*Xdd + Yd*Ydd) / D
/// Requires D > 0 (callers check the speed at start-up).
template <class S>
TangentHeading<S> tangent_heading(const PathDerivatives<S>& d) {
  const S xd = d.dz(0), yd = d.dz(1);
  const S xdd = d.ddz(0), ydd = d.ddz(1);
  const S xddd = d.dddz(0), yddd = d.dddz(1);
  const S den = xd * xd + yd * yd;
  const S rate = (xd * ydd - yd * xdd) / den;
  const S accel = (xd * yddd - yd * xddd) / den - S(2) * rate * (xd * xdd + yd * ydd) / den;
  return {math::atan2(yd, xd), rate, accel};
}

/// The cell boundary 0..last nearest to a point `cells` cell lengths into a table's span: 0 before the span (and
/// for NaN), `last` at or beyond its end.
template <class S>
int nearest_cell_boundary(S cells, int last) {
  if (cells >= static_cast<S>(last)) return last;
  if (cells > S(0)) return static_cast<int>(cells + S(0.5));
  return 0;
}

/// Fixed-capacity table of unwrapped headings, one per cell boundary.
template <class S, int N>
class HeadingTable {
 public:
  static constexpr int kCapacity = N;

  void clear() { size_ = 0; }
  bool full() const { return size_ >= N; }
  int size() const { return size_; }
  void push(S theta_rad) {
    if (size_ < N) theta_[static_cast<std::size_t>(size_++)] = theta_rad;
  }
  S at(int i) const { return theta_[static_cast<std::size_t>(clamp_index(i))]; }
  S last() const { return at(size_ - 1); }

  /// The angle equal to raw_rad modulo 2*pi nearest to entry i (i clamped to the table).
  S unwrap(int i, S raw_rad) const { return math::unwrap_near(raw_rad, at(i)); }

 private:
  int clamp_index(int i) const { return i < 0 ? 0 : (i >= size_ ? (size_ > 0 ? size_ - 1 : 0) : i); }

  std::array<S, static_cast<std::size_t>(N)> theta_{};
  int size_ = 0;
};

enum class HeadingWalkStatus : std::uint8_t {
  kOk = 0,
  kTooSlow,       ///< |z_r_dot| < min_reference_speed_mps() at a dense sample, or z_r_dot reverses between two
  kTurnsTooFast,  ///< |theta_dot| * cell > max_turn_per_cell_rad() at some dense sample
  kNotFinite,     ///< a derivative was not finite
};

template <class S>
struct HeadingWalkResult {
  HeadingWalkStatus status = HeadingWalkStatus::kOk;
  S t_s = S(0);           ///< time of the first failing dense sample
  S theta_end_rad = S(0);  ///< unwrapped heading at the end of the walk
};

/// Walks `cells` cells of duration cell_s from t0_s, sampling the path derivatives eval(t) ->
/// PathDerivatives<S> at kDenseSamplesPerCell points per cell, checks speed and turn rate, unwraps the heading
/// sequentially starting near theta_start_rad, and calls sink(theta) at every cell boundary (k = 1..cells, and
/// k = 0 too when emit_start). Used by check() (no-op sink) and init() (sink appends to a HeadingTable).
template <class S, class Eval, class Sink>
HeadingWalkResult<S> walk_heading(const Eval& eval, S t0_s, S cell_s, int cells, S theta_start_rad, bool emit_start,
                                  Sink&& sink) {
  HeadingWalkResult<S> r;
  S theta = theta_start_rad;
  math::Vec2<S> previous_dz = math::Vec2<S>::Zero();
  const int samples = cells * kDenseSamplesPerCell;
  const S min_speed_sq = math::sq(min_reference_speed_mps<S>());
  for (int k = 0; k <= samples; ++k) {
    const S t = t0_s + cell_s * static_cast<S>(k) / static_cast<S>(kDenseSamplesPerCell);
    const PathDerivatives<S> d = eval(t);
    if (!d.dz.allFinite() || !d.ddz.allFinite() || !d.dddz.allFinite()) {
      r.status = HeadingWalkStatus::kNotFinite;
      r.t_s = t;
      return r;
    }
    if (!(d.dz.squaredNorm() >= min_speed_sq)) {
      r.status = HeadingWalkStatus::kTooSlow;
      r.t_s = t;
      return r;
    }
    const TangentHeading<S> h = tangent_heading(d);
    if (!(math::abs(h.dtheta_radps) * cell_s <= max_turn_per_cell_rad<S>())) {
      r.status = HeadingWalkStatus::kTurnsTooFast;
      r.t_s = t;
      return r;
    }
    // Between dense samples the heading may change by at most ~pi/8 under the rate bound above; a larger step
    // means the rate peaked between samples or the velocity reversed (the speed passed through zero there,
    // e.g. a 1-D path that stops and goes back, whose theta_dot is zero at every sample).
    const S step = math::wrap_pi(h.theta_raw_rad - theta);
    if (k > 0 && !(math::abs(step) <= max_turn_per_cell_rad<S>() / S(2))) {
      r.status = d.dz.dot(previous_dz) > S(0) ? HeadingWalkStatus::kTurnsTooFast : HeadingWalkStatus::kTooSlow;
      r.t_s = t;
      return r;
    }
    previous_dz = d.dz;
    theta = theta + step;
    if (k % kDenseSamplesPerCell == 0 && (k > 0 || emit_start)) sink(theta);
  }
  r.theta_end_rad = theta;
  return r;
}

}  // namespace skid::trajectory
