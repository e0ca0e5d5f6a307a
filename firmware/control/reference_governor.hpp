// Reference time governor (docs/envelope.md): the controllers follow p_r(s) where the reference time s advances at
// s_dot in [0, sdot_max] instead of 1, so that a reference the vehicle cannot follow in time is followed along its
// path, and a robot that fell behind catches up while the envelope allows (after Kiss and Szadeczky-Kardoss's
// reference time-scaling for wheeled mobile robots, and the speed nudging of the autopilots).
//
// Time-scaled reference. With ' = d/ds, the controllers receive (chain rule)
//   p       = p_r(s)
//   p_dot   = p_r'(s) s_dot
//   p_ddot  = p_r''(s) s_dot^2 + p_r'(s) s_ddot
//   z_dddot = z_r'''(s) s_dot^3 + 3 z_r''(s) s_dot s_ddot + z_r'(s) s_dddot        (DFL's feed-forward)
// s follows a jerk-limited profile: over each control period T the jerk s_dddot is constant and (s, s_dot,
// s_ddot) are integrated exactly, so these are the true derivatives of p_r(s(t)) on the period.
//
// How s_dot is chosen, each cycle: a target is the smallest of
//   - the nominal rate: 1 when s = t; while the reference time lags (s < t), up to sdot_max so that the lag is
//     caught up, approaching s = t smoothly (1 + min(lag / 1 s, sqrt(sddot_max lag)));
//   - the feed-forward cap of the envelope, tabulated along the path at start-up (init()): the rate at which the
//     reference stays within speed_fraction of the motors' top speed at the outer wheel, yaw_rate_max_radps and
//     lateral_fraction mu_hat g of lateral acceleration, passed backwards along s so that the profile can
//     decelerate to every later cap with half of sddot_max (a look-ahead);
//   - the tracking band: while the allocation limits u and the robot is behind the reference point by more than
//     error_band_m along the path's tangent, the target falls linearly to 0 over error_span_m more (time scaling
//     moves the reference along the path: it helps the along-track error only, so the cross-track error does not
//     slow s; without saturation the controller closes the gap itself);
//   - the saturation cap: while the allocation could not give the force along the direction of travel (F1_high
//     moving forwards, F1_low backwards) and the yaw moment was not limited, the cap drops below s_dot at
//     saturation_rate_per_s; otherwise it recovers at that rate. A yaw-moment limit holds s_dot (no catch-up, no
//     increase) but does not lower it: slowing down does not give a skid-steering vehicle more yaw moment;
// and s_dot tracks the target with |s_ddot| <= sddot_max and |s_dddot| <= sdddot_max.
//
// Disabled (paper mode, or governor.enabled: false), s = t and the reference is p_r(t) itself.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "config/param_table.hpp"
#include "control/actuation.hpp"
#include "math/rotation.hpp"
#include "math/scalar_math.hpp"
#include "model/motor_envelope.hpp"
#include "model/vehicle_params.hpp"
#include "trajectory/reference_sample.hpp"

namespace skid::control {

template <class S>
struct GovernorConfig {
  bool enabled = true;                ///< firmware mode; paper mode never time-scales
  S sdot_max = S(1.5);                ///< largest s_dot, > 1 to catch up a lag
  S sddot_max_per_s = S(0.5);         ///< |s_ddot| bound [1/s]
  S sdddot_max_per_s2 = S(2);         ///< |s_dddot| bound [1/s^2]
  S error_band_m = S(0.5);            ///< along-track lag of the robot tolerated without slowing s [m]
  S error_span_m = S(1.0);            ///< s_dot target falls to 0 over this much more lag [m]
  S speed_fraction = S(0.7);          ///< of the motors' top speed at the outer wheel's rim
  S yaw_rate_max_radps = S(1.5);      ///< largest reference yaw rate
  S lateral_fraction = S(0.5);        ///< largest lateral acceleration, of mu_hat g
  S saturation_rate_per_s = S(0.5);   ///< how fast the saturation cap falls / recovers [1/s]

  static constexpr const config::ParamTable& params();
  config::ConfigError check() const;

  template <class T>
  GovernorConfig<T> cast() const {
    return {enabled,          T(sdot_max),       T(sddot_max_per_s),   T(sdddot_max_per_s2),
            T(error_band_m),  T(error_span_m),   T(speed_fraction),    T(yaw_rate_max_radps),
            T(lateral_fraction), T(saturation_rate_per_s)};
  }
};

template <class S>
// Lower bounds keep the governor's look-ahead finite (its braking distance divides by the s_ddot and s_dddot
// bounds; at 5e-324 it overflowed to inf and NaN); 1e-2 is slower than any useful ramp of the reference time.
inline constexpr config::Param kGovernorParams[] = {
    config::boolean<&GovernorConfig<S>::enabled>(
        "enabled", "time-scale the reference in firmware mode (paper mode never does)"),
    config::number<&GovernorConfig<S>::sdot_max>("sdot_max", "", "[1, 10]",
                                                 "largest rate of the reference time: > 1 catches up a lag"),
    config::number<&GovernorConfig<S>::sddot_max_per_s>("sddot_max_per_s", "1/s", "[1e-2, 100]",
                                                        "bound on |s_ddot|"),
    config::number<&GovernorConfig<S>::sdddot_max_per_s2>("sdddot_max_per_s2", "1/s^2", "[1e-2, 1000]",
                                                          "bound on |s_dddot| (the jerk of s)"),
    config::number<&GovernorConfig<S>::error_band_m>("error_band_m", "m", "[0, 100]",
                                                     "along-track lag of the robot tolerated without slowing s"),
    config::number<&GovernorConfig<S>::error_span_m>("error_span_m", "m", "[1e-3, 100]",
                                                     "s_dot falls to 0 over this much more along-track lag"),
    config::number<&GovernorConfig<S>::speed_fraction>(
        "speed_fraction", "", "[0.01, 1]", "feed-forward cap: outer wheel's reference speed <= this x the top speed"),
    config::number<&GovernorConfig<S>::yaw_rate_max_radps>("yaw_rate_max_radps", "rad/s", "[1e-2, 100]",
                                                           "feed-forward cap on the reference yaw rate"),
    config::number<&GovernorConfig<S>::lateral_fraction>(
        "lateral_fraction", "", "[0.01, 1]", "feed-forward cap: lateral acceleration <= this x mu_hat g"),
    config::number<&GovernorConfig<S>::saturation_rate_per_s>(
        "saturation_rate_per_s", "1/s", "[1e-3, 1e3]", "rate at which s_dot is lowered while F1 saturates, and recovers"),
};

template <class S>
inline constexpr config::ParamTable kGovernorTable{kGovernorParams<S>};

template <class S>
constexpr const config::ParamTable& GovernorConfig<S>::params() {
  return kGovernorTable<S>;
}

template <class S>
config::ConfigError GovernorConfig<S>::check() const {
  return config::check_params(*this);
}

/// What the feed-forward cap needs of the vehicle (from the robot configuration).
template <class S>
struct GovernorEnvelope {
  bool bounded = false;          ///< the motors limit the vehicle; false: no feed-forward cap
  S top_speed_mps = S(3);        ///< the motors' top speed at the rim, no_load_speed * r [m/s]
  S half_track_m = S(0.315);     ///< tau [m]
  S lateral_accel_mps2 = S(8.8); ///< mu_hat g [m/s^2]

  static GovernorEnvelope of(const model::VehicleParams<S>& v, const model::MotorEnvelope<S>& m, S mu_hat) {
    return {m.enabled, m.top_speed_radps() * v.wheel_radius_m, v.tau_m, mu_hat * v.gravity_mps2};
  }

  template <class T>
  GovernorEnvelope<T> cast() const {
    return {bounded, T(top_speed_mps), T(half_track_m), T(lateral_accel_mps2)};
  }
};

/// The time-scaled reference p_r(s(t)) from a sample of p_r at s (derivatives with respect to s) and s_dot,
/// s_ddot, s_dddot (the file comment's chain rule).
template <class S>
trajectory::ReferenceSample<S> time_scaled(const trajectory::ReferenceSample<S>& at_s, S sdot, S sddot, S sdddot) {
  trajectory::ReferenceSample<S> r;
  r.p = at_s.p;
  r.dp = at_s.dp * sdot;
  r.ddp = at_s.ddp * (sdot * sdot) + at_s.dp * sddot;
  r.dddz = at_s.dddz * (sdot * sdot * sdot) + at_s.ddp.template head<2>() * (S(3) * sdot * sddot) +
           at_s.dp.template head<2>() * sdddot;
  return r;
}

/// The largest s_dot at which the reference, sampled at s, stays within the envelope's feed-forward limits;
/// sdot_max where nothing limits it. Its dp, ddp are the derivatives with respect to s.
template <class S>
S feed_forward_cap(const GovernorConfig<S>& c, const GovernorEnvelope<S>& env,
                   const trajectory::ReferenceSample<S>& at_s) {
  S cap = c.sdot_max;
  if (!env.bounded) return cap;
  const S vx = at_s.dp[0], vy = at_s.dp[1], w = math::abs(at_s.dp[2]);
  const S speed = math::sqrt(vx * vx + vy * vy);
  const S wheel = speed + env.half_track_m * w;  // the outer wheel's speed at s_dot = 1
  const S v_allowed = c.speed_fraction * env.top_speed_mps;
  if (wheel * cap > v_allowed) cap = v_allowed / wheel;
  if (w * cap > c.yaw_rate_max_radps) cap = c.yaw_rate_max_radps / w;
  if (speed > S(1e-6)) {
    // Normal acceleration of z: |z' x z''| / |z'| at s_dot = 1, scaling with s_dot^2.
    const S a_n = math::abs(vx * at_s.ddp[1] - vy * at_s.ddp[0]) / speed;
    const S a_allowed = c.lateral_fraction * env.lateral_accel_mps2;
    if (a_n * cap * cap > a_allowed) cap = math::sqrt(a_allowed / a_n);
  }
  return cap;
}

/// The governor's state after a cycle, for logs and tests.
template <class S>
struct GovernorState {
  S s = S(0);       ///< reference time [s]
  S sdot = S(1);    ///< its rate [-]
  S sddot = S(0);   ///< [1/s]
  S sdddot = S(0);  ///< the jerk applied over the period that follows [1/s^2]
  S target = S(1);  ///< the s_dot target of the cycle
  S cap = S(1);     ///< the feed-forward cap at s
  S along_track_m = S(0);  ///< the robot's lag behind the reference point along the tangent [m]
};

/// Cells of the feed-forward table over [0, horizon].
inline constexpr int kGovernorCells = 1024;

template <class S>
class ReferenceGovernor {
 public:
  /// Start-up (no heap; samples the trajectory (kGovernorCells + 1) * 4 times): the configuration, the envelope,
  /// the span [0, horizon_s] of reference time the run can reach (its duration) and the control period T.
  void init(const GovernorConfig<S>& config, const GovernorEnvelope<S>& envelope,
            const trajectory::Trajectory<S>& trajectory, S horizon_s, S period_s) {
    config_ = config;
    envelope_ = envelope;
    trajectory_ = &trajectory;
    period_s_ = period_s;
    cell_s_ = horizon_s / S(kGovernorCells);
    if (!(cell_s_ > S(0))) cell_s_ = S(1);
    // Caps at 4 points per cell, the smallest kept at the cell's start; then the backward pass
    // v_i <= sqrt(v_{i+1}^2 + 2 a ds) with a = sddot_max / 2 (d(s_dot^2)/ds = 2 s_ddot).
    for (int i = 0; i <= kGovernorCells; ++i) {
      S cap = config_.sdot_max;
      for (int j = 0; j < 4; ++j) {
        const S s = cell_s_ * (S(i) + S(j) / S(4));
        const S c = feed_forward_cap(config_, envelope_, trajectory.sample(s));
        if (c < cap) cap = c;
      }
      cap_[static_cast<std::size_t>(i)] = cap;
    }
    const S two_a_ds = config_.sddot_max_per_s * cell_s_;
    for (int i = kGovernorCells - 1; i >= 0; --i) {
      const S next = cap_[static_cast<std::size_t>(i + 1)];
      const S reachable = math::sqrt(next * next + two_a_ds);
      if (reachable < cap_[static_cast<std::size_t>(i)]) cap_[static_cast<std::size_t>(i)] = reachable;
    }
    reset();
  }

  /// A run starts: s = 0 at the cap's rate if that is below 1.
  void reset() {
    state_ = GovernorState<S>{};
    const S c0 = cap_at(S(0));
    state_.sdot = c0 < S(1) ? c0 : S(1);
    state_.cap = c0;
    saturation_cap_ = config_.sdot_max;
  }

  bool enabled() const { return config_.enabled && trajectory_ != nullptr; }
  const GovernorConfig<S>& config() const { return config_; }
  const GovernorState<S>& state() const { return state_; }

  /// The feed-forward cap at reference time s (linear between the table's cells).
  S cap_at(S s) const {
    if (!(s > S(0))) return cap_[0];
    const S cells = s / cell_s_;
    if (!(cells < S(kGovernorCells))) return cap_[static_cast<std::size_t>(kGovernorCells)];
    const int i = static_cast<int>(math::floor(cells));
    const S f = cells - S(i);
    return cap_[static_cast<std::size_t>(i)] * (S(1) - f) + cap_[static_cast<std::size_t>(i + 1)] * f;
  }

  /// One control cycle at time t_s: the reference for the controller at s (time-scaled), given the robot's point
  /// z and the previous cycle's allocation limits; then (s, s_dot, s_ddot) advance over one period. Disabled:
  /// p_r(t_s).
  trajectory::ReferenceSample<S> update(S t_s, const math::Vec2<S>& z_m, const LimitFlags& limits) {
    if (!enabled()) {
      state_.s = t_s;
      return trajectory_ != nullptr ? trajectory_->sample(t_s) : trajectory::ReferenceSample<S>{};
    }
    const GovernorConfig<S>& c = config_;
    const trajectory::ReferenceSample<S> at_s = trajectory_->sample(state_.s);

    // Along-track lag of the robot: the tangent of z_r at s, (p_r(s) - z) projected on it.
    const S tx = at_s.dp[0], ty = at_s.dp[1];
    const S speed = math::sqrt(tx * tx + ty * ty);
    S along = S(0);
    if (speed > S(1e-9)) along = (tx * (at_s.p[0] - z_m[0]) + ty * (at_s.p[1] - z_m[1])) / speed;

    // Saturation cap: lowered while F1 is cut along the direction of travel (and F2 is not), else recovering.
    const S heading_speed = math::cos(at_s.p[2]) * tx + math::sin(at_s.p[2]) * ty;
    const bool thrust_short = !limits.F2() && (heading_speed >= S(0) ? limits.F1_high : limits.F1_low);
    const S step = c.saturation_rate_per_s * period_s_;
    if (thrust_short) {
      const S below = state_.sdot - step;
      saturation_cap_ = (saturation_cap_ - step < below ? saturation_cap_ - step : below);
      if (saturation_cap_ < S(0)) saturation_cap_ = S(0);
    } else {
      saturation_cap_ = saturation_cap_ + step;
      if (saturation_cap_ > c.sdot_max) saturation_cap_ = c.sdot_max;
    }

    // The target: nominal (with catch-up), feed-forward cap, tracking band, saturation cap.
    const S lag = t_s - state_.s;
    S target = S(1);
    if (lag > S(0)) {
      const S linear = lag;  // 1/s
      const S root = math::sqrt(c.sddot_max_per_s * lag);
      target = S(1) + (linear < root ? linear : root);
    } else {
      target = S(1) + lag;
    }
    if (target > c.sdot_max) target = c.sdot_max;
    const S cap = cap_at(state_.s);
    if (cap < target) target = cap;
    // The band applies while the allocation limits u: a robot behind the reference with force to spare catches
    // up by its own feedback, and slowing s then only adds a lag against the reference in time.
    if (limits.any() && along > c.error_band_m) {
      const S band = S(1) - (along - c.error_band_m) / c.error_span_m;
      if (band < target) target = band;
    }
    if (saturation_cap_ < target) target = saturation_cap_;
    if (limits.F2() && target > state_.sdot) target = state_.sdot;  // hold while the yaw moment is limited
    if (target < S(0)) target = S(0);

    // s_dot follows the target: s_ddot demand proportional to the rate error, bounded, reached within the jerk
    // bound. The gain k = sdddot_max / sddot_max keeps the demand's own rate of change k |s_ddot| within the jerk
    // bound, so the approach to the target does not overshoot (time constant 1 / k).
    const S k = c.sdddot_max_per_s2 / c.sddot_max_per_s;
    S a_d = k * (target - state_.sdot);
    a_d = math::clamp(a_d, -c.sddot_max_per_s, c.sddot_max_per_s);
    S j = (a_d - state_.sddot) / period_s_;
    j = math::clamp(j, -c.sdddot_max_per_s2, c.sdddot_max_per_s2);

    state_.sdddot = j;
    state_.target = target;
    state_.cap = cap;
    state_.along_track_m = along;
    const trajectory::ReferenceSample<S> out = time_scaled(at_s, state_.sdot, state_.sddot, j);

    // Exact integration over T with constant jerk.
    const S T = period_s_;
    const S v = state_.sdot, a = state_.sddot;
    state_.s = state_.s + v * T + a * (T * T / S(2)) + j * (T * T * T / S(6));
    state_.sdot = v + a * T + j * (T * T / S(2));
    state_.sddot = a + j * T;
    if (state_.sdot < S(0)) {  // at rest: no reversal of the reference time
      state_.sdot = S(0);
      if (state_.sddot < S(0)) state_.sddot = S(0);
    }
    return out;
  }

 private:
  GovernorConfig<S> config_{};
  GovernorEnvelope<S> envelope_{};
  const trajectory::Trajectory<S>* trajectory_ = nullptr;
  S period_s_ = S(0.002);
  S cell_s_ = S(1);
  std::array<S, static_cast<std::size_t>(kGovernorCells + 1)> cap_{};
  GovernorState<S> state_{};
  S saturation_cap_ = S(1);
};

}  // namespace skid::control
