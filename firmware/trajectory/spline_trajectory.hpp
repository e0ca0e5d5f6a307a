// Smooth reference through user waypoints (t_i, X_i, Y_i): a clamped cubic spline per axis (C2 in t).
//
// End conditions: the velocity z_r_dot at the first and at the last waypoint is given
// (start_velocity_mps / end_velocity_mps) or, when not given, is the chord velocity of the first / last
// segment, (z_1 - z_0)/(t_1 - t_0) and (z_{n-1} - z_{n-2})/(t_{n-1} - t_{n-2}).
// Outside [t_0, t_{n-1}] the reference continues at constant velocity along the end tangents:
//   t > t_{n-1}: z_r = z_{n-1} + v_end (t - t_{n-1}),  t < t_0: z_r = z_0 + v_start (t - t_0),
// with zero acceleration and jerk and a constant heading. Position and velocity stay continuous there; the
// acceleration (and theta_dot) jump to zero. A held position would leave the tangent heading undefined.
//
// Heading: theta_r = atan2(Ydot, Xdot), unwrapped through a HeadingTable with kSplineHeadingCellsPerSegment
// cells per segment (heading.hpp). init() walks every segment densely and rejects a spline whose speed falls
// below 1e-3 m/s or whose heading turns by more than pi/2 within one cell, naming the segment's first waypoint.
#pragma once

#include <array>
#include <cstddef>

#include "config/config_error.hpp"
#include "config/param_table.hpp"
#include "math/rotation.hpp"
#include "math/scalar_math.hpp"
#include "trajectory/heading.hpp"
#include "trajectory/reference_sample.hpp"

namespace skid::trajectory {

using config::ConfigError;

inline constexpr int kMaxWaypoints = 64;
inline constexpr int kSplineHeadingCellsPerSegment = 16;


template <class S>
struct Waypoint {
  S t_s = S(0);  ///< time [s], strictly increasing along the list
  S x_m = S(0);  ///< X_zr(t_s) [m]
  S y_m = S(0);  ///< Y_zr(t_s) [m]
};

template <class S>
struct SplineConfig {
  std::array<Waypoint<S>, static_cast<std::size_t>(kMaxWaypoints)> waypoints{};
  /// Number of waypoints given. push_back() keeps counting past kMaxWaypoints (dropping the excess) so that
  /// check() reports the overflow.
  int count = 0;
  bool start_velocity_given = false;
  math::Vec2<S> start_velocity_mps = math::Vec2<S>::Zero();  ///< z_r_dot(t_0) [m/s] when given
  bool end_velocity_given = false;
  math::Vec2<S> end_velocity_mps = math::Vec2<S>::Zero();  ///< z_r_dot(t_{n-1}) [m/s] when given

  /// Appends a waypoint; false (and count still incremented) when the list is full.
  bool push_back(S t_s, S x_m, S y_m) {
    if (count >= 0 && count < kMaxWaypoints) {
      waypoints[static_cast<std::size_t>(count)] = {t_s, x_m, y_m};
      ++count;
      return true;
    }
    ++count;
    return false;
  }

  /// The file keys (trajectory.* with type: spline), units and ranges.
  static constexpr const config::ParamTable& params();
  /// Static checks: the table's (count, finite values, t_s >= 0) and strictly increasing times. The speed and
  /// turn-rate checks need the built spline and are made by SplineTrajectory::init().
  ConfigError check() const;

  template <class T>
  SplineConfig<T> cast() const {
    SplineConfig<T> o;
    for (std::size_t i = 0; i < waypoints.size(); ++i) {
      o.waypoints[i] = {T(waypoints[i].t_s), T(waypoints[i].x_m), T(waypoints[i].y_m)};
    }
    o.count = count;
    o.start_velocity_given = start_velocity_given;
    o.start_velocity_mps = start_velocity_mps.template cast<T>();
    o.end_velocity_given = end_velocity_given;
    o.end_velocity_mps = end_velocity_mps.template cast<T>();
    return o;
  }
};

inline constexpr config::ParamColumn kWaypointColumns[] = {
    {"t_s", "s", config::interval("[0, 1e5]")},
    {"x_m", "m", config::interval("[-1e6, 1e6]")},
    {"y_m", "m", config::interval("[-1e6, 1e6]")},
};

template <class S>
inline constexpr config::Param kSplineParams[] = {
    config::records<&SplineConfig<S>::waypoints, &SplineConfig<S>::count, &Waypoint<S>::t_s, &Waypoint<S>::x_m,
                    &Waypoint<S>::y_m>("waypoints", "points [t_s, x_m, y_m] the reference passes through",
                                       kWaypointColumns, 2, kMaxWaypoints)
        .as_required()
        .with_rule("such that t_s increases strictly from one waypoint to the next"),
    config::list<&SplineConfig<S>::start_velocity_mps>("start_velocity_mps", "m/s", "[-100, 100]",
                                                       "z_r_dot at the first waypoint [vx, vy]", 2, 2)
        .template given_by<&SplineConfig<S>::start_velocity_given>()
        .with_default_text("the chord velocity of the first segment"),
    config::list<&SplineConfig<S>::end_velocity_mps>("end_velocity_mps", "m/s", "[-100, 100]",
                                                     "z_r_dot at the last waypoint [vx, vy]", 2, 2)
        .template given_by<&SplineConfig<S>::end_velocity_given>()
        .with_default_text("the chord velocity of the last segment"),
};

template <class S>
inline constexpr config::ParamTable kSplineTable{kSplineParams<S>};

template <class S>
constexpr const config::ParamTable& SplineConfig<S>::params() {
  return kSplineTable<S>;
}

template <class S>
ConfigError SplineConfig<S>::check() const {
  if (const ConfigError e = config::check_params(*this); !e.ok()) return e;
  for (int i = 1; i < count; ++i) {
    if (!(waypoints[static_cast<std::size_t>(i)].t_s > waypoints[static_cast<std::size_t>(i - 1)].t_s)) {
      ConfigError e = config::rule_violation(params(), "waypoints", i);
      e.member = "t_s";
      return e;
    }
  }
  return {};
}

template <class S>
class SplineTrajectory final : public Trajectory<S> {
 public:
  static constexpr int kMaxSegments = kMaxWaypoints - 1;

  /// Checks the config, builds the spline and its heading table. On failure the trajectory is left empty
  /// (waypoint_count() == 0, sample() returns zeros) and failure_time_s() holds the time of a failed dense
  /// sample (speed or turn rate), NaN for a static error.
  ConfigError init(const SplineConfig<S>& config) {
    n_ = 0;
    failure_time_s_ = math::quiet_nan<S>();
    const ConfigError e = config.check();
    if (!e.ok()) return e;
    const int n = config.count;
    const auto wp = [&config](int i) -> const Waypoint<S>& { return config.waypoints[static_cast<std::size_t>(i)]; };
    const auto point = [&wp](int i) {
      math::Vec2<S> z;
      z << wp(i).x_m, wp(i).y_m;
      return z;
    };

    for (int i = 0; i < n; ++i) t_[idx(i)] = wp(i).t_s;
    const S h_first = t_[1] - t_[0];
    const S h_last = t_[idx(n - 1)] - t_[idx(n - 2)];
    v_start_ = config.start_velocity_given ? config.start_velocity_mps : math::Vec2<S>((point(1) - point(0)) / h_first);
    v_end_ = config.end_velocity_given ? config.end_velocity_mps
                                       : math::Vec2<S>((point(n - 1) - point(n - 2)) / h_last);
    z_start_ = point(0);
    z_end_ = point(n - 1);

    // Second derivatives M_i at the knots: tridiagonal system of the clamped cubic spline (both axes at once),
    //   row 0:        2 h_0 M_0 + h_0 M_1                                = 6 (s_0 - v_start)
    //   row i:        h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (s_i - s_{i-1})
    //   row n-1:      h_{n-2} M_{n-2} + 2 h_{n-2} M_{n-1}                = 6 (v_end - s_{n-2})
    // with h_i = t_{i+1} - t_i and the chord slopes s_i = (z_{i+1} - z_i) / h_i; solved by the Thomas
    // algorithm (the matrix is strictly diagonally dominant).
    std::array<S, kMaxWaypoints> c_prime{};
    std::array<math::Vec2<S>, kMaxWaypoints> d_prime{};
    std::array<math::Vec2<S>, kMaxWaypoints> m{};
    const auto h = [this](int i) { return t_[idx(i + 1)] - t_[idx(i)]; };
    const auto slope = [&](int i) { return math::Vec2<S>((point(i + 1) - point(i)) / h(i)); };
    for (int i = 0; i < n; ++i) {
      S sub = S(0), diag = S(1), sup = S(0);
      math::Vec2<S> rhs;
      if (i == 0) {
        diag = S(2) * h(0);
        sup = h(0);
        rhs = S(6) * (slope(0) - v_start_);
      } else if (i == n - 1) {
        sub = h(n - 2);
        diag = S(2) * h(n - 2);
        rhs = S(6) * (v_end_ - slope(n - 2));
      } else {
        sub = h(i - 1);
        diag = S(2) * (h(i - 1) + h(i));
        sup = h(i);
        rhs = S(6) * (slope(i) - slope(i - 1));
      }
      if (i > 0) {
        diag -= sub * c_prime[idx(i - 1)];
        rhs -= sub * d_prime[idx(i - 1)];
      }
      c_prime[idx(i)] = sup / diag;
      d_prime[idx(i)] = rhs / diag;
    }
    m[idx(n - 1)] = d_prime[idx(n - 1)];
    for (int i = n - 2; i >= 0; --i) m[idx(i)] = d_prime[idx(i)] - c_prime[idx(i)] * m[idx(i + 1)];

    for (int i = 0; i < n - 1; ++i) {
      Segment& s = segments_[idx(i)];
      const S hi = h(i);
      s.a = point(i);
      s.b = slope(i) - hi * (S(2) * m[idx(i)] + m[idx(i + 1)]) / S(6);
      s.c = m[idx(i)] / S(2);
      s.d = (m[idx(i + 1)] - m[idx(i)]) / (S(6) * hi);
    }

    // Heading table: kSplineHeadingCellsPerSegment cells per segment, walked densely.
    table_.clear();
    for (int i = 0; i < n - 1; ++i) {
      const Segment& s = segments_[idx(i)];
      const S t0 = t_[idx(i)];
      const auto eval = [&s, t0](S t) { return s.derivatives(t - t0); };
      const S theta_start = i == 0 ? math::atan2(s.b(1), s.b(0)) : table_.last();
      const HeadingWalkResult<S> r =
          walk_heading<S>(eval, t0, h(i) / static_cast<S>(kSplineHeadingCellsPerSegment), kSplineHeadingCellsPerSegment,
                          theta_start, i == 0, [this](S theta) { table_.push(theta); });
      if (r.status != HeadingWalkStatus::kOk) {
        failure_time_s_ = r.t_s;
        ConfigError failure{"waypoints", "such that the spline's derivatives stay finite to the next waypoint"};
        if (r.status == HeadingWalkStatus::kTooSlow) {
          failure.allowed =
              "such that the reference speed stays >= 1e-3 m/s from this waypoint to the next (the heading is "
              "undefined at rest; check repeated positions and end velocities)";
        } else if (r.status == HeadingWalkStatus::kTurnsTooFast) {
          failure.allowed = "such that the heading turns <= pi/2 per 1/16 of the segment to the next waypoint";
        }
        failure.index = i;
        return failure;
      }
    }
    n_ = n;
    return {};
  }

  int waypoint_count() const { return n_; }
  /// Time [s] of the dense sample that failed the last init(), NaN otherwise.
  S failure_time_s() const { return failure_time_s_; }
  /// Velocities used at the ends (given or chord) [m/s].
  const math::Vec2<S>& start_velocity_mps() const { return v_start_; }
  const math::Vec2<S>& end_velocity_mps() const { return v_end_; }

  ReferenceSample<S> sample(S t_s) const override {
    ReferenceSample<S> r;
    r.p.setZero();
    r.dp.setZero();
    r.ddp.setZero();
    r.dddz.setZero();
    if (n_ < 2) return r;
    if (outside(t_s)) {
      // Constant-velocity continuation along the end tangent (t < t_0, t > t_{n-1}, or NaN -> start).
      const bool after = t_s > t_[idx(n_ - 1)];
      const math::Vec2<S> z = continued(t_s, after);
      const math::Vec2<S>& v = after ? v_end_ : v_start_;
      r.p << z(0), z(1), after ? table_.last() : table_.at(0);
      r.dp << v(0), v(1), S(0);
      return r;
    }
    const int lo = segment_at(t_s);
    const Segment& s = segments_[idx(lo)];
    const S u = t_s - t_[idx(lo)];
    const PathDerivatives<S> d = s.derivatives(u);
    const TangentHeading<S> th = tangent_heading(d);
    const math::Vec2<S> z = s.position(u);
    r.p << z(0), z(1), table_.unwrap(heading_cell(lo, u), th.theta_raw_rad);
    r.dp << d.dz(0), d.dz(1), th.dtheta_radps;
    r.ddp << d.ddz(0), d.ddz(1), th.ddtheta_radps2;
    r.dddz = d.dddz;
    return r;
  }

  /// sample(t_s).p to the bit: the position and the velocity's atan2, unwrapped as sample() does, without the
  /// higher derivatives and the turn rates.
  Eigen::Matrix<S, 3, 1> pose(S t_s) const override {
    if (n_ < 2) return Eigen::Matrix<S, 3, 1>::Zero();
    if (outside(t_s)) {
      const bool after = t_s > t_[idx(n_ - 1)];
      const math::Vec2<S> z = continued(t_s, after);
      return {z(0), z(1), after ? table_.last() : table_.at(0)};
    }
    const int lo = segment_at(t_s);
    const Segment& s = segments_[idx(lo)];
    const S u = t_s - t_[idx(lo)];
    const math::Vec2<S> z = s.position(u);
    const math::Vec2<S> dz = s.velocity(u);
    return {z(0), z(1), table_.unwrap(heading_cell(lo, u), math::atan2(dz(1), dz(0)))};
  }

 private:
  /// z(u) = a + b u + c u^2 + d u^3 on [t_i, t_{i+1}], u = t - t_i.
  struct Segment {
    math::Vec2<S> a, b, c, d;
    math::Vec2<S> position(S u) const { return a + u * (b + u * (c + u * d)); }
    math::Vec2<S> velocity(S u) const { return b + u * (S(2) * c + S(3) * u * d); }
    PathDerivatives<S> derivatives(S u) const {
      PathDerivatives<S> r;
      r.dz = velocity(u);
      r.ddz = S(2) * c + S(6) * u * d;
      r.dddz = S(6) * d;
      return r;
    }
  };

  static constexpr std::size_t idx(int i) { return static_cast<std::size_t>(i); }

  /// Before t_0, after t_{n-1} or NaN: the constant-velocity continuation.
  bool outside(S t_s) const { return !(t_s >= t_[0]) || t_s > t_[idx(n_ - 1)]; }
  /// The continuation's position, from the last waypoint (after) or the first.
  math::Vec2<S> continued(S t_s, bool after) const {
    return after ? math::Vec2<S>(z_end_ + v_end_ * (t_s - t_[idx(n_ - 1)]))
                 : math::Vec2<S>(z_start_ + v_start_ * (t_s - t_[0]));
  }
  /// Segment i with t_i <= t_s (binary search over the knots; t_s within [t_0, t_{n-1}]).
  int segment_at(S t_s) const {
    int lo = 0, hi = n_ - 1;
    while (hi - lo > 1) {
      const int mid = (lo + hi) / 2;
      if (t_s >= t_[idx(mid)]) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    return lo;
  }
  /// The heading table's entry nearest to u into segment lo.
  int heading_cell(int lo, S u) const {
    const S cell = (t_[idx(lo + 1)] - t_[idx(lo)]) / static_cast<S>(kSplineHeadingCellsPerSegment);
    return lo * kSplineHeadingCellsPerSegment + nearest_cell_boundary(u / cell, kSplineHeadingCellsPerSegment);
  }

  int n_ = 0;
  std::array<S, kMaxWaypoints> t_{};
  std::array<Segment, kMaxSegments> segments_{};
  HeadingTable<S, kMaxSegments * kSplineHeadingCellsPerSegment + 1> table_{};
  math::Vec2<S> z_start_ = math::Vec2<S>::Zero();
  math::Vec2<S> v_start_ = math::Vec2<S>::Zero();
  math::Vec2<S> z_end_ = math::Vec2<S>::Zero();
  math::Vec2<S> v_end_ = math::Vec2<S>::Zero();
  S failure_time_s_ = math::quiet_nan<S>();
};

}  // namespace skid::trajectory
