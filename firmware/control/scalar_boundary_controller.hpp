// The boundary between a double-precision caller (the control node, the simulator) and a controller
// computing in another scalar S (the fixed-point Q31.32 on FPU-less targets): a TrackingController<double>
// that converts its inputs to S, runs the inner TrackingController<S>, and converts the outputs back.
//
// - step() integrates the controller state in S (inner.advance()), so a run through the adapter computes
//   the same bits as the inner controller stepped on its own with the converted inputs. The state is
//   kept in double between steps; S -> double -> S is exact for Q31.32 while |x_c| < 2^21.
// - evaluate() is counted in the inner controller's arithmetic events (evaluate_counted()); a step whose
//   arithmetic saturated reports ControlStatus::kSaturated, and inner_events() has the counts.
// - Quantities without a value in S (the NaN diagnostics of the laws) come back as 0 for fixed point.
// - Conversions double -> S round to nearest and saturate (counted in the inner controller's events too).
#pragma once

#include <cstdint>

#include "control/tracking_controller.hpp"
#include "math/arithmetic_events.hpp"

namespace skid::control {

template <class S>
class ScalarBoundaryController : public TrackingController<double> {
 public:
  using typename TrackingController<double>::State;
  using InnerState = typename TrackingController<S>::State;

  explicit ScalarBoundaryController(TrackingController<S>& inner) : inner_(inner) {}

  ControllerKind kind() const override { return inner_.kind(); }
  int state_dim() const override { return inner_.state_dim(); }

  TrackingController<S>& inner() const { return inner_; }
  /// The inner controller's arithmetic events (saturations, divisions by zero, domain errors).
  const math::ArithmeticEvents& inner_events() const { return inner_.arithmetic_events(); }

  ControlOutput<double> evaluate(const trajectory::ReferenceSample<double>& ref, const model::StateVector<double>& x,
                                 const State& xc, State* xc_dot) const override {
    return evaluate_actuated(ref, x, xc, xc_dot, Actuation<double>{});
  }

  ControlOutput<double> evaluate_actuated(const trajectory::ReferenceSample<double>& ref,
                                          const model::StateVector<double>& x, const State& xc, State* xc_dot,
                                          const Actuation<double>& act) const override {
    const std::uint32_t before = inner_events().total();
    InnerState dot = InnerState::Zero();
    ControlOutput<S> out = inner_.evaluate_counted(to_inner(ref), to_inner(x), to_inner(xc),
                                                   xc_dot != nullptr ? &dot : nullptr, to_inner(act));
    if (inner_events().total() != before) TrackingController<S>::mark_saturated(out);
    if (xc_dot != nullptr) *xc_dot = dot.template cast<double>();
    return to_outer(out);
  }

  void condition(State& xc, const Actuation<double>& act) const override {
    InnerState q = to_inner(xc);
    inner_.condition(q, to_inner(act));
    xc = q.template cast<double>();
  }

  ControlOutput<double> step(const trajectory::ReferenceSample<double>& ref, const model::StateVector<double>& x,
                             double dt_s, const Actuation<double>& act = Actuation<double>{}) override {
    const std::uint32_t before = inner_events().total();
    InnerState xc = to_inner(xc_);
    ControlOutput<S> out = inner_.advance(xc, to_inner(ref), to_inner(x), to_inner_scalar(dt_s), to_inner(act));
    if (inner_events().total() != before) TrackingController<S>::mark_saturated(out);
    xc_ = xc.template cast<double>();
    return to_outer(out);
  }

  void project(State& xc) const override {
    InnerState q = to_inner(xc);
    inner_.project(q);
    xc = q.template cast<double>();
  }

  State initial_state(const trajectory::ReferenceSample<double>& ref, const model::StateVector<double>& x) const override {
    return inner_.initial_state(to_inner(ref), to_inner(x)).template cast<double>();
  }

  /// Inputs as the inner controller sees them (conversions counted in its events).
  trajectory::ReferenceSample<S> to_inner(const trajectory::ReferenceSample<double>& r) const {
    const math::ArithmeticScope<S> scope(inner_events_sink());
    return {r.p.template cast<S>(), r.dp.template cast<S>(), r.ddp.template cast<S>(), r.dddz.template cast<S>()};
  }
  template <int N>
  Eigen::Matrix<S, N, 1> to_inner(const Eigen::Matrix<double, N, 1>& v) const {
    const math::ArithmeticScope<S> scope(inner_events_sink());
    return v.template cast<S>();
  }

  Actuation<S> to_inner(const Actuation<double>& a) const {
    const math::ArithmeticScope<S> scope(inner_events_sink());
    return a.template cast<S>();
  }

  S to_inner_scalar(double v) const {
    const math::ArithmeticScope<S> scope(inner_events_sink());
    return S(v);
  }

  static ControlOutput<double> to_outer(const ControlOutput<S>& o) {
    ControlOutput<double> r;
    r.u = o.u.template cast<double>();
    r.status = o.status;
    r.e = o.e.template cast<double>();
    r.y = o.y.template cast<double>();
    r.eta = static_cast<double>(o.eta);
    r.det_kg = static_cast<double>(o.det_kg);
    return r;
  }

 private:
  math::ArithmeticEvents& inner_events_sink() const { return inner_.arithmetic_events_for_boundary(); }

  TrackingController<S>& inner_;
};

}  // namespace skid::control
