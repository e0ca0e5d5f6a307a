// What the adaptive laws share: the friction forces (5)-(7) split by coefficient, and the projection that keeps an
// adapted coefficient in its box. The substitute law (backstepping_controller.hpp) and the IOL's optional
// adaptation (iol_controller.hpp) estimate (f_r, mu) with them.
#pragma once

#include "model/friction.hpp"
#include "model/vehicle_params.hpp"

namespace skid::control {

/// Per-coefficient friction regressors of (5)-(7) at one slip state:
/// R_x = fr phi_x, F_y = mu phi_y, M_r = mu phi_Mmu + fr phi_Mf.
template <class S>
struct FrictionRegressorSplit {
  S phi_x, phi_y, phi_Mmu, phi_Mf;
};

template <class S>
FrictionRegressorSplit<S> split_friction_regressors(const model::VehicleParams<S>& vp,
                                                    const model::FrictionRegressors<S>& t) {
  // (5)-(7) are linear in (mu, fr): evaluate them at unit coefficients.
  const model::DissipativeForces<S> f_mu = model::dissipative_forces(vp, t, S(1), S(0));
  const model::DissipativeForces<S> f_fr = model::dissipative_forces(vp, t, S(0), S(1));
  return {f_fr.Rx_n, f_mu.Fy_n, f_mu.Mr_nm, f_fr.Mr_nm};
}

/// Continuous-time projection onto [lo, hi]: on (or beyond) a face of the box the component of the rate that
/// points outwards is removed.
template <class S>
S project_rate(S value, S rate, S lo, S hi) {
  if ((value >= hi && rate > S(0)) || (value <= lo && rate < S(0))) return S(0);
  return rate;
}

}  // namespace skid::control
