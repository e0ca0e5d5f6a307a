// Baseline: dynamic feedback linearization of Caracciolo, De Luca and Iannitti (ICRA 1999), the
// "Caracciolo et al. [21]" controller of section 4.2. The paper gives only its gains (Tables 2 and 4:
// Kp, Kv, Ka, 2x2 diagonal); the law below is our reconstruction (docs/baselines.md, section "DFL").
//
// 1. Constraint. The point z at body abscissa d0 is assumed to have no lateral velocity:
//      vy + d0 omega = 0.
//    Reducing (4) onto it with a lateral constraint force lambda acting at z (Lagrange multiplier)
//    and eliminating lambda gives
//      m (vx_dot + d0 omega^2)                  = F1 - Rx
//      (J + m d0^2) omega_dot - m d0 vx omega   = F2 - Mr + d0 Fy
//    with Rx, Fy, Mr of (5)-(7).
// 2. Partial linearization to (vx_dot, omega_dot) = (u1, u2) with the controller's friction
//    estimates (mu_hat, fr_hat, beta_hat) evaluated at the measured (vx, vy, omega):
//      F1 = m (u1 + d0 omega^2) + Rx_hat
//      F2 = (J + m d0^2) u2 - m d0 vx omega + Mr_hat - d0 Fy_hat
// 3. Output z = (X + d0 cos th, Y + d0 sin th) (section 2.2). On the constraint
//      z'  = R(th) (vx, 0),   z'' = R(th) (xi, vx omega)
//    with one integrator on the longitudinal acceleration: u1 = xi, xi_dot = a1 (the new input), so
//      z''' = R(th) (a1 - vx omega^2, 2 xi omega + vx u2).
//    Imposing z''' = z'''_d + Ka (z''_d - z'') + Kv (z'_d - z') + Kp (z_d - z) =: v and solving:
//      (b1, b2) = R(th)^T v,   a1 = b1 + vx omega^2,   u2 = (b2 - 2 xi omega) / vx.
//    The error e = z_d - z then obeys e''' + Ka e'' + Kv e' + Kp e = 0 on the constrained model with
//    exact friction; each diagonal channel is stable iff ka, kv, kp > 0 and ka kv > kp (Routh-Hurwitz).
//
// Feedback signals. z' and z'' in the feedback are the constraint-model expressions above (from vx,
// omega, xi), not the measured velocity of z (which has the extra lateral term vy + d0 omega): this is
// Caracciolo's design assumption and the form for which the error dynamics are exactly third order
// on the constrained model. On the unconstrained plant (4) the lateral slip vy + d0 omega is not fed
// back; it acts as an unmodelled disturbance.
//
// Singularity. The decoupling matrix from (a1, u2) to z''' is R(th) diag(1, vx), singular at vx = 0.
// When |vx| < vx_min the division uses sign(vx) vx_min (sign(0) = +1) and the status is
// kVelocityFloor; everything else (vx omega^2, m d0 vx omega) uses the measured vx.
//
// Controller state: x_c[0] = xi [m/s^2] (state_dim() = 1), xc_dot[0] = a1 [m/s^3]. The initial xi is
// the reference's acceleration of z projected on the heading, xi(0) = (cos th, sin th) . z''_d(0),
// so that a run started on the reference has zero e''(0).
//
// Saturation (firmware mode, docs/envelope.md): xi is the longitudinal acceleration the law believes it
// commands, and it enters the feedback through z'' = R(th) (xi, vx omega). When the allocation delivers less F1
// than asked, the robot accelerates by xi* = xi + (F1_achieved - F1_commanded) / m, not by xi. condition() does
// the back-calculation: before each step xi is moved by that difference, so the integrator carries the achieved
// acceleration (plus this step's a1 T) and cannot wind up in a saturated direction, and the error e'' it feeds
// back is the one of the actual motion. Without saturation the correction is zero (and paper mode has none).
//
// Diagnostics: ControlOutput::e, y and eta are IOL quantities without a DFL counterpart and are NaN;
// det_kg carries the determinant of the DFL decoupling matrix actually inverted, i.e. the (floored)
// vx used in the division [m/s]. dfl_output_error() exposes (e, e', e'').
#pragma once

#include "config/config_error.hpp"
#include "config/param_table.hpp"
#include "control/controller_model.hpp"
#include "control/tracking_controller.hpp"
#include "math/rotation.hpp"
#include "math/scalar_math.hpp"
#include "model/friction.hpp"
#include "model/rigid_body_dynamics.hpp"

namespace skid::control {

template <class S>
math::Mat2<S> diagonal2(S d0, S d1) {
  math::Mat2<S> m;
  m << d0, S(0), S(0), d1;
  return m;
}

template <class S>
struct DflGains {
  // Defaults: Table 2 (polynomial path).
  math::Mat2<S> Kp = diagonal2(S(300), S(195));  ///< position error gain, diagonal > 0 [1/s^3]
  math::Mat2<S> Kv = diagonal2(S(100), S(65));   ///< velocity error gain, diagonal > 0 [1/s^2]
  math::Mat2<S> Ka = diagonal2(S(20), S(13));    ///< acceleration error gain, diagonal > 0 [1/s]
  /// Floor on |vx| in the division of the law [m/s], > 0.
  S vx_min_mps = S(0.05);

  /// The file keys (controllers.dfl.*), units and ranges.
  static constexpr const config::ParamTable& params();
  /// The table's ranges (positive diagonal gains, vx_min_mps > 0), then Routh-Hurwitz per channel.
  config::ConfigError check() const;

  template <class T>
  DflGains<T> cast() const {
    return {Kp.template cast<T>(), Kv.template cast<T>(), Ka.template cast<T>(), T(vx_min_mps)};
  }
};

/// Gains of Table 2 (polynomial path).
template <class S>
DflGains<S> dfl_gains_polynomial_path() {
  return {diagonal2(S(300), S(195)), diagonal2(S(100), S(65)), diagonal2(S(20), S(13)), S(0.05)};
}

/// Gains of Table 4 (sine path).
template <class S>
DflGains<S> dfl_gains_sine_path() {
  return {diagonal2(S(250), S(250)), diagonal2(S(50), S(50)), diagonal2(S(100), S(100)), S(0.05)};
}

template <class S>
inline constexpr config::Param kDflParams[] = {
    config::matrix<&DflGains<S>::Kp>("Kp", "1/s^3", "(0, 1e6]", "position error gain (Tables 2, 4)", true)
        .with_rule("< Ka * Kv entry by entry (Routh-Hurwitz: s^3 + ka s^2 + kv s + kp stable)"),
    config::matrix<&DflGains<S>::Kv>("Kv", "1/s^2", "(0, 1e5]", "velocity error gain", true),
    config::matrix<&DflGains<S>::Ka>("Ka", "1/s", "(0, 1e4]", "acceleration error gain", true),
    config::number<&DflGains<S>::vx_min_mps>("vx_min_mps", "m/s", "[1e-3, 10]",
                                             "floor on |vx| in the division of the law (docs/baselines.md)"),
};

template <class S>
inline constexpr config::ParamTable kDflTable{kDflParams<S>};

template <class S>
constexpr const config::ParamTable& DflGains<S>::params() {
  return kDflTable<S>;
}

template <class S>
config::ConfigError DflGains<S>::check() const {
  if (const config::ConfigError e = config::check_params(*this); !e.ok()) return e;
  // Routh-Hurwitz for s^3 + ka s^2 + kv s + kp, per channel.
  for (int i = 0; i < 2; ++i)
    if (!(Ka(i, i) * Kv(i, i) > Kp(i, i))) return config::rule_violation(params(), "Kp", i);
  return {};
}

/// Output error of the DFL law and its first two derivatives, with z' and z'' from the constraint model.
template <class S>
struct DflOutputError {
  math::Vec2<S> e;       ///< z_d - z [m]
  math::Vec2<S> e_dot;   ///< z'_d - R(th) (vx, 0) [m/s]
  math::Vec2<S> e_ddot;  ///< z''_d - R(th) (xi, vx omega) [m/s^2]
};

template <class S>
DflOutputError<S> dfl_output_error(const model::VehicleParams<S>& vp, const trajectory::ReferenceSample<S>& ref,
                                   const model::StateVector<S>& x, S xi) {
  using model::kOmega;
  using model::kTheta;
  using model::kVx;
  const math::Mat2<S> R = math::rotation(x[kTheta]);
  const math::Vec3<S> pz = model::point_pose(vp, x);
  DflOutputError<S> o;
  o.e = ref.p.template head<2>() - pz.template head<2>();
  o.e_dot = ref.dp.template head<2>() - R * math::Vec2<S>(x[kVx], S(0));
  o.e_ddot = ref.ddp.template head<2>() - R * math::Vec2<S>(xi, x[kVx] * x[kOmega]);
  return o;
}

template <class S>
class DflController final : public TrackingController<S> {
 public:
  using typename TrackingController<S>::State;

  DflController(const ControllerModel<S>& model, const DflGains<S>& gains) : model_(model), gains_(gains) {}

  ControllerKind kind() const override { return ControllerKind::kDfl; }
  int state_dim() const override { return 1; }

  const DflGains<S>& gains() const { return gains_; }
  const ControllerModel<S>& model() const { return model_; }

  /// xi(0) = (cos th, sin th) . z''_d(0): the reference's acceleration of z along the heading [m/s^2].
  State initial_state(const trajectory::ReferenceSample<S>& ref, const model::StateVector<S>& x) const override {
    State xc = State::Zero();
    const S th = x[model::kTheta];
    xc[0] = math::cos(th) * ref.ddp[0] + math::sin(th) * ref.ddp[1];
    return xc;
  }

  /// Back-calculation of xi from the achieved F1 of the previous step (the file comment).
  void condition(State& xc, const Actuation<S>& act) const override {
    if (!act.valid) return;
    xc[0] += (act.u_achieved[0] - act.u_commanded[0]) / model_.vehicle.mass_kg;
  }

  ControlOutput<S> evaluate(const trajectory::ReferenceSample<S>& ref, const model::StateVector<S>& x,
                            const State& xc, State* xc_dot) const override {
    using model::kOmega;
    using model::kTheta;
    using model::kVx;
    using model::kVy;
    if (xc_dot != nullptr) xc_dot->setZero();
    ControlOutput<S> out;
    out.e.setConstant(math::quiet_nan<S>());
    out.y.setConstant(math::quiet_nan<S>());
    out.eta = math::quiet_nan<S>();

    const model::VehicleParams<S>& vp = model_.vehicle;
    const S m = vp.mass_kg;
    const S J = vp.inertia_kgm2;
    const S d0 = vp.d0_m;
    const S th = x[kTheta], vx = x[kVx], vy = x[kVy], w = x[kOmega];
    const S xi = xc[0];

    // Desired third derivative of z (outer linear loop) in the body frame.
    const DflOutputError<S> err = dfl_output_error(vp, ref, x, xi);
    const math::Vec2<S> v = ref.dddz + gains_.Ka * err.e_ddot + gains_.Kv * err.e_dot + gains_.Kp * err.e;
    const math::Vec2<S> b = math::rotation(th).transpose() * v;

    // Solve R(th) (a1 - vx omega^2, 2 xi omega + vx u2) = v, with the floor on the divisor.
    const bool floored = math::abs(vx) < gains_.vx_min_mps;
    const S vx_div = floored ? (vx >= S(0) ? gains_.vx_min_mps : -gains_.vx_min_mps) : vx;
    const S a1 = b[0] + vx * w * w;
    const S u1 = xi;
    const S u2 = (b[1] - S(2) * xi * w) / vx_div;

    // Partial linearization of the reduced dynamics, friction (5)-(7) with the estimates.
    const model::DissipativeForces<S> fr = model::dissipative_forces(vp, model_.estimates, vx, vy, w);
    out.u[0] = m * (u1 + d0 * w * w) + fr.Rx_n;
    out.u[1] = (J + m * d0 * d0) * u2 - m * d0 * vx * w + fr.Mr_nm - d0 * fr.Fy_n;
    out.det_kg = vx_div;
    out.status = floored ? ControlStatus::kVelocityFloor : ControlStatus::kOk;

    if (!math::isfinite(out.u[0]) || !math::isfinite(out.u[1]) || !math::isfinite(a1)) {
      out.u.setZero();
      out.status = ControlStatus::kNonFinite;
      return out;
    }
    if (xc_dot != nullptr) (*xc_dot)[0] = a1;
    return out;
  }

 private:
  ControllerModel<S> model_;
  DflGains<S> gains_;
};

extern template class DflController<double>;
extern template class DflController<float>;
extern template struct DflGains<double>;
extern template struct DflGains<float>;
extern template class DflController<math::fixed::Q31_32>;
extern template struct DflGains<math::fixed::Q31_32>;

}  // namespace skid::control
