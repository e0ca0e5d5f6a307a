// The vehicle's equations of motion: kinematics (1) and dynamics (4) with the friction (5)-(7).
#pragma once

#include "math/scalar_math.hpp"
#include "model/friction.hpp"
#include "model/vehicle_params.hpp"
#include "model/vehicle_state.hpp"

namespace skid::model {

/// The parts of dx/dt that depend on the state alone: the dissipative forces (5)-(7) and the heading's cosine
/// and sine. dx/dt at one state for several inputs shares them (state_derivative below).
template <class S>
struct StateTerms {
  DissipativeForces<S> f;
  S cos_theta, sin_theta;
};

template <class S>
StateTerms<S> state_terms(const VehicleParams<S>& p, const FrictionCoefficients<S>& c, const StateVector<S>& x) {
  using math::cos;
  using math::sin;
  return {dissipative_forces(p, c, x[kVx], x[kVy], x[kOmega]), cos(x[kTheta]), sin(x[kTheta])};
}

/// dx/dt of the 6-state model for inputs u = (F1 [N], F2 [N m]) with x's state terms.
template <class S>
StateVector<S> state_derivative(const VehicleParams<S>& p, const StateTerms<S>& t, const StateVector<S>& x, S F1_n,
                                S F2_nm) {
  const S vx = x[kVx], vy = x[kVy], w = x[kOmega];
  const S ct = t.cos_theta, st = t.sin_theta;
  StateVector<S> dx;
  dx[kX] = ct * vx - st * vy;  // eq. (1)
  dx[kY] = st * vx + ct * vy;
  dx[kTheta] = w;
  dx[kVx] = vy * w + (F1_n - t.f.Rx_n) / p.mass_kg;      // eq. (4), first row
  dx[kVy] = -vx * w - t.f.Fy_n / p.mass_kg;              // eq. (4), second row
  dx[kOmega] = (F2_nm - t.f.Mr_nm) / p.inertia_kgm2;     // eq. (4), third row
  return dx;
}

/// dx/dt of the 6-state model for inputs u = (F1 [N], F2 [N m]) and friction coefficients c.
template <class S>
StateVector<S> state_derivative(const VehicleParams<S>& p, const FrictionCoefficients<S>& c, const StateVector<S>& x,
                                S F1_n, S F2_nm) {
  return state_derivative(p, state_terms(p, c, x), x, F1_n, F2_nm);
}

/// The point of interest z = (X + d0 cos(theta), Y + d0 sin(theta)) of section 2.2 and the pose p = (z, theta).
template <class S>
Eigen::Matrix<S, 3, 1> point_pose(const VehicleParams<S>& p, const StateVector<S>& x) {
  using math::cos;
  using math::sin;
  return {x[kX] + p.d0_m * cos(x[kTheta]), x[kY] + p.d0_m * sin(x[kTheta]), x[kTheta]};
}

}  // namespace skid::model
