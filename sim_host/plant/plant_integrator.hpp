// How firmware mode integrates the plant over one control period (the scenario's plant.integrator):
//   - rk4:    classical Runge-Kutta with the fixed substep timing.substep_s, the motor envelope evaluated at the
//             start of each substep and held through it (paper mode always integrates this way);
//   - dopri5: the embedded Dormand-Prince 5(4) pair with error control (Boost.Odeint's controlled
//             runge_kutta_dopri5), stepping exactly to the period's end; the envelope is evaluated at every stage
//             from that stage's wheel speeds, so the right-hand side is continuous within a period.
// The tolerance is per state component, in the component's unit (docs/plant-integration.md).
#pragma once

#include <array>
#include <cstdint>

namespace skid::sim {

enum class PlantIntegrator { kRk4 = 0, kDopri5 = 1 };

inline constexpr const char* kPlantIntegratorNames[] = {"rk4", "dopri5"};

/// A step of dopri5 is accepted when, for every state component i,
///   |local error estimate_i| <= abs_tol[i] + rel_tol |x_i|   (x at the step's start).
struct AdaptiveTolerance {
  double rel_tol = 1e-8;
  /// X [m], Y [m], theta [rad], vx [m/s], vy [m/s], omega [rad/s]
  std::array<double, 6> abs_tol{1e-9, 1e-9, 1e-9, 1e-7, 1e-7, 1e-7};
};

/// Counters of the adaptive integrator (all zero with rk4).
struct AdaptiveStats {
  std::uint64_t periods = 0;    ///< spans integrated (control periods)
  std::uint64_t accepted = 0;   ///< accepted steps
  std::uint64_t rejected = 0;   ///< rejected (repeated) steps
  std::uint64_t forced = 0;     ///< steps accepted at the smallest step size although the error was too large
  std::uint64_t rhs_evals = 0;  ///< right-hand side evaluations
};

}  // namespace skid::sim
