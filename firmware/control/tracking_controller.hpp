// The interface shared by the three trajectory-tracking controllers.
//
// A controller is a continuous-time system: it may carry an internal state x_c (the DFL integrator
// xi, the adapted friction parameters of the backstepping law) with dx_c/dt = f_c(x_c, ref, x), and
// its output is u = h_c(x_c, ref, x). evaluate() computes both without side effects, so that a
// simulator can integrate x_c together with the plant (paper mode, controller evaluated at every
// Runge-Kutta stage). step() is the firmware's entry: it evaluates with the controller's own state
// and advances that state over one control period. Neither allocates, locks, logs or throws.
//
// Actuation. In firmware mode the step is told what the actuators did with the previous output (the achieved u
// and the limit flags of the wheel allocation, control/actuation.hpp): condition() adjusts the controller state
// to it before the evaluation (the DFL integrator's back-calculation), evaluate_actuated() may use it (the
// substitute's adaptation freezes while saturated, the IOL's outer-loop limits apply while the actuators are
// bounded). Without it (paper mode, Actuation{}) every law is the published one (docs/envelope.md).
//
// Arithmetic events. Each instance owns the counters of what its scalar's arithmetic ran into
// (saturations, divisions by zero, domain errors: math/arithmetic_events.hpp; always zero for double and
// float). step() and evaluate_counted() activate them around the evaluation, and report a step whose
// arithmetic had an event as ControlStatus::kSaturated. A bare evaluate() counts into whatever sink is
// active (the thread's fallback when none).
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "control/actuation.hpp"
#include "math/arithmetic_events.hpp"
#include "math/scalar_math.hpp"
#include "model/vehicle_state.hpp"
#include "trajectory/reference_sample.hpp"

namespace skid::control {

enum class ControlStatus : std::uint8_t {
  kOk = 0,
  kSingularGain,      ///< IOL: det(K G) of (27) below the configured threshold; u held at zero
  kVelocityFloor,     ///< DFL: |vx| below the floor, the division by vx was regularised
  kNonFinite,         ///< an input or the result was not finite; u set to zero
  kSaturated,         ///< fixed point: the arithmetic of this evaluation saturated (or divided by zero); u is
                      ///< the saturated result. Takes precedence over kVelocityFloor, not over the two above.
};
/// Number of ControlStatus values (for tallies indexed by the status).
inline constexpr int kControlStatusCount = static_cast<int>(ControlStatus::kSaturated) + 1;

const char* to_string(ControlStatus s);

/// Largest internal state of any controller.
inline constexpr int kMaxControllerStates = 4;

template <class S>
using ControllerStateVector = Eigen::Matrix<S, kMaxControllerStates, 1>;

/// What a controller outputs. Default-constructed: u = 0, status ok, every diagnostic NaN.
template <class S>
struct ControlOutput {
  Eigen::Matrix<S, 2, 1> u = Eigen::Matrix<S, 2, 1>::Zero();  ///< (F1 [N], F2 [N m]) of eq. (9)
  ControlStatus status = ControlStatus::kOk;
  // Diagnostics, NaN where a controller has no such quantity.
  /// body-frame velocity error (e1, e2, e3) = (vx-vxd, omega-omegad, vy-vyd), eq. (16)
  Eigen::Matrix<S, 3, 1> e = Eigen::Matrix<S, 3, 1>::Constant(math::quiet_nan<S>());
  Eigen::Matrix<S, 2, 1> y = Eigen::Matrix<S, 2, 1>::Constant(math::quiet_nan<S>());  ///< IOL output y = K(t) e, eq. (22)
  S eta = math::quiet_nan<S>();     ///< IOL internal state eta = e3
  S det_kg = math::quiet_nan<S>();  ///< IOL: det(K G), eq. (27)
};

enum class ControllerKind : std::uint8_t { kIol = 0, kDfl = 1, kBackstepping = 2 };

/// The controllers' names as files and command lines write them, indexed by ControllerKind.
inline constexpr const char* kControllerNames[] = {"iol", "dfl", "backstepping"};

const char* to_string(ControllerKind k);
/// The kind named `name` (one of kControllerNames); false and `kind` unchanged if there is none.
bool parse_controller_kind(const char* name, ControllerKind& kind);

template <class S>
class TrackingController {
 public:
  using Scalar = S;
  using State = ControllerStateVector<S>;

  virtual ~TrackingController() = default;

  virtual ControllerKind kind() const = 0;

  /// Number of entries of x_c in use (0..kMaxControllerStates).
  virtual int state_dim() const = 0;

  /// Output and state derivative at x_c = xc; xc_dot may be null. The law without actuation knowledge.
  virtual ControlOutput<S> evaluate(const trajectory::ReferenceSample<S>& ref, const model::StateVector<S>& x,
                                    const State& xc, State* xc_dot) const = 0;

  /// evaluate() knowing what the actuators did in the previous step; evaluate() itself by default, and for every
  /// law when act is Actuation{} (bounded and valid false).
  virtual ControlOutput<S> evaluate_actuated(const trajectory::ReferenceSample<S>& ref,
                                             const model::StateVector<S>& x, const State& xc, State* xc_dot,
                                             const Actuation<S>& act) const {
    (void)act;
    return evaluate(ref, x, xc, xc_dot);
  }

  /// Conditions x_c on the previous step's actuation before the step's evaluation (anti-windup); identity by
  /// default and when act.valid is false.
  virtual void condition(State& /*xc*/, const Actuation<S>& /*act*/) const {}

  /// Projects x_c back onto its admissible set after an integration step (parameter projection of
  /// adaptive laws); identity by default.
  virtual void project(State& /*xc*/) const {}

  /// Initial controller state for a run starting at (ref, x).
  virtual State initial_state(const trajectory::ReferenceSample<S>& /*ref*/, const model::StateVector<S>& /*x*/) const {
    return State::Zero();
  }

  const State& state() const { return xc_; }
  void set_state(const State& xc) { xc_ = xc; }

  void reset(const trajectory::ReferenceSample<S>& ref, const model::StateVector<S>& x) { xc_ = initial_state(ref, x); }

  /// evaluate_actuated() with this instance's arithmetic counters active; kSaturated when they moved.
  ControlOutput<S> evaluate_counted(const trajectory::ReferenceSample<S>& ref, const model::StateVector<S>& x,
                                    const State& xc, State* xc_dot, const Actuation<S>& act = Actuation<S>{}) const {
    const std::uint32_t before = events_.total();
    ControlOutput<S> out;
    {
      const math::ArithmeticScope<S> scope(events_);
      out = evaluate_actuated(ref, x, xc, xc_dot, act);
    }
    if (events_.total() != before) mark_saturated(out);
    return out;
  }

  /// Firmware step: x_c conditioned on the previous step's actuation, output at that state, then x_c advanced
  /// over dt_s (forward Euler and projection), all with this instance's arithmetic counters active. Virtual so
  /// that an adapter across scalar types (control/scalar_boundary_controller.hpp) integrates in its inner
  /// controller's scalar.
  virtual ControlOutput<S> step(const trajectory::ReferenceSample<S>& ref, const model::StateVector<S>& x, S dt_s,
                                const Actuation<S>& act = Actuation<S>{}) {
    return advance(xc_, ref, x, dt_s, act);
  }

  /// The step from an explicit controller state: x_c conditioned (condition()), output at it, then advanced over
  /// dt_s (forward Euler and projection), counted like step(). step() is advance() on the instance's own state.
  ControlOutput<S> advance(State& xc, const trajectory::ReferenceSample<S>& ref, const model::StateVector<S>& x,
                           S dt_s, const Actuation<S>& act = Actuation<S>{}) const {
    const std::uint32_t before = events_.total();
    ControlOutput<S> out;
    {
      const math::ArithmeticScope<S> scope(events_);
      if (act.valid) condition(xc, act);
      State xc_dot = State::Zero();
      out = evaluate_actuated(ref, x, xc, &xc_dot, act);
      xc += dt_s * xc_dot;
      project(xc);
    }
    if (events_.total() != before) mark_saturated(out);
    return out;
  }

  /// What this instance's arithmetic ran into since construction or clear_arithmetic_events().
  const math::ArithmeticEvents& arithmetic_events() const { return events_; }
  void clear_arithmetic_events() { events_ = {}; }
  /// The sink itself, for the boundary adapter's conversions into S (control/scalar_boundary_controller.hpp).
  math::ArithmeticEvents& arithmetic_events_for_boundary() const { return events_; }

  static void mark_saturated(ControlOutput<S>& out) {
    if (out.status == ControlStatus::kOk || out.status == ControlStatus::kVelocityFloor) {
      out.status = ControlStatus::kSaturated;
    }
  }

 protected:
  State xc_ = State::Zero();
  mutable math::ArithmeticEvents events_{};
};

}  // namespace skid::control
