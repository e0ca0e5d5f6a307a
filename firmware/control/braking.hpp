// The braking demand of a controlled stop: the generalised inputs u = (F1, F2) of (9) that bring the robot to
// standstill within a longitudinal and a yaw deceleration limit (docs/faults.md, "Controlled stop").
//
//   F1 = -m clamp(vx / T, -a_max, a_max),   F2 = -J clamp(omega / T, -alpha_max, alpha_max)
//
// from the measured body velocity vx and yaw rate omega of each cycle: the deceleration that would stop the
// motion within one period, at most the limit. Far from standstill this is the limit itself (a constant
// deceleration, the ramp v0 - a_max t); within a_max T of standstill it is the last step. The limit bounds
// the deceleration the drives command: the terrain's own resistance (R_x, M_r of (5), (7)) comes on top and
// only shortens the stop. The demand goes through the envelope-aware allocation (control/wheel_allocation.hpp)
// like any u, so the drives' bounds at their current wheel speeds hold as well.
//
// Standstill: |vx| below standstill_mps and |omega| below standstill_radps.
#pragma once

#include "math/rotation.hpp"
#include "math/scalar_math.hpp"
#include "model/vehicle_params.hpp"

namespace skid::control {

template <class S>
struct BrakingLimits {
  S decel_mps2 = S(1.0);           ///< a_max, the longitudinal deceleration limit [m/s^2]
  S yaw_decel_radps2 = S(2.0);     ///< alpha_max, the yaw deceleration limit [rad/s^2]
  S standstill_mps = S(0.02);      ///< |vx| below: stopped [m/s]
  S standstill_radps = S(0.05);    ///< |omega| below: stopped [rad/s]
};

template <class S>
bool at_standstill(const BrakingLimits<S>& l, S vx_mps, S omega_radps) {
  return math::abs(vx_mps) < l.standstill_mps && math::abs(omega_radps) < l.standstill_radps;
}

/// (F1 [N], F2 [N m]) of the braking step at the measured vx, omega (see the file comment).
template <class S>
math::Vec2<S> braking_demand(const model::VehicleParams<S>& p, const BrakingLimits<S>& l, S vx_mps, S omega_radps,
                             S period_s) {
  math::Vec2<S> u;
  u[0] = -p.mass_kg * math::clamp(vx_mps / period_s, -l.decel_mps2, l.decel_mps2);
  u[1] = -p.inertia_kgm2 * math::clamp(omega_radps / period_s, -l.yaw_decel_radps2, l.yaw_decel_radps2);
  return u;
}

}  // namespace skid::control
