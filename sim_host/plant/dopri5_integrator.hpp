// The adaptive integrator of firmware mode's plant: Boost.Odeint's runge_kutta_dopri5 (Dormand-Prince 5(4),
// first same as last) under odeint's controlled stepper, with an error norm per state component
// (plant_integrator.hpp: AdaptiveTolerance) and steps that end exactly at the end of the span, one control period.
//
// Within a span the right-hand side is continuous (the torque targets are held; the motor envelope depends on the
// wheel speeds of the state), across spans it is not (the targets change), so each span starts from the derivative
// at its first state, and the step size proposed at the end of one span carries over to the next. The remaining
// part of a span is divided into equal steps of at most the proposed size, so a span never ends on a sliver.
// A step that the controller would shrink below kMinStepS is taken at that size and counted as forced.
// The Boost headers are confined to dopri5_integrator.cpp; this object is a small value (tolerance, proposal,
// counters).
#pragma once

#include "plant/plant.hpp"
#include "plant/plant_integrator.hpp"

namespace skid::sim {

class Dopri5Integrator {
 public:
  /// dx/dt = f(x) for the state x (the span's inputs are in ctx).
  using Rhs = void (*)(void* ctx, const State& x, State& dxdt);
  /// Called after every accepted step with the time since the span's start, the step's length and the new
  /// state; false stops the integration.
  using OnStep = bool (*)(void* ctx, double t_rel_s, double h_s, const State& x);

  static constexpr double kMinStepS = 1e-9;

  explicit Dopri5Integrator(const AdaptiveTolerance& tolerance) : tol_(tolerance) {}

  /// Integrates x over [0, span_s]; the last accepted step ends at span_s exactly (t_rel_s == span_s).
  /// Returns false if on_step returned false (x then holds the state of that step).
  /// f is first called at x as given; its last call is at the state left in x (first same as last: every step
  /// ends with the derivative at its new state), so a caller can keep what depends on the state alone from that
  /// call for the next span's first.
  bool advance(Rhs f, void* f_ctx, State& x, double span_s, OnStep on_step, void* step_ctx);

  const AdaptiveTolerance& tolerance() const { return tol_; }
  const AdaptiveStats& stats() const { return stats_; }
  /// The step size proposed for the next step [s] (0 before the first span).
  double proposed_step_s() const { return dt_; }

 private:
  AdaptiveTolerance tol_;
  AdaptiveStats stats_{};
  double dt_ = 0;
};

}  // namespace skid::sim
