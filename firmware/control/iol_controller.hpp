// The paper's two-loop controller: outer kinematic loop (15) and inner input-output linearization
// loop (20)-(25) with the time-varying output gain K(t) of (23) structured as in (42).
//
// Notation. The error vector is ordered e = (e1, e2, e3) = (vx - vxd, omega - omegad, vy - vyd),
// the order in which (20), (21), (28)-(30) use it; the paper's line "e = [e1 e3 e2]^T" after (16)
// lists the body-frame order that U e produces in (17) (docs/deviations.md).
//
// Point kinematics switch. The paper's (17) writes p_dot = R*(theta) v, i.e. it treats the point z
// as if it moved with the centre of mass' body velocity. The exact velocity of z is
// R*(theta) (vx, vy + d0 omega, omega). With PointKinematics::kPaper (default) the controller uses
// the paper's relation, both to invert (15) and to compute v_d_dot; with kExact it uses the exact
// one, so that v_d_dot is the true derivative of v_d and (26) holds exactly on the nominal model.
//
// Outer-loop limits (firmware mode with the motor limits on, Actuation::bounded; docs/envelope.md). Under
// saturation (26) becomes y_dot = -K0 y + K G (u_achieved - u_commanded): y no longer decays, the pose error grows,
// and through (15) a large p~ asks for a large v_d whose derivative asks for still more force -- a positive
// feedback through the outer loop. With the limits, the correction c = Kp p~ of (15) passes through a smooth
// saturation, sigma(c) = c / sqrt(1 + |c|^2 / L^2) on its position part (L = correction_limit_mps, radially) and
// on its heading part (L = correction_limit_radps), so that |v_d - R*^T p_r_dot| stays bounded by the limits
// whatever the error; v_d_dot is the exact derivative of the limited expression. In paper mode, and with the
// motor limits off, the law is (15) as published.
//
// Lateral feedback (an extension of (15), firmware's choice; k_lateral = 0, the default, is (15) as published). The
// y row of (15) asks for v_yd = -kp_y p~_y, a lateral velocity that no input gives (G of (21) has no third row), so
// the lateral error of z is a marginal mode of the loop (docs/tuning.md) and the paper proves only ultimate
// boundedness. With k_lateral > 0 the heading part of the correction also turns the robot towards the reference
// point, as Kanayama's unicycle tracking law does:
//   c_theta = kp_theta p~_theta + k_lateral v_r l,   l = -sin(theta) p~_x + cos(theta) p~_y,
//   v_r = cos(theta_r) x_r_dot + sin(theta_r) y_r_dot,
// l the lateral offset of z from the reference point in the robot's frame and v_r the reference's signed speed
// along its heading (with the sign the correction turns the right way when reversing too). In the robot's frame,
// a reference point far ahead of a robot that points away from it shows as a lateral offset, and the robot turns
// towards it; in the reference's frame, a robot lagging along a curve shows as one too, and that term then holds
// a heading error against kp_theta p~_theta (a robot lost on the robustness sweep's draws, docs/tuning.md). The two
// agree to first order about the reference. c_theta_dot is its exact derivative (l_dot from p~_dot of (17) and
// omega; v_r_dot from the reference's acceleration and theta_r_dot). On a straight line at speed v, with y of (26)
// at zero and the lateral slip neglected, l_dot = v p~_theta + d0 omega and
// omega = -kp_theta p~_theta - k_lateral v l give
//   s^2 + (kp_theta + d0 k_lateral v) s + k_lateral v^2 = 0,
// so the lateral mode is restored at the rate k_lateral v^2 / kp_theta for small k_lateral. In firmware mode the
// smooth saturation below bounds c_theta, lateral part included.
//
// Friction adaptation (an extension; the paper's closing section lists on-line adaptation as future work). With
// gamma_fr = gamma_mu = 0 (the default) the law uses the model's constant estimates, as published, and has no
// state. With either gain positive the controller state is x_c = (fr_hat, mu_hat), starting at the estimates, and
// (25) uses them. (5)-(7) are linear in (f_r, mu), so (21) reads e_dot = f_0 - Phi theta + G u with
// theta = (f_r, mu) and the regressor
//   Phi = [phi_x / m, 0; phi_Mf / J, phi_Mmu / J; 0, phi_y / m]      (rows e1, e2, e3; control/friction_adaptation.hpp).
// u of (25) with theta_hat turns (26) into y_dot = -K0 y + K Phi (theta_hat - theta), and the gradient law
//   theta_hat_dot = -Gamma Phi^T K^T y,   Gamma = diag(gamma_fr, gamma_mu),
// gives V = y^T y / 2 + theta_tilde^T Gamma^-1 theta_tilde / 2 the rate V_dot = -y^T K0 y <= 0 on the model (the
// internal dynamics eta stay as the paper's argument leaves them). theta_hat is projected onto
// [fr_min, fr_max] x [mu_min, mu_max] (the true coefficients must lie inside), and the adaptation freezes while
// the previous step's allocation limited u (act.saturated(): y then reflects the drives' shortfall, not friction),
// as in the substitute law. docs/iol-adaptation.md has the derivation and the measured effect.
#pragma once

#include <cstdint>

#include "config/config_error.hpp"
#include "config/param_table.hpp"
#include "control/controller_model.hpp"
#include "control/friction_adaptation.hpp"
#include "control/tracking_controller.hpp"
#include "math/rotation.hpp"
#include "model/friction.hpp"
#include "model/rigid_body_dynamics.hpp"

namespace skid::control {

enum class PointKinematics : std::uint8_t { kPaper = 0, kExact = 1 };

template <class S>
struct IolGains {
  math::Mat3<S> Kp = math::Mat3<S>::Identity();  ///< outer-loop gain of (15), symmetric positive definite [1/s]
  math::Mat2<S> K0 = math::Mat2<S>::Identity() * S(2);  ///< output dynamics (26), symmetric positive definite [1/s]
  S k11 = S(100);   ///< (42): > 0
  S k12 = S(1);     ///< (42): k21 = -k12
  S k22 = S(100);   ///< (42): > 0
  S alpha1 = S(1);  ///< (42)-(43): >= 0, alpha1 + alpha2 > 0
  S alpha2 = S(0.01);
  /// Smallest admissible |k11 k22 - k12 k21| (the bracket of (27)); below it the step reports
  /// kSingularGain. With the structure (42) the bracket is k11 k22 + k12^2 > 0 by construction.
  S det_min = S(1e-9);
  /// Heading correction per metre of lateral error and m/s of reference speed (the file comment) [1/m^2], >= 0.
  S k_lateral = S(0);
  PointKinematics kinematics = PointKinematics::kPaper;
  /// Outer-loop limits, applied only while the actuators are bounded (firmware mode, motor limits on): the
  /// largest position correction |Kp p~|_xy [m/s] and heading correction |Kp p~|_theta [rad/s] of (15).
  S correction_limit_mps = S(1);
  S correction_limit_radps = S(1);
  /// Friction adaptation (the file comment): gains of fr_hat and mu_hat (0 and 0: the constant estimates, no
  /// state) and the box they are projected onto.
  S gamma_fr = S(0);
  S gamma_mu = S(0);
  S fr_min = S(0.005);
  S fr_max = S(1);
  S mu_min = S(0.05);
  S mu_max = S(3);

  bool adaptive() const { return gamma_fr > S(0) || gamma_mu > S(0); }

  /// The file keys (controllers.iol.*), units and ranges.
  static constexpr const config::ParamTable& params();
  /// The table's ranges; Kp and K0 symmetric positive definite, alpha1 + alpha2 > 0, fr_max > fr_min,
  /// mu_max > mu_min.
  config::ConfigError check() const;

  template <class T>
  IolGains<T> cast() const {
    return {Kp.template cast<T>(), K0.template cast<T>(), T(k11), T(k12), T(k22), T(alpha1), T(alpha2), T(det_min),
            T(k_lateral), kinematics, T(correction_limit_mps), T(correction_limit_radps), T(gamma_fr), T(gamma_mu),
            T(fr_min), T(fr_max), T(mu_min), T(mu_max)};
  }
};

/// Entries of x_c while the IOL adapts.
inline constexpr int kIolFrHat = 0;
inline constexpr int kIolMuHat = 1;

template <class S>
bool is_symmetric_positive_definite(const Eigen::Matrix<S, 2, 2>& m) {
  return m(0, 1) == m(1, 0) && m(0, 0) > S(0) && m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0) > S(0);
}

template <class S>
bool is_symmetric_positive_definite(const Eigen::Matrix<S, 3, 3>& m) {
  if (m(0, 1) != m(1, 0) || m(0, 2) != m(2, 0) || m(1, 2) != m(2, 1)) return false;
  // Sylvester's criterion: leading principal minors positive.
  const S m1 = m(0, 0);
  const S m2 = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  const S m3 = m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) - m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
               m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
  return m1 > S(0) && m2 > S(0) && m3 > S(0);
}

inline constexpr const char* kPointKinematicsNames[] = {"paper", "exact"};

template <class S>
inline constexpr config::Param kIolParams[] = {
    config::matrix<&IolGains<S>::Kp>("Kp", "1/s", "(0, 1e4]", "outer-loop gain of (15)", false)
        .with_rule("symmetric positive definite"),
    config::matrix<&IolGains<S>::K0>("K0", "1/s", "(0, 1e4]", "output dynamics y_dot = -K0 y of (26)", false)
        .with_rule("symmetric positive definite"),
    config::number<&IolGains<S>::k11>("k11", "", "[1e-3, 1e6]", "k11 of K(t), (42)"),
    config::number<&IolGains<S>::k12>("k12", "", "[-1e6, 1e6]", "k12 of K(t), (42); k21 = -k12"),
    config::number<&IolGains<S>::k22>("k22", "", "[1e-3, 1e6]", "k22 of K(t), (42)"),
    config::number<&IolGains<S>::alpha1>("alpha1", "", "[0, 1e3]", "weight of omega_d^2 in phi of (43)")
        .with_rule("such that alpha1 + alpha2 > 0"),
    config::number<&IolGains<S>::alpha2>("alpha2", "", "[0, 1e3]", "weight of v_xd^2 in phi of (43)"),
    config::number<&IolGains<S>::det_min>("det_min", "", "[1e-12, 1]",
                                          "smallest |k11 k22 - k12 k21| accepted by (27); below it u = 0"),
    config::number<&IolGains<S>::k_lateral>(
        "k_lateral", "1/m^2", "[0, 1e3]",
        "lateral feedback: heading correction per m of lateral error of z and m/s of reference speed (0: (15) as "
        "published)"),
    config::choice<&IolGains<S>::kinematics>("kinematics", kPointKinematicsNames,
                                             "p_dot = R* v as (17) writes it (paper), or the exact velocity of z"),
    config::number<&IolGains<S>::correction_limit_mps>(
        "correction_limit_mps", "m/s", "[1e-3, 100]",
        "firmware mode with motor limits: smooth bound on the position correction |Kp p~| of (15)"),
    config::number<&IolGains<S>::correction_limit_radps>(
        "correction_limit_radps", "rad/s", "[1e-3, 100]",
        "firmware mode with motor limits: smooth bound on the heading correction of (15)"),
    config::number<&IolGains<S>::gamma_fr>("gamma_fr", "", "[0, 1e3]",
                                           "adaptation gain of fr_hat (0 with gamma_mu 0: constant estimates)"),
    config::number<&IolGains<S>::gamma_mu>("gamma_mu", "", "[0, 1e3]",
                                           "adaptation gain of mu_hat (0 with gamma_fr 0: constant estimates)"),
    config::number<&IolGains<S>::fr_min>("fr_min", "", "[0, 10]", "lower bound of the projection box of fr_hat"),
    config::number<&IolGains<S>::fr_max>("fr_max", "", "(0, 10]", "upper bound of fr_hat").with_rule("> fr_min"),
    config::number<&IolGains<S>::mu_min>("mu_min", "", "(0, 10]", "lower bound of mu_hat"),
    config::number<&IolGains<S>::mu_max>("mu_max", "", "(0, 10]", "upper bound of mu_hat").with_rule("> mu_min"),
};

template <class S>
inline constexpr config::ParamTable kIolTable{kIolParams<S>};

template <class S>
constexpr const config::ParamTable& IolGains<S>::params() {
  return kIolTable<S>;
}

template <class S>
config::ConfigError IolGains<S>::check() const {
  if (const config::ConfigError e = config::check_params(*this); !e.ok()) return e;
  if (!is_symmetric_positive_definite(Kp)) return config::rule_violation(params(), "Kp");
  if (!is_symmetric_positive_definite(K0)) return config::rule_violation(params(), "K0");
  if (!(alpha1 + alpha2 > S(0))) return config::rule_violation(params(), "alpha1");
  if (!(fr_max > fr_min)) return config::rule_violation(params(), "fr_max");
  if (!(mu_max > mu_min)) return config::rule_violation(params(), "mu_max");
  return {};
}

/// K(t) of (23) with the gain structure (42): k21 = -k12, k13 = alpha2 k21 vxd - alpha1 k11 omegad,
/// k23 = -alpha1 k21 omegad - alpha2 k22 vxd.
template <class S>
Eigen::Matrix<S, 2, 3> iol_output_gain(const IolGains<S>& g, S vxd, S wd) {
  const S k21 = -g.k12;
  Eigen::Matrix<S, 2, 3> K;
  K << g.k11, g.k12, g.alpha2 * k21 * vxd - g.alpha1 * g.k11 * wd,  // eq. (42)
      k21, g.k22, -g.alpha1 * k21 * wd - g.alpha2 * g.k22 * vxd;
  return K;
}

/// dK/dt given after Proposition 2 (only k13 and k23 vary).
template <class S>
Eigen::Matrix<S, 2, 3> iol_output_gain_rate(const IolGains<S>& g, S vxd_dot, S wd_dot) {
  const S k21 = -g.k12;
  Eigen::Matrix<S, 2, 3> K_dot;
  K_dot << S(0), S(0), g.alpha2 * k21 * vxd_dot - g.alpha1 * g.k11 * wd_dot,
      S(0), S(0), -g.alpha1 * k21 * wd_dot - g.alpha2 * g.k22 * vxd_dot;
  return K_dot;
}

/// Desired body velocity of the outer loop and its time derivative, with the quantities the inner loop needs.
template <class S>
struct OuterLoopOutput {
  math::Vec3<S> p_tilde;   ///< pose error (8)
  math::Vec3<S> vd;        ///< (vxd, vyd, omegad) of (15)
  math::Vec3<S> vd_dot;    ///< its time derivative
};

/// Bounds of the outer loop's correction Kp p~ (active only while the actuators are bounded).
template <class S>
struct OuterLoopLimits {
  bool active = false;
  S position_mps = S(1);   ///< L of the position part
  S heading_radps = S(1);  ///< L of the heading part
};

/// The smooth saturation sigma(c) = c / sqrt(1 + |c|^2 / L^2) of an N-vector (N = 2: the position part, radially;
/// N = 1: the heading) and its time derivative for c_dot:
///   sigma_dot = (c_dot - c (c . c_dot) / (L^2 + |c|^2)) / sqrt(1 + |c|^2 / L^2).
template <class S, int N>
void smooth_saturation(const Eigen::Matrix<S, N, 1>& c, const Eigen::Matrix<S, N, 1>& c_dot, S L,
                       Eigen::Matrix<S, N, 1>& sigma, Eigen::Matrix<S, N, 1>& sigma_dot) {
  const S c2 = c.squaredNorm();
  const S q = math::sqrt(S(1) + c2 / (L * L));
  sigma = c / q;
  sigma_dot = (c_dot - c * (c.dot(c_dot) / (L * L + c2))) / q;
}

/// Outer kinematic loop (15) and the derivative of v_d given below (18); k_lateral adds the lateral feedback to the
/// heading correction, and with active limits the correction passes through smooth_saturation() (the file comment).
template <class S>
OuterLoopOutput<S> iol_outer_loop(const model::VehicleParams<S>& vp, const math::Mat3<S>& Kp, PointKinematics kin,
                                  const trajectory::ReferenceSample<S>& ref, const model::StateVector<S>& x,
                                  const OuterLoopLimits<S>& limits = OuterLoopLimits<S>{}, S k_lateral = S(0)) {
  using model::kOmega;
  using model::kTheta;
  using model::kVx;
  using model::kVy;
  const S theta = x[kTheta];
  const S omega = x[kOmega];
  const S lateral_extra = kin == PointKinematics::kExact ? vp.d0_m * omega : S(0);

  OuterLoopOutput<S> o;
  o.p_tilde = model::point_pose(vp, x) - ref.p;                                  // eq. (8)
  const math::Mat3<S> Rs = math::rotation_star(theta);
  const math::Vec3<S> body_rate(x[kVx], x[kVy] + lateral_extra, omega);
  const math::Vec3<S> p_tilde_dot = Rs * body_rate - ref.dp;                     // (17) with the chosen kinematics
  math::Vec3<S> c = Kp * o.p_tilde;
  math::Vec3<S> c_dot = Kp * p_tilde_dot;
  if (k_lateral != S(0)) {  // the lateral feedback (the file comment); skipped at 0, so (15) is computed as before
    // l and l_dot: the lateral row of R*^T p~ in the robot's frame and of its derivative.
    const S lat = (Rs.transpose() * o.p_tilde)[1];
    const S lat_dot =
        (Rs.transpose() * p_tilde_dot + math::rotation_star_inverse_rate(theta, omega) * o.p_tilde)[1];
    const S thr = ref.p[2], wr = ref.dp[2];
    const S cr = math::cos(thr), sr = math::sin(thr);
    const S vr = cr * ref.dp[0] + sr * ref.dp[1];
    const S vr_dot = cr * ref.ddp[0] + sr * ref.ddp[1] + wr * (-sr * ref.dp[0] + cr * ref.dp[1]);
    c[2] += k_lateral * vr * lat;
    c_dot[2] += k_lateral * (vr_dot * lat + vr * lat_dot);
  }
  math::Vec3<S> rhs, rhs_dot;
  if (!limits.active) {
    rhs = ref.dp - c;
    rhs_dot = ref.ddp - c_dot;
  } else {
    // (15) with the correction c smoothly saturated, and the exact derivative of that expression.
    math::Vec2<S> sxy, sxy_dot;
    smooth_saturation<S, 2>(c.template head<2>(), c_dot.template head<2>(), limits.position_mps, sxy, sxy_dot);
    Eigen::Matrix<S, 1, 1> sth, sth_dot;
    smooth_saturation<S, 1>(c.template tail<1>(), c_dot.template tail<1>(), limits.heading_radps, sth, sth_dot);
    rhs << ref.dp[0] - sxy[0], ref.dp[1] - sxy[1], ref.dp[2] - sth[0];
    rhs_dot << ref.ddp[0] - sxy_dot[0], ref.ddp[1] - sxy_dot[1], ref.ddp[2] - sth_dot[0];
  }
  const math::Vec3<S> w = Rs.transpose() * rhs;                                  // eq. (15)
  const math::Vec3<S> w_dot = Rs.transpose() * rhs_dot                           // derivative of (15)
                              + math::rotation_star_inverse_rate(theta, omega) * rhs;
  o.vd = w;
  o.vd_dot = w_dot;
  if (kin == PointKinematics::kExact) {
    // (15) gives the body velocity of z, (vx, vy + d0 omega, omega); remove the d0 omega term.
    o.vd[1] -= vp.d0_m * w[2];
    o.vd_dot[1] -= vp.d0_m * w_dot[2];
  }
  return o;
}

template <class S>
class IolController final : public TrackingController<S> {
 public:
  using typename TrackingController<S>::State;

  IolController(const ControllerModel<S>& model, const IolGains<S>& gains) : model_(model), gains_(gains) {}

  ControllerKind kind() const override { return ControllerKind::kIol; }
  /// 0, or 2 while adapting: (fr_hat, mu_hat).
  int state_dim() const override { return gains_.adaptive() ? 2 : 0; }

  const IolGains<S>& gains() const { return gains_; }
  const ControllerModel<S>& model() const { return model_; }

  ControlOutput<S> evaluate(const trajectory::ReferenceSample<S>& ref, const model::StateVector<S>& x,
                            const State& xc, State* xc_dot) const override {
    return evaluate_actuated(ref, x, xc, xc_dot, Actuation<S>{});
  }

  /// (15), (20)-(25); while act.bounded the outer loop's correction is limited, and while adapting the friction
  /// estimates are x_c's (the file comment). The IOL has no state to condition.
  ControlOutput<S> evaluate_actuated(const trajectory::ReferenceSample<S>& ref, const model::StateVector<S>& x,
                                     const State& xc, State* xc_dot, const Actuation<S>& act) const override {
    using model::kOmega;
    using model::kVx;
    using model::kVy;
    if (xc_dot != nullptr) xc_dot->setZero();
    ControlOutput<S> out;
    const model::VehicleParams<S>& vp = model_.vehicle;
    const S m = vp.mass_kg;
    const S J = vp.inertia_kgm2;

    const OuterLoopLimits<S> limits{act.bounded, gains_.correction_limit_mps, gains_.correction_limit_radps};
    const OuterLoopOutput<S> ol = iol_outer_loop(vp, gains_.Kp, gains_.kinematics, ref, x, limits, gains_.k_lateral);
    const S vxd = ol.vd[0], vyd = ol.vd[1], wd = ol.vd[2];
    const S vxd_dot = ol.vd_dot[0], vyd_dot = ol.vd_dot[1], wd_dot = ol.vd_dot[2];
    const S vx = x[kVx], vy = x[kVy], w = x[kOmega];

    const math::Vec3<S> e(vx - vxd, w - wd, vy - vyd);  // eq. (16), ordered (e1, e2, e3)

    // Friction with the controller's estimates, eqs. (5)-(7): the model's, or the adapted ones.
    const bool adapt = gains_.adaptive();
    const S fr_hat = adapt ? xc[kIolFrHat] : model_.estimates.fr;
    const S mu_hat = adapt ? xc[kIolMuHat] : model_.estimates.mu;
    const model::FrictionRegressors<S> tanh_terms =
        model::friction_regressors(model::wheel_slip(vp, vx, vy, w), model_.estimates.beta);  // (3)
    const model::DissipativeForces<S> fr = model::dissipative_forces(vp, tanh_terms, mu_hat, fr_hat);

    // f(t, e) of (21), written with e + v_d = v.
    const math::Vec3<S> f(vy * w - fr.Rx_n / m - vxd_dot,
                          -fr.Mr_nm / J - wd_dot,
                          -vx * w - fr.Fy_n / m - vyd_dot);

    // K(t) of (23) with the structure (42), and its derivative.
    const Eigen::Matrix<S, 2, 3> K = iol_output_gain(gains_, vxd, wd);
    const Eigen::Matrix<S, 2, 3> K_dot = iol_output_gain_rate(gains_, vxd_dot, wd_dot);
    const S k11 = gains_.k11, k12 = gains_.k12, k22 = gains_.k22, k21 = -gains_.k12;

    const math::Vec2<S> y = K * e;  // eq. (22)

    // K G of (24) with G of (21); its determinant is the invertibility condition (27).
    const S bracket = k11 * k22 - k12 * k21;
    const S det_kg = bracket / (m * J);  // eq. (27)
    out.e = e;
    out.y = y;
    out.eta = e[2];  // eta = e3, eq. (28)-(29)
    out.det_kg = det_kg;

    if (!(math::abs(bracket) >= gains_.det_min)) {
      out.u.setZero();
      out.status = ControlStatus::kSingularGain;
      return out;
    }
    // (K G)^{-1} in closed form.
    math::Mat2<S> KG_inv;
    KG_inv << k22 / J, -k12 / J, -k21 / m, k11 / m;
    KG_inv /= det_kg;
    out.u = KG_inv * (-K * f - K_dot * e - gains_.K0 * y);  // eq. (25)

    if (!math::isfinite(out.u[0]) || !math::isfinite(out.u[1])) {
      out.u.setZero();
      out.status = ControlStatus::kNonFinite;
      return out;
    }
    if (adapt && xc_dot != nullptr && !act.saturated()) {
      // theta_hat_dot = -Gamma Phi^T K^T y (the file comment), projected; frozen while the drives limited u.
      const FrictionRegressorSplit<S> phi = split_friction_regressors(vp, tanh_terms);
      const math::Vec3<S> Kty = K.transpose() * y;
      S fr_dot = -gains_.gamma_fr * (Kty[0] * phi.phi_x / m + Kty[1] * phi.phi_Mf / J);
      S mu_dot = -gains_.gamma_mu * (Kty[1] * phi.phi_Mmu / J + Kty[2] * phi.phi_y / m);
      fr_dot = project_rate(fr_hat, fr_dot, gains_.fr_min, gains_.fr_max);
      mu_dot = project_rate(mu_hat, mu_dot, gains_.mu_min, gains_.mu_max);
      if (math::isfinite(fr_dot) && math::isfinite(mu_dot)) {
        (*xc_dot)[kIolFrHat] = fr_dot;
        (*xc_dot)[kIolMuHat] = mu_dot;
      }
    }
    return out;
  }

  /// While adapting: clamps (fr_hat, mu_hat) into the box.
  void project(State& xc) const override {
    if (!gains_.adaptive()) return;
    xc[kIolFrHat] = math::clamp(xc[kIolFrHat], gains_.fr_min, gains_.fr_max);
    xc[kIolMuHat] = math::clamp(xc[kIolMuHat], gains_.mu_min, gains_.mu_max);
  }

  /// While adapting: the model's estimates (fr_hat, mu_hat), clamped into the box; else zero (no state).
  State initial_state(const trajectory::ReferenceSample<S>& /*ref*/, const model::StateVector<S>& /*x*/) const override {
    State xc = State::Zero();
    if (!gains_.adaptive()) return xc;
    xc[kIolFrHat] = model_.estimates.fr;
    xc[kIolMuHat] = model_.estimates.mu;
    project(xc);
    return xc;
  }

 private:
  ControllerModel<S> model_;
  IolGains<S> gains_;
};

}  // namespace skid::control
