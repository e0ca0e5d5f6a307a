// SUBSTITUTE for the adaptive backstepping controller of "Jun et al." [31] of the paper.
//
// The paper compares its controller against [31] with seven gains k1..k7 (Tables 2 and 4) but does
// not state that law, and the text of [31] could not be obtained. What follows is a law of the same
// family designed for this project (docs/backstepping-substitute.md holds the derivation, the
// Lyapunov proof and the assumed mapping of k1..k7 to roles). It is NOT the law of [31].
//
// Design model: the skidding vehicle (1), (4) with the constraint vy + d0*omega = 0, i.e. the point
// z of section 2.2 does not slip sideways. Then z moves as a unicycle,
//   z_dot = vx (cos th, sin th),  th_dot = omega,
// and the constraint force eliminated from (4) gives the reduced dynamics
//   m vx_dot              = F1 + m vy omega - R_x          (vy omega = -d0 omega^2 on the constraint)
//   (J + m d0^2) omega_dot = F2 + m d0 vx omega - M_r + d0 F_y,
// with R_x, F_y, M_r of (5)-(7) linear in (f_r, mu) once the tanh terms are fixed.
//
// Layers.
//  1. Kinematic (Kanayama-type) law on the error of z in the body frame,
//       (ex, ey) = R(th)^T (z_r - z),  eth = th_r - th,
//       v_c     = v_r cos(eth) + kx ex,
//       omega_c = omega_r + v_r (ky ey + kth sin(eth)),
//     with v_r = (cos th_r, sin th_r) . z_r_dot (= |z_r_dot| since the paper sets
//     th_r = atan2(Y_zr_dot, X_zr_dot), section 4) and omega_r = th_r_dot.
//  2. Backstepping through the velocity errors ev = vx - v_c, ew = omega - omega_c:
//       F1 = m (v_c_dot - vy omega - kv ev + ex) + fr_hat phi_x
//       F2 = M (omega_c_dot - kw ew + sin(eth)/ky) - m d0 vx omega
//            + fr_hat phi_Mf + mu_hat (phi_Mmu - d0 phi_y),              M = J + m d0^2,
//     v_c_dot and omega_c_dot computed analytically from the reference's first and second derivatives.
//  3. Certainty-equivalence adaptation, projected onto a box:
//       fr_hat_dot = -gamma_fr (ev phi_x / m + ew phi_Mf / M)
//       mu_hat_dot = -gamma_mu  ew (phi_Mmu - d0 phi_y) / M
//     Along the constrained model, V = (ex^2+ey^2)/2 + (1-cos eth)/ky + ev^2/2 + ew^2/2
//     + fr_tilde^2/(2 gamma_fr) + mu_tilde^2/(2 gamma_mu) has
//     V_dot = -kx ex^2 - (kth/ky) v_r sin^2(eth) - kv ev^2 - kw ew^2 <= 0 for v_r >= 0.
//
// Quantities of the state x that the constraint would fix (vy, the lateral velocity vy + d0 omega of
// z) are taken from the measured state: the friction regressors use the measured slip velocities (3),
// F1 cancels the measured m vy omega of (4), and v_c_dot, omega_c_dot use the measured velocity of
// z. On the constrained model these coincide with the design formulas; on the skidding plant they
// are the better-informed choice, but the Lyapunov argument does not cover it (the term -ey*(vy + d0
// omega) of V1_dot and the yaw row of (4) are not matched).
//
// Saturation (firmware mode, docs/envelope.md): while the previous step's allocation limited u in any direction,
// the velocity errors ev, ew are no longer the ones the law's u would produce, and the gradient law would adapt
// (fr_hat, mu_hat) to explain the actuators' shortfall as friction. evaluate_actuated() freezes the adaptation
// (fr_hat_dot = mu_hat_dot = 0) while act.saturated(); the projection onto the box stays.
//
// Controller state x_c = (fr_hat, mu_hat); beta_hat is the model's estimate and is not adapted.
// Diagnostics: e = (ev, ew, vy + d0 omega), i.e. (vx - v_c, omega - omega_c, vy - vyd) with the
// lateral velocity vyd = -d0 omega the design constraint demands; e3 is the sideways slip velocity of
// z. y, eta, det_kg are NaN (IOL only).
#pragma once

#include "config/config_error.hpp"
#include "config/param_table.hpp"
#include "control/controller_model.hpp"
#include "control/friction_adaptation.hpp"
#include "control/tracking_controller.hpp"
#include "math/rotation.hpp"
#include "math/scalar_math.hpp"
#include "model/friction.hpp"
#include "model/rigid_body_dynamics.hpp"
#include "model/vehicle_params.hpp"
#include "model/vehicle_state.hpp"
#include "trajectory/reference_sample.hpp"

namespace skid::control {

/// Gains and parameter box of the substitute law. The fields are the paper's k-numbers (Tables 2 and 4), whose
/// roles in the law are assigned by assumption (docs/backstepping-substitute.md); the defaults are the paper's
/// values. In the formulas above: k1 = kx, k2 = ky, k3 = kth, k4 = kv, k5 = gamma_fr, k6 = kw, k7 = gamma_mu.
template <class S>
struct BacksteppingGains {
  S k1 = S(3);             ///< kx: longitudinal position-error gain of v_c [1/s]
  S k2 = S(15.8);          ///< ky: lateral position-error gain of omega_c [1/m^2]
  S k3 = S(7.95);          ///< kth: heading-error gain of omega_c [1/m] (paper: 7.95 = 2 sqrt(15.8))
  S k4 = S(1);             ///< kv: longitudinal velocity-loop gain [1/s]
  S k5 = S(0.0005);        ///< gamma_fr: adaptation gain of fr_hat (>= 0; 0 freezes fr_hat)
  S k6 = S(5);             ///< kw: yaw-rate loop gain [1/s]
  S k7 = S(4.05);          ///< gamma_mu: adaptation gain of mu_hat (>= 0; 0 freezes mu_hat)
  // Projection box; the true coefficients must lie inside for the Lyapunov argument.
  S fr_min = S(0.005);     ///< lower bound of fr_hat [-]
  S fr_max = S(1);         ///< upper bound of fr_hat [-]
  S mu_min = S(0.05);      ///< lower bound of mu_hat [-]
  S mu_max = S(3);         ///< upper bound of mu_hat [-]

  /// The file keys (controllers.backstepping.*), units and ranges.
  static constexpr const config::ParamTable& params();
  /// The table's ranges, fr_max > fr_min, mu_max > mu_min.
  config::ConfigError check() const;

  template <class T>
  BacksteppingGains<T> cast() const {
    return {T(k1), T(k2), T(k3), T(k4), T(k5), T(k6), T(k7), T(fr_min), T(fr_max), T(mu_min), T(mu_max)};
  }
};

template <class S>
inline constexpr config::Param kBacksteppingParams[] = {
    config::number<&BacksteppingGains<S>::k1>("k1", "1/s", "[1e-3, 1e4]", "kx: longitudinal position-error gain of v_c"),
    config::number<&BacksteppingGains<S>::k2>("k2", "1/m^2", "[1e-3, 1e4]", "ky: lateral position-error gain of omega_c"),
    config::number<&BacksteppingGains<S>::k3>("k3", "1/m", "[1e-3, 1e4]", "kth: heading-error gain of omega_c"),
    config::number<&BacksteppingGains<S>::k4>("k4", "1/s", "[1e-3, 1e4]", "kv: longitudinal velocity-loop gain"),
    config::number<&BacksteppingGains<S>::k5>("k5", "", "[0, 1e4]", "gamma_fr: adaptation gain of fr_hat (0 freezes it)"),
    config::number<&BacksteppingGains<S>::k6>("k6", "1/s", "[1e-3, 1e4]", "kw: yaw-rate loop gain"),
    config::number<&BacksteppingGains<S>::k7>("k7", "", "[0, 1e4]", "gamma_mu: adaptation gain of mu_hat (0 freezes it)"),
    config::number<&BacksteppingGains<S>::fr_min>("fr_min", "", "[0, 10]", "lower bound of the projection box of fr_hat"),
    config::number<&BacksteppingGains<S>::fr_max>("fr_max", "", "[0, 10]", "upper bound of fr_hat").with_rule("> fr_min"),
    config::number<&BacksteppingGains<S>::mu_min>("mu_min", "", "(0, 10]", "lower bound of mu_hat"),
    config::number<&BacksteppingGains<S>::mu_max>("mu_max", "", "(0, 10]", "upper bound of mu_hat").with_rule("> mu_min"),
};

template <class S>
inline constexpr config::ParamTable kBacksteppingTable{kBacksteppingParams<S>};

template <class S>
constexpr const config::ParamTable& BacksteppingGains<S>::params() {
  return kBacksteppingTable<S>;
}

template <class S>
config::ConfigError BacksteppingGains<S>::check() const {
  if (const config::ConfigError e = config::check_params(*this); !e.ok()) return e;
  if (!(fr_max > fr_min)) return config::rule_violation(params(), "fr_max");
  if (!(mu_max > mu_min)) return config::rule_violation(params(), "mu_max");
  return {};
}

/// Entries of x_c.
inline constexpr int kBacksteppingFrHat = 0;
inline constexpr int kBacksteppingMuHat = 1;

/// Kinematic layer: tracking error of z, virtual velocity commands and their time derivatives.
template <class S>
struct BacksteppingKinematics {
  S ex, ey;           ///< R(th)^T (z_r - z) [m]
  S eth;              ///< th_r - th [rad] (not wrapped: only sin and cos of it are used)
  S v_r, v_r_dot;     ///< reference forward speed of z [m/s] and its derivative [m/s^2]
  S omega_r;          ///< th_r_dot [rad/s]
  S v_c, omega_c;     ///< virtual commands [m/s], [rad/s]
  S v_c_dot, omega_c_dot;
};

template <class S>
BacksteppingKinematics<S> backstepping_kinematics(const model::VehicleParams<S>& vp, const BacksteppingGains<S>& g,
                                                  const trajectory::ReferenceSample<S>& ref,
                                                  const model::StateVector<S>& x) {
  using math::cos;
  using math::sin;
  using model::kOmega;
  using model::kTheta;
  using model::kVx;
  using model::kVy;
  const S th = x[kTheta], vx = x[kVx], w = x[kOmega];
  const S lateral = x[kVy] + vp.d0_m * w;  // sideways velocity of z; 0 on the design constraint
  const S c = cos(th), s = sin(th);
  const math::Vec3<S> pz = model::point_pose(vp, x);
  const S dX = ref.p[0] - pz[0], dY = ref.p[1] - pz[1];

  BacksteppingKinematics<S> k;
  k.ex = c * dX + s * dY;
  k.ey = -s * dX + c * dY;
  k.eth = ref.p[2] - th;
  const S ce = cos(k.eth), se = sin(k.eth);

  // Reference forward speed: projection of z_r_dot on the reference heading, and its derivative.
  const S cr = cos(ref.p[2]), sr = sin(ref.p[2]);
  const S thr_dot = ref.dp[2];
  k.v_r = cr * ref.dp[0] + sr * ref.dp[1];
  k.v_r_dot = cr * ref.ddp[0] + sr * ref.ddp[1] + thr_dot * (-sr * ref.dp[0] + cr * ref.dp[1]);
  k.omega_r = thr_dot;

  // Exact derivative of the error given the measured velocity of z, (vx, lateral) in the body frame:
  // d/dt[R^T (z_r - z)] = R^T z_r_dot - (vx, lateral) + omega (ey, -ex).
  const S ex_dot = c * ref.dp[0] + s * ref.dp[1] - vx + w * k.ey;
  const S ey_dot = -s * ref.dp[0] + c * ref.dp[1] - lateral - w * k.ex;
  const S eth_dot = thr_dot - w;

  const S lat_term = g.k2 * k.ey + g.k3 * se;
  k.v_c = k.v_r * ce + g.k1 * k.ex;
  k.omega_c = k.omega_r + k.v_r * lat_term;
  k.v_c_dot = k.v_r_dot * ce - k.v_r * se * eth_dot + g.k1 * ex_dot;
  k.omega_c_dot = ref.ddp[2] + k.v_r_dot * lat_term + k.v_r * (g.k2 * ey_dot + g.k3 * ce * eth_dot);
  return k;
}

template <class S>
class BacksteppingController final : public TrackingController<S> {
 public:
  using typename TrackingController<S>::State;

  static constexpr const char* kDescription =
      "SUBSTITUTE for Jun et al. [31] (law not available): Kanayama kinematic law on the point z, backstepped "
      "through the constrained model vy + d0 omega = 0, certainty-equivalence adaptation of (fr, mu) with box "
      "projection; see docs/backstepping-substitute.md";

  BacksteppingController(const ControllerModel<S>& model, const BacksteppingGains<S>& gains)
      : model_(model), gains_(gains) {}

  ControllerKind kind() const override { return ControllerKind::kBackstepping; }
  int state_dim() const override { return 2; }

  const BacksteppingGains<S>& gains() const { return gains_; }
  const ControllerModel<S>& model() const { return model_; }

  ControlOutput<S> evaluate(const trajectory::ReferenceSample<S>& ref, const model::StateVector<S>& x,
                            const State& xc, State* xc_dot) const override {
    return evaluate_actuated(ref, x, xc, xc_dot, Actuation<S>{});
  }

  /// The law; the adaptation frozen while the previous step was saturated (the file comment).
  ControlOutput<S> evaluate_actuated(const trajectory::ReferenceSample<S>& ref, const model::StateVector<S>& x,
                                     const State& xc, State* xc_dot, const Actuation<S>& act) const override {
    using math::sin;
    using model::kOmega;
    using model::kVx;
    using model::kVy;
    const model::VehicleParams<S>& vp = model_.vehicle;
    const S m = vp.mass_kg;
    const S d0 = vp.d0_m;
    const S M = vp.inertia_kgm2 + m * d0 * d0;  // yaw inertia about z
    const S vx = x[kVx], vy = x[kVy], w = x[kOmega];
    const S fr_hat = xc[kBacksteppingFrHat];
    const S mu_hat = xc[kBacksteppingMuHat];

    const BacksteppingKinematics<S> k = backstepping_kinematics(vp, gains_, ref, x);
    const S ev = vx - k.v_c;
    const S ew = w - k.omega_c;

    const FrictionRegressorSplit<S> phi = split_friction_regressors(
        vp, model::friction_regressors(model::wheel_slip(vp, vx, vy, w), model_.estimates.beta));  // (3), (5)-(7)
    const S phi_yaw_mu = phi.phi_Mmu - d0 * phi.phi_y;  // mu-regressor of the reduced yaw row

    ControlOutput<S> out;
    out.u[0] = m * (k.v_c_dot - vy * w - gains_.k4 * ev + k.ex) + fr_hat * phi.phi_x;
    out.u[1] = M * (k.omega_c_dot - gains_.k6 * ew + sin(k.eth) / gains_.k2) - m * d0 * vx * w +
               fr_hat * phi.phi_Mf + mu_hat * phi_yaw_mu;
    out.e = math::Vec3<S>(ev, ew, vy + d0 * w);
    out.y.setConstant(math::quiet_nan<S>());
    out.eta = math::quiet_nan<S>();
    out.det_kg = math::quiet_nan<S>();

    S fr_dot = -gains_.k5 * (ev * phi.phi_x / m + ew * phi.phi_Mf / M);
    S mu_dot = -gains_.k7 * ew * phi_yaw_mu / M;
    fr_dot = project_rate(fr_hat, fr_dot, gains_.fr_min, gains_.fr_max);
    mu_dot = project_rate(mu_hat, mu_dot, gains_.mu_min, gains_.mu_max);
    if (act.saturated()) {  // the actuators did not follow u: no adaptation on that evidence
      fr_dot = S(0);
      mu_dot = S(0);
    }

    const bool finite = math::isfinite(out.u[0]) && math::isfinite(out.u[1]) && math::isfinite(fr_dot) &&
                        math::isfinite(mu_dot);
    if (!finite) {
      out.u.setZero();
      out.status = ControlStatus::kNonFinite;
      fr_dot = S(0);
      mu_dot = S(0);
    }
    if (xc_dot != nullptr) {
      xc_dot->setZero();
      (*xc_dot)[kBacksteppingFrHat] = fr_dot;
      (*xc_dot)[kBacksteppingMuHat] = mu_dot;
    }
    return out;
  }

  /// Clamps (fr_hat, mu_hat) into the box.
  void project(State& xc) const override {
    xc[kBacksteppingFrHat] = math::clamp(xc[kBacksteppingFrHat], gains_.fr_min, gains_.fr_max);
    xc[kBacksteppingMuHat] = math::clamp(xc[kBacksteppingMuHat], gains_.mu_min, gains_.mu_max);
  }

  /// The model's estimates (fr_hat, mu_hat), clamped into the box.
  State initial_state(const trajectory::ReferenceSample<S>& /*ref*/, const model::StateVector<S>& /*x*/) const override {
    State xc = State::Zero();
    xc[kBacksteppingFrHat] = model_.estimates.fr;
    xc[kBacksteppingMuHat] = model_.estimates.mu;
    project(xc);
    return xc;
  }

 private:
  ControllerModel<S> model_;
  BacksteppingGains<S> gains_;
};

extern template struct BacksteppingGains<double>;
extern template struct BacksteppingGains<float>;
extern template class BacksteppingController<double>;
extern template class BacksteppingController<float>;
extern template struct BacksteppingGains<math::fixed::Q31_32>;
extern template class BacksteppingController<math::fixed::Q31_32>;

}  // namespace skid::control
