// Allocation of the demanded generalised inputs u_d = (F1, F2) of (9) to the four wheel torques, within the
// drives' envelope at the current wheel speeds (docs/envelope.md).
//
// Geometry. (9) writes u through the per-side forces (F_L per left wheel, F_R per right wheel):
//   F1 = 2 (F_L + F_R),   F2 = 2 tau (F_R - F_L).
// Each side's force is the mean of its two wheels' forces, so with the torque bounds [lo_w, hi_w] of
// model::MotorEnvelope::bounds() at each wheel's speed the achievable side forces form a box
//   F_L in [(lo_1 + lo_4) / 2r, (hi_1 + hi_4) / 2r],   F_R in [(lo_2 + lo_3) / 2r, (hi_2 + hi_3) / 2r],
// and in the coordinates S = F_L + F_R = F1 / 2, D = F_R - F_L = F2 / (2 tau) that box is a square turned by
// 45 degrees (a parallelogram in general units). The allocation picks a point of the box:
//   - yaw priority (default): D* = clamp(D_d, D range of the box), then S* = clamp(S_d, S range at D*): the yaw
//     moment F2 first, F1 gets what is left (ArduPilot's skid-steering mix with steering first, PX4's
//     differential-drive allocation that keeps the yaw rate);
//   - thrust priority: S* first, then D* within what is left;
//   - weighted: the minimiser of w (F1 - F1d)^2 + (F2 - F2d)^2 over the box, solved exactly by the active set:
//     the exact inverse of (9) if it lies in the box, else the best of the four edges' one-dimensional minimisers
//     (each clamped to its edge, which covers the vertices).
// No iteration: a fixed number of clamps and comparisons. Within a side the torque is split equally and clipped
// to each wheel's bounds, the rest going to the other wheel of the side.
//
// Limit flags, per direction, in the manner of ArduPilot's AP_MotorsUGV limit flags (throttle_upper/lower,
// steer_left/right): F1_high = F1 could not be raised to the demand, F1_low = not lowered, F2_left = the positive
// (counter-clockwise) yaw moment could not be raised, F2_right = the negative one.
#pragma once

#include <cstdint>

#include "config/param_table.hpp"
#include "control/actuation.hpp"
#include "math/rotation.hpp"
#include "math/scalar_math.hpp"
#include "model/input_map.hpp"
#include "model/motor_envelope.hpp"
#include "model/vehicle_params.hpp"

namespace skid::control {

enum class AllocationPriority : std::uint8_t { kYaw = 0, kThrust = 1, kWeighted = 2 };

inline constexpr const char* kAllocationPriorityNames[] = {"yaw", "thrust", "weighted"};

template <class S>
struct AllocationConfig {
  AllocationPriority priority = AllocationPriority::kYaw;
  S thrust_weight_m2 = S(0.1);  ///< w of the weighted mode [m^2]: 1 N of F1 weighs like sqrt(w) N m of F2
  S max_yaw_rate_radps = S(3.5);  ///< the yaw-rate guard's limit (limit_yaw_rate) [rad/s]

  /// The file keys (allocation.*), units and ranges.
  static constexpr const config::ParamTable& params();
  config::ConfigError check() const { return config::check_params(*this); }

  template <class T>
  AllocationConfig<T> cast() const { return {priority, T(thrust_weight_m2), T(max_yaw_rate_radps)}; }
};

template <class S>
inline constexpr config::Param kAllocationParams[] = {
    config::choice<&AllocationConfig<S>::priority>(
        "priority", kAllocationPriorityNames,
        "which input is kept when both cannot be met: the yaw moment F2 (yaw), F1 (thrust), or a weighted fit"),
    config::number<&AllocationConfig<S>::thrust_weight_m2>(
        "thrust_weight_m2", "m^2", "[1e-6, 1e6]", "w of the weighted fit w (F1 - F1d)^2 + (F2 - F2d)^2 (priority: weighted)"),
    config::number<&AllocationConfig<S>::max_yaw_rate_radps>(
        "max_yaw_rate_radps", "rad/s", "[0.1, 100]",
        "yaw-rate guard: above it no yaw moment that would turn the robot faster (it brakes the excess)"),
};

template <class S>
inline constexpr config::ParamTable kAllocationTable{kAllocationParams<S>};

template <class S>
constexpr const config::ParamTable& AllocationConfig<S>::params() {
  return kAllocationTable<S>;
}

/// Torque bounds of the four wheels [N m], wheel order of eq. (3).
template <class S>
struct WheelBounds {
  S lo_nm[4];
  S hi_nm[4];
};

/// The bounds of each wheel at its speed: the envelope's (model::MotorEnvelope::bounds) within +-cap_nm[w] (the
/// drive's 0x6072 limit); without an enabled envelope +-cap_nm[w] only.
template <class S>
WheelBounds<S> wheel_bounds(const model::MotorEnvelope<S>& m, const S (&speed_radps)[4], const S (&cap_nm)[4]) {
  WheelBounds<S> b;
  for (int w = 0; w < 4; ++w) {
    S lo = -cap_nm[w], hi = cap_nm[w];
    if (m.enabled) {
      const typename model::MotorEnvelope<S>::Bounds e = m.bounds(speed_radps[w]);
      if (e.lo_nm > lo) lo = e.lo_nm;
      if (e.hi_nm < hi) hi = e.hi_nm;
    }
    b.lo_nm[w] = lo;
    b.hi_nm[w] = hi;
  }
  return b;
}

/// The achievable per-side forces [N]: F_L in [left_lo, left_hi], F_R in [right_lo, right_hi].
template <class S>
struct SideForceBox {
  S left_lo, left_hi, right_lo, right_hi;
};

template <class S>
SideForceBox<S> side_force_box(const model::VehicleParams<S>& p, const WheelBounds<S>& b) {
  const S k = S(1) / (S(2) * p.wheel_radius_m);
  return {(b.lo_nm[0] + b.lo_nm[3]) * k, (b.hi_nm[0] + b.hi_nm[3]) * k, (b.lo_nm[1] + b.lo_nm[2]) * k,
          (b.hi_nm[1] + b.hi_nm[2]) * k};
}

template <class S>
struct Allocation {
  math::Vec2<S> u_demanded = math::Vec2<S>::Zero();  ///< (F1 [N], F2 [N m]) asked for
  math::Vec2<S> u = math::Vec2<S>::Zero();           ///< (F1, F2) of the torques below, eq. (9)
  model::SideForces<S> side{S(0), S(0)};              ///< F_L, F_R [N]
  model::WheelTorques<S> torque{{S(0), S(0), S(0), S(0)}};  ///< [N m], within the bounds
  LimitFlags limits;
};

namespace detail {

/// Splits a side's total torque 2 r F between its two wheels: equal halves, each clipped to its wheel's bounds,
/// the remainder to the other wheel (the total lies within the sum of the bounds).
template <class S>
void split_side(S total_nm, S lo_a, S hi_a, S lo_b, S hi_b, S& ta, S& tb) {
  const S half = total_nm / S(2);
  ta = math::clamp(half, lo_a, hi_a);
  tb = math::clamp(total_nm - ta, lo_b, hi_b);
  ta = math::clamp(total_nm - tb, lo_a, hi_a);
}

/// Weighted cost difference J(a) - J(b) of two achieved inputs against the demand d, in units of 2^-10 N so that
/// fixed point does not overflow for any representable demand: w (a1-b1)(a1+b1-2d1) + (a2-b2)(a2+b2-2d2).
template <class S>
S weighted_cost_difference(const math::Vec2<S>& a, const math::Vec2<S>& b, const math::Vec2<S>& d, S w) {
  const S k = S(1) / S(1024);
  const S a1 = a[0] * k, a2 = a[1] * k, b1 = b[0] * k, b2 = b[1] * k, d1 = d[0] * k, d2 = d[1] * k;
  return w * (a1 - b1) * (a1 + b1 - S(2) * d1) + (a2 - b2) * (a2 + b2 - S(2) * d2);
}

}  // namespace detail

/// Side forces -> (F1, F2) of (9) (with the sign of F2 of model/input_map.hpp).
template <class S>
math::Vec2<S> inputs_of(const model::VehicleParams<S>& p, S left_n, S right_n) {
  math::Vec2<S> u;
  model::side_forces_to_inputs(p, model::SideForces<S>{left_n, right_n}, u[0], u[1]);
  return u;
}

/// The yaw-rate guard: F2d as the allocation may take it at the measured yaw rate omega, and the direction it
/// cut. Within |omega| <= limit the demand passes unchanged. Above it no yaw moment that turns the robot faster
/// is given: F2 is at most the moment that brings the excess back within one period, -J (omega - limit) / T
/// (with the yaw dynamics J omega_dot = F2 - M_r of (4), the resisting moment M_r only helps), and the cut
/// direction is flagged like a saturation, so that the controllers' anti-windup and the governor see it. The
/// laws assume any yaw rate is fine; a controller asking for moment at low speed (DFL's 1 / vx near its floor)
/// would otherwise spin the robot up with all the moment the drives have. Mirrored for omega < -limit.
template <class S>
struct YawGuard {
  S F2_nm;
  LimitFlags limits;
};

template <class S>
YawGuard<S> limit_yaw_rate(const model::VehicleParams<S>& p, S F2d_nm, S omega_radps, S period_s,
                           const AllocationConfig<S>& config) {
  YawGuard<S> g{F2d_nm, LimitFlags{}};
  const S limit = config.max_yaw_rate_radps;
  if (omega_radps > limit) {
    const S cap = -p.inertia_kgm2 * (omega_radps - limit) / period_s;
    if (F2d_nm > cap) {
      g.F2_nm = cap;
      g.limits.F2_left = true;
    }
  } else if (omega_radps < -limit) {
    const S cap = p.inertia_kgm2 * (-limit - omega_radps) / period_s;
    if (F2d_nm < cap) {
      g.F2_nm = cap;
      g.limits.F2_right = true;
    }
  }
  return g;
}

/// The allocation of (F1d, F2d) within the bounds (see the file comment).
template <class S>
Allocation<S> allocate(const model::VehicleParams<S>& p, const WheelBounds<S>& bounds, S F1d_n, S F2d_nm,
                       const AllocationConfig<S>& config) {
  Allocation<S> a;
  a.u_demanded << F1d_n, F2d_nm;
  const SideForceBox<S> box = side_force_box(p, bounds);
  const S two_tau = S(2) * p.tau_m;
  S left = S(0), right = S(0);

  if (config.priority == AllocationPriority::kWeighted) {
    const model::SideForces<S> exact = model::inputs_to_side_forces(p, F1d_n, F2d_nm);  // inverse of (9)
    const bool inside = exact.left_n >= box.left_lo && exact.left_n <= box.left_hi && exact.right_n >= box.right_lo &&
                        exact.right_n <= box.right_hi;
    if (inside) {
      left = exact.left_n;
      right = exact.right_n;
    } else {
      // Minimisers along the four edges of the box (closed form of d/dF = 0, clamped to the edge).
      const S w = config.thrust_weight_m2;
      const S tau = p.tau_m;
      const S den = S(2) * (w + tau * tau);
      S cand_left[4], cand_right[4];
      const S fixed_left[2] = {box.left_lo, box.left_hi};
      for (int i = 0; i < 2; ++i) {  // F_L fixed: J(F_R) = w (2 c + 2 F_R - F1d)^2 + (2 tau (F_R - c) - F2d)^2
        const S c = fixed_left[i];
        cand_left[i] = c;
        cand_right[i] = math::clamp((w * (F1d_n - S(2) * c) + tau * F2d_nm + S(2) * tau * tau * c) / den,
                                    box.right_lo, box.right_hi);
      }
      const S fixed_right[2] = {box.right_lo, box.right_hi};
      for (int i = 0; i < 2; ++i) {  // F_R fixed: J(F_L) = w (2 F_L + 2 c - F1d)^2 + (2 tau (c - F_L) - F2d)^2
        const S c = fixed_right[i];
        cand_right[2 + i] = c;
        cand_left[2 + i] = math::clamp((w * (F1d_n - S(2) * c) - tau * F2d_nm + S(2) * tau * tau * c) / den,
                                       box.left_lo, box.left_hi);
      }
      int best = 0;
      math::Vec2<S> best_u = inputs_of(p, cand_left[0], cand_right[0]);
      for (int i = 1; i < 4; ++i) {
        const math::Vec2<S> ui = inputs_of(p, cand_left[i], cand_right[i]);
        if (detail::weighted_cost_difference(ui, best_u, a.u_demanded, w) < S(0)) {
          best = i;
          best_u = ui;
        }
      }
      left = cand_left[best];
      right = cand_right[best];
    }
  } else {
    const S S_d = F1d_n / S(2);    // F_L + F_R
    const S D_d = F2d_nm / two_tau;  // F_R - F_L
    S S_a = S(0), D_a = S(0);
    if (config.priority == AllocationPriority::kYaw) {
      const S D_lo = box.right_lo - box.left_hi, D_hi = box.right_hi - box.left_lo;
      D_a = math::clamp(D_d, D_lo, D_hi);
      a.limits.F2_left = D_d > D_hi;
      a.limits.F2_right = D_d < D_lo;
      // At D*: F_L in [max(L_lo, R_lo - D*), min(L_hi, R_hi - D*)], S = 2 F_L + D*.
      const S l_lo = box.left_lo > box.right_lo - D_a ? box.left_lo : box.right_lo - D_a;
      const S l_hi = box.left_hi < box.right_hi - D_a ? box.left_hi : box.right_hi - D_a;
      const S S_lo = S(2) * l_lo + D_a, S_hi = S(2) * l_hi + D_a;
      S_a = math::clamp(S_d, S_lo, S_hi);
      a.limits.F1_high = S_d > S_hi;
      a.limits.F1_low = S_d < S_lo;
    } else {
      const S S_lo = box.left_lo + box.right_lo, S_hi = box.left_hi + box.right_hi;
      S_a = math::clamp(S_d, S_lo, S_hi);
      a.limits.F1_high = S_d > S_hi;
      a.limits.F1_low = S_d < S_lo;
      // At S*: F_L in [max(L_lo, S* - R_hi), min(L_hi, S* - R_lo)], D = S* - 2 F_L.
      const S l_lo = box.left_lo > S_a - box.right_hi ? box.left_lo : S_a - box.right_hi;
      const S l_hi = box.left_hi < S_a - box.right_lo ? box.left_hi : S_a - box.right_lo;
      const S D_lo = S_a - S(2) * l_hi, D_hi = S_a - S(2) * l_lo;
      D_a = math::clamp(D_d, D_lo, D_hi);
      a.limits.F2_left = D_d > D_hi;
      a.limits.F2_right = D_d < D_lo;
    }
    left = (S_a - D_a) / S(2);
    right = (S_a + D_a) / S(2);
  }
  // Rounding may leave a side a few ulps outside its interval.
  left = math::clamp(left, box.left_lo, box.left_hi);
  right = math::clamp(right, box.right_lo, box.right_hi);
  a.side = {left, right};
  a.u = inputs_of(p, left, right);

  if (config.priority == AllocationPriority::kWeighted) {
    const S tol1 = S(1e-6) * (S(1) + math::abs(F1d_n)), tol2 = S(1e-6) * (S(1) + math::abs(F2d_nm));
    a.limits.F1_high = F1d_n - a.u[0] > tol1;
    a.limits.F1_low = a.u[0] - F1d_n > tol1;
    a.limits.F2_left = F2d_nm - a.u[1] > tol2;
    a.limits.F2_right = a.u[1] - F2d_nm > tol2;
  }

  const S r = p.wheel_radius_m;
  detail::split_side(S(2) * r * left, bounds.lo_nm[0], bounds.hi_nm[0], bounds.lo_nm[3], bounds.hi_nm[3],
                     a.torque.nm[0], a.torque.nm[3]);
  detail::split_side(S(2) * r * right, bounds.lo_nm[1], bounds.hi_nm[1], bounds.lo_nm[2], bounds.hi_nm[2],
                     a.torque.nm[1], a.torque.nm[2]);
  return a;
}

}  // namespace skid::control
