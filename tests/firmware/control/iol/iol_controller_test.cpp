// The IOL controller's algebra: the gain structure (42) and the zero dynamics (43)/(46), the output
// dynamics (26) against the vehicle model (4), the outer loop's v_d_dot against finite differences.
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/LU>

#include "control/iol_controller.hpp"
#include "model/rigid_body_dynamics.hpp"
#include "trajectory/polynomial_trajectory.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;
using control::IolGains;
using control::PointKinematics;

namespace {
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

model::StateVector<double> state(double X, double Y, double th, double vx, double vy, double w) {
  model::StateVector<double> x;
  x << X, Y, th, vx, vy, w;
  return x;
}

trajectory::ReferenceSample<double> ref_at(double t) {
  trajectory::PolynomialTrajectory<double> traj;
  traj.init(trajectory::PolynomialConfig<double>{});  // paper 4.2
  return traj.sample(t);
}

/// Gains with every term of (42) active and the exact point kinematics, under which (26) holds exactly.
IolGains<double> exact_gains(double gamma_fr = 0, double gamma_mu = 0) {
  IolGains<double> g;
  g.Kp = Eigen::Vector3d(40, 30, 20).asDiagonal();
  g.K0 << 40, 5, 5, 30;
  g.k11 = 100;
  g.k12 = -10;
  g.k22 = 80;
  g.alpha1 = 2;
  g.alpha2 = 0.3;
  g.kinematics = PointKinematics::kExact;
  g.gamma_fr = gamma_fr;
  g.gamma_mu = gamma_mu;
  return g;
}

/// y_dot of (22) under the controller's output `out` at (ref, x), computed from the vehicle model (4) with the
/// coefficients `truth` - not from the controller's f of (21).
Eigen::Vector2d output_rate_on_vehicle(const control::IolController<double>& ctrl,
                                       const model::FrictionCoefficients<double>& truth,
                                       const trajectory::ReferenceSample<double>& ref, const model::StateVector<double>& x,
                                       const control::ControlOutput<double>& out) {
  const IolGains<double>& g = ctrl.gains();
  const model::VehicleParams<double>& vp = ctrl.model().vehicle;
  const auto xdot = model::state_derivative(vp, truth, x, out.u[0], out.u[1]);
  const auto ol = control::iol_outer_loop(vp, g.Kp, g.kinematics, ref, x);
  const Eigen::Vector3d e_dot(xdot[model::kVx] - ol.vd_dot[0], xdot[model::kOmega] - ol.vd_dot[2],
                              xdot[model::kVy] - ol.vd_dot[1]);
  return control::iol_output_gain_rate(g, ol.vd_dot[0], ol.vd_dot[2]) * out.e +
         control::iol_output_gain(g, ol.vd[0], ol.vd[2]) * e_dot;
}

}  // namespace

TEST_GROUP(IolZeroDynamics){};

// Proposition 1: with (42) the zero dynamics linearised at eta = 0 is eta_dot = -phi eta with
// phi = alpha1 omegad^2 + alpha2 vxd^2 (43). The coefficient is computed here independently from a
// numerical inverse of H (30) and a central difference of the internal dynamics (34) on y = 0.
TEST(IolZeroDynamics, LinearisedRateIsMinusPhiForRandomGains) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> pos(0.1, 200.0), any(-50.0, 50.0), alpha(0.0, 5.0), vel(-5.0, 5.0);
  for (int trial = 0; trial < 200; ++trial) {
    IolGains<double> g;
    g.k11 = pos(rng);
    g.k22 = pos(rng);
    g.k12 = any(rng);
    g.alpha1 = alpha(rng);
    g.alpha2 = alpha(rng);
    const double vxd = vel(rng), wd = vel(rng);
    const Eigen::Matrix<double, 2, 3> K = control::iol_output_gain(g, vxd, wd);
    Eigen::Matrix3d H;
    H << 0, 0, 1, K.row(0), K.row(1);
    const Eigen::Matrix3d Hinv = H.inverse();
    // Internal dynamics (33) without the constant disturbance d0 of (40): f(eta) on y = 0.
    auto f = [&](double eta) {
      const Eigen::Vector3d e = Hinv * Eigen::Vector3d(eta, 0, 0);  // (e1, e2, e3)
      return -e[0] * e[1] - vxd * e[1] - wd * e[0];
    };
    const double h = 1e-6;
    const double rate = (f(h) - f(-h)) / (2 * h);
    const double phi = g.alpha1 * wd * wd + g.alpha2 * vxd * vxd;
    DOUBLES_EQUAL(-phi, rate, 1e-6 * (1 + phi));
  }
}

TEST(IolZeroDynamics, WithoutTheStructureTheRateIsNotMinusPhi) {
  // A K that violates (42) (k13 = 0) gives another rate: the check above can fail.
  IolGains<double> g;
  const double vxd = 1.5, wd = 0.7;
  Eigen::Matrix<double, 2, 3> K = control::iol_output_gain(g, vxd, wd);
  K(0, 2) = 0.0;
  Eigen::Matrix3d H;
  H << 0, 0, 1, K.row(0), K.row(1);
  const Eigen::Vector3d c = H.inverse().col(0);
  const double rate = -(vxd * c[1] + wd * c[0]);
  const double phi = g.alpha1 * wd * wd + g.alpha2 * vxd * vxd;
  CHECK(std::fabs(rate + phi) > 0.1);
}

TEST_GROUP(IolOutputDynamics){};

// (24)-(26): with the controller's model equal to the vehicle and the exact point kinematics, the output's
// derivative computed from the vehicle model (4) - not from the controller's f of (21) - is -K0 y.
TEST(IolOutputDynamics, OutputDerivativeFromTheVehicleModelIsMinusK0y) {
  const IolGains<double> g = exact_gains();
  const control::ControllerModel<double> cm{};
  const control::IolController<double> ctrl(cm, g);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const double t = 2.0 + 10.0 * (u(rng) + 1.0);
    const auto ref = ref_at(t);
    const auto x = state(ref.p[0] + u(rng), ref.p[1] + u(rng), ref.p[2] + 0.3 * u(rng), 2 + u(rng), 0.3 * u(rng), u(rng));
    const auto out = ctrl.evaluate(ref, x, control::ControllerStateVector<double>::Zero(), nullptr);
    CHECK(out.status == control::ControlStatus::kOk);
    const Eigen::Vector2d y_dot = output_rate_on_vehicle(ctrl, cm.estimates, ref, x, out);
    const Eigen::Vector2d expected = -g.K0 * out.y;
    DOUBLES_EQUAL(expected[0], y_dot[0], 1e-8 * (1 + expected.norm()));
    DOUBLES_EQUAL(expected[1], y_dot[1], 1e-8 * (1 + expected.norm()));
  }
}

TEST_GROUP(IolOuterLoop){};

// v_d_dot of the outer loop against a central difference of v_d along the vehicle's true motion.
TEST(IolOuterLoop, DesiredVelocityRateMatchesFiniteDifferenceWithExactKinematics) {
  const model::VehicleParams<double> vp;
  const Eigen::Matrix3d Kp = Eigen::Vector3d(4, 3, 2).asDiagonal();
  const auto x0 = state(0.5, -0.2, 0.3, 2.0, 0.4, -0.8);
  const double t0 = 3.0, h = 1e-5;
  const model::FrictionCoefficients<double> c{};
  auto vd_at = [&](double dt) {
    // Move the state along its own kinematics (1) (the velocities' change does not enter v_d).
    model::StateVector<double> x = x0;
    const auto d = model::state_derivative(vp, c, x0, 0.0, 0.0);
    for (int i = 0; i < 3; ++i) x[i] += dt * d[i] + 0.0;
    return control::iol_outer_loop(vp, Kp, PointKinematics::kExact, ref_at(t0 + dt), x).vd;
  };
  const auto ol = control::iol_outer_loop(vp, Kp, PointKinematics::kExact, ref_at(t0), x0);
  const Eigen::Vector3d fd = (vd_at(h) - vd_at(-h)) / (2 * h);
  for (int i = 0; i < 3; ++i) DOUBLES_EQUAL(fd[i], ol.vd_dot[i], 1e-5);
}

// The lateral feedback: omega_d moves by -k_lateral v_r l (hand-computed from the pose error and the reference's
// velocity), and v_d_dot stays the derivative of v_d, with the limits off and on (smooth saturation of the whole
// correction).
TEST(IolOuterLoop, LateralFeedbackTurnsTowardsThePathAndKeepsTheExactRate) {
  const model::VehicleParams<double> vp;
  const Eigen::Matrix3d Kp = Eigen::Vector3d(4, 3, 2).asDiagonal();
  const auto x0 = state(0.5, -0.2, 0.3, 2.0, 0.4, -0.8);
  const double t0 = 3.0, h = 1e-5, k_lateral = 3;
  const model::FrictionCoefficients<double> c{};
  for (const bool limited : {false, true}) {
    const control::OuterLoopLimits<double> limits{limited, 0.4, 0.3};
    auto vd_at = [&](double dt) {
      model::StateVector<double> x = x0;
      const auto d = model::state_derivative(vp, c, x0, 0.0, 0.0);
      for (int i = 0; i < 3; ++i) x[i] += dt * d[i];
      return control::iol_outer_loop(vp, Kp, PointKinematics::kExact, ref_at(t0 + dt), x, limits, k_lateral).vd;
    };
    const auto ol = control::iol_outer_loop(vp, Kp, PointKinematics::kExact, ref_at(t0), x0, limits, k_lateral);
    const Eigen::Vector3d fd = (vd_at(h) - vd_at(-h)) / (2 * h);
    for (int i = 0; i < 3; ++i) DOUBLES_EQUAL(fd[i], ol.vd_dot[i], 1e-5);
    if (!limited) {
      const auto ref = ref_at(t0);
      const double thr = ref.p[2], th = x0[model::kTheta];
      const Eigen::Vector3d pt = model::point_pose(vp, x0) - ref.p;
      const double l = -std::sin(th) * pt[0] + std::cos(th) * pt[1];  // in the robot's frame
      const double vr = std::cos(thr) * ref.dp[0] + std::sin(thr) * ref.dp[1];
      const auto plain = control::iol_outer_loop(vp, Kp, PointKinematics::kExact, ref, x0);
      DOUBLES_EQUAL(-k_lateral * vr * l, ol.vd[2] - plain.vd[2], 1e-12);
      CHECK(std::fabs(k_lateral * vr * l) > 1e-2);
    }
  }
}

TEST(IolOuterLoop, PaperKinematicsMissTheD0OmegaTerm) {
  // The paper's (17) treats z as moving with R*(theta) v; its v_d_dot then differs from the true rate by
  // Kp R*^T (0, d0 omega, 0)-type terms: nonzero whenever omega != 0.
  const model::VehicleParams<double> vp;
  const Eigen::Matrix3d Kp = Eigen::Vector3d(4, 3, 2).asDiagonal();
  const auto x0 = state(0.5, -0.2, 0.3, 2.0, 0.4, -0.8);
  const auto exact = control::iol_outer_loop(vp, Kp, PointKinematics::kExact, ref_at(3.0), x0);
  const auto paper = control::iol_outer_loop(vp, Kp, PointKinematics::kPaper, ref_at(3.0), x0);
  // Exact: p_tilde_dot has an extra R(theta)(0, d0 omega); the y-gain 3 multiplies it.
  const Eigen::Vector3d extra = Kp * (math::rotation_star(0.3) * Eigen::Vector3d(0, vp.d0_m * -0.8, 0));
  const Eigen::Vector3d diff_w = math::rotation_star(0.3).transpose() * extra;
  // paper w_dot - exact w_dot = + R*^T Kp (extra); compare on the rows unaffected by the vy shift.
  DOUBLES_EQUAL(diff_w[0], paper.vd_dot[0] - exact.vd_dot[0], 1e-12);
  DOUBLES_EQUAL(diff_w[2], paper.vd_dot[2] - exact.vd_dot[2], 1e-12);
  CHECK(std::fabs(diff_w[0]) + std::fabs(diff_w[2]) > 1e-3);
}

TEST_GROUP(IolStatus){};

TEST(IolStatus, DeterminantBelowThresholdIsReportedAndForcesZero) {
  IolGains<double> g;
  g.det_min = 1e9;  // bracket k11 k22 + k12^2 = 10001 for the defaults
  const control::IolController<double> ctrl(control::ControllerModel<double>{}, g);
  const auto out = ctrl.evaluate(ref_at(1.0), state(0, 0, 0, 1, 0, 0), control::ControllerStateVector<double>::Zero(), nullptr);
  CHECK(out.status == control::ControlStatus::kSingularGain);
  DOUBLES_EQUAL(0.0, out.u.norm(), 0.0);
  DOUBLES_EQUAL(10001.0 / (116.0 * 20.0), out.det_kg, 1e-12);  // (27)
}

TEST(IolStatus, NonFiniteStateGivesZeroForces) {
  const control::IolController<double> ctrl(control::ControllerModel<double>{}, IolGains<double>{});
  const auto out = ctrl.evaluate(ref_at(1.0), state(0, 0, 0, kNan, 0, 0), control::ControllerStateVector<double>::Zero(), nullptr);
  CHECK(out.status == control::ControlStatus::kNonFinite);
  DOUBLES_EQUAL(0.0, out.u.norm(), 0.0);
}

TEST(IolStatus, ConfigRejectionsNameTheField) {
  IolGains<double> g;
  g.k11 = -1;
  STRCMP_EQUAL("k11", g.check().field);
  g = IolGains<double>{};
  g.K0(0, 1) = 1.0;  // not symmetric
  STRCMP_EQUAL("K0", g.check().field);
  g = IolGains<double>{};
  g.alpha1 = 0;
  g.alpha2 = 0;
  STRCMP_EQUAL("alpha1", g.check().field);
  CHECK(IolGains<double>{}.check().ok());
}

TEST(IolStatus, FloatAgreesWithDouble) {
  const IolGains<double> g;
  const control::IolController<double> cd(control::ControllerModel<double>{}, g);
  const control::IolController<float> cf(control::ControllerModel<double>{}.cast<float>(), g.cast<float>());
  const auto ref = ref_at(4.0);
  const auto x = state(ref.p[0] - 0.2, ref.p[1] + 0.1, ref.p[2] + 0.05, 3.0, 0.1, 0.2);
  const auto od = cd.evaluate(ref, x, control::ControllerStateVector<double>::Zero(), nullptr);
  trajectory::ReferenceSample<float> rf{ref.p.cast<float>(), ref.dp.cast<float>(), ref.ddp.cast<float>(),
                                        ref.dddz.cast<float>()};
  const auto of = cf.evaluate(rf, x.cast<float>(), control::ControllerStateVector<float>::Zero(), nullptr);
  DOUBLES_EQUAL(od.u[0], static_cast<double>(of.u[0]), 1e-3 * (1 + std::fabs(od.u[0])));
  DOUBLES_EQUAL(od.u[1], static_cast<double>(of.u[1]), 1e-3 * (1 + std::fabs(od.u[1])));
}

TEST_GROUP(IolAdaptation){};

namespace {

/// V_dot = y^T y_dot + theta_tilde^T Gamma^-1 theta_hat_dot with y_dot computed from the vehicle model (4) with the
/// true coefficients (not from the controller's regressor), theta_hat from x_c.
struct LyapunovRate {
  double v_dot;
  double minus_yK0y;
};

LyapunovRate lyapunov_rate(const control::IolController<double>& ctrl, const model::FrictionCoefficients<double>& truth,
                           const trajectory::ReferenceSample<double>& ref, const model::StateVector<double>& x,
                           const control::ControllerStateVector<double>& xc) {
  const IolGains<double>& g = ctrl.gains();
  control::ControllerStateVector<double> xc_dot;
  const auto out = ctrl.evaluate(ref, x, xc, &xc_dot);
  CHECK(out.status == control::ControlStatus::kOk);
  double v_dot = out.y.dot(output_rate_on_vehicle(ctrl, truth, ref, x, out));
  if (g.gamma_fr > 0) v_dot += (xc[control::kIolFrHat] - truth.fr) * xc_dot[control::kIolFrHat] / g.gamma_fr;
  if (g.gamma_mu > 0) v_dot += (xc[control::kIolMuHat] - truth.mu) * xc_dot[control::kIolMuHat] / g.gamma_mu;
  return {v_dot, -out.y.dot(g.K0 * out.y)};
}

}  // namespace

// The adaptation law's Lyapunov rate: on the vehicle model with coefficients the controller does not know,
// V = y^T y / 2 + theta_tilde^T Gamma^-1 theta_tilde / 2 has V_dot = -y^T K0 y exactly (iol_controller.hpp), for
// random states, estimates and adaptation gains.
TEST(IolAdaptation, LyapunovRateIsMinusYK0yOnTheModelWithOtherFriction) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0), mu(0.2, 1.2), fr(0.02, 0.3), lg(-6.0, -3.0);
  for (int trial = 0; trial < 100; ++trial) {
    const control::IolController<double> ctrl(control::ControllerModel<double>{},
                                              exact_gains(std::pow(10.0, lg(rng)), std::pow(10.0, lg(rng))));
    const model::FrictionCoefficients<double> truth{mu(rng), fr(rng), 100.0};
    control::ControllerStateVector<double> xc = control::ControllerStateVector<double>::Zero();
    xc[control::kIolFrHat] = fr(rng);
    xc[control::kIolMuHat] = mu(rng);
    const double t = 2.0 + 10.0 * (u(rng) + 1.0);
    const auto ref = ref_at(t);
    const auto x = state(ref.p[0] + u(rng), ref.p[1] + u(rng), ref.p[2] + 0.3 * u(rng), 2 + u(rng), 0.3 * u(rng), u(rng));
    const LyapunovRate r = lyapunov_rate(ctrl, truth, ref, x, xc);
    DOUBLES_EQUAL(r.minus_yK0y, r.v_dot, 1e-7 * (1 + std::fabs(r.minus_yK0y)));
  }
}

// The same relation fails without adaptation (theta_hat frozen at wrong values): the cross term y^T K Phi theta_tilde
// is what the law cancels, so the check above can fail.
TEST(IolAdaptation, WithoutAdaptationTheFrictionErrorBreaksTheRate) {
  const control::IolController<double> fixed(control::ControllerModel<double>{}, exact_gains(0, 0));
  const model::FrictionCoefficients<double> truth{0.4, 0.2, 100.0};  // the model's estimates: mu 0.9, fr 0.1
  const auto ref = ref_at(6.0);
  // near the desired velocity, where y is small and the friction error dominates y_dot
  auto x = state(ref.p[0] + 0.03, ref.p[1] - 0.02, ref.p[2] + 0.01, 0, 0, 0);
  const auto ol = control::iol_outer_loop(fixed.model().vehicle, fixed.gains().Kp, fixed.gains().kinematics, ref, x);
  x[model::kVx] = ol.vd[0] + 0.05;
  x[model::kVy] = ol.vd[1] + 0.02;
  x[model::kOmega] = ol.vd[2] + 0.03;
  const LyapunovRate r = lyapunov_rate(fixed, truth, ref, x, control::ControllerStateVector<double>::Zero());
  CHECK(std::fabs(r.v_dot - r.minus_yK0y) > 0.5 * std::fabs(r.minus_yK0y));
}

// With both gains zero the law has no state and is the published one; with a gain the state starts at the model's
// estimates, clamped into the box, and stays in it.
TEST(IolAdaptation, StateStartsAtTheEstimatesAndIsProjectedOntoTheBox) {
  control::ControllerModel<double> cm{};
  cm.estimates.mu = 5.0;  // beyond mu_max = 3
  cm.estimates.fr = 0.1;
  const control::IolController<double> fixed(cm, exact_gains(0, 0));
  LONGS_EQUAL(0, fixed.state_dim());
  const control::IolController<double> ctrl(cm, exact_gains(0, 1e-5));
  LONGS_EQUAL(2, ctrl.state_dim());
  const auto xc0 = ctrl.initial_state(ref_at(0.0), state(0, 0, 0, 1, 0, 0));
  DOUBLES_EQUAL(0.1, xc0[control::kIolFrHat], 0.0);
  DOUBLES_EQUAL(3.0, xc0[control::kIolMuHat], 0.0);
  control::ControllerStateVector<double> xc = control::ControllerStateVector<double>::Zero();
  xc[control::kIolFrHat] = -1.0;
  xc[control::kIolMuHat] = 0.5;
  ctrl.project(xc);
  DOUBLES_EQUAL(0.005, xc[control::kIolFrHat], 0.0);
  DOUBLES_EQUAL(0.5, xc[control::kIolMuHat], 0.0);
}

// On a face of the box the outward rate is removed; while the previous step's allocation limited u the adaptation
// is frozen.
TEST(IolAdaptation, RateStopsAtTheBoxAndFreezesUnderSaturation) {
  const control::IolController<double> ctrl(control::ControllerModel<double>{}, exact_gains(1e-4, 1e-4));
  const auto ref = ref_at(6.0);
  const auto x = state(ref.p[0] + 0.3, ref.p[1] - 0.2, ref.p[2] + 0.1, 2.5, 0.2, 0.4);
  control::ControllerStateVector<double> xc = ctrl.initial_state(ref, x), rate;
  ctrl.evaluate(ref, x, xc, &rate);
  const double mu_rate = rate[control::kIolMuHat];
  CHECK(mu_rate != 0.0);
  // the face the rate points to
  xc[control::kIolMuHat] = mu_rate > 0 ? ctrl.gains().mu_max : ctrl.gains().mu_min;
  ctrl.evaluate(ref, x, xc, &rate);
  DOUBLES_EQUAL(0.0, rate[control::kIolMuHat], 0.0);
  // saturated: no adaptation at all, the output unchanged
  xc = ctrl.initial_state(ref, x);
  control::Actuation<double> act;
  act.valid = true;
  act.limits.F2_left = true;
  const auto free_out = ctrl.evaluate(ref, x, xc, &rate);
  const auto sat_out = ctrl.evaluate_actuated(ref, x, xc, &rate, act);
  DOUBLES_EQUAL(0.0, rate.norm(), 0.0);
  DOUBLES_EQUAL(free_out.u[0], sat_out.u[0], 0.0);
  DOUBLES_EQUAL(free_out.u[1], sat_out.u[1], 0.0);
}

TEST(IolAdaptation, ConfigRejectsAnEmptyBoxNamingTheKey) {
  IolGains<double> g;
  g.fr_max = g.fr_min;
  STRCMP_EQUAL("fr_max", g.check().field);
  g = IolGains<double>{};
  g.mu_min = 2;
  g.mu_max = 1;
  STRCMP_EQUAL("mu_max", g.check().field);
  g = IolGains<double>{};
  g.gamma_mu = -1;
  STRCMP_EQUAL("gamma_mu", g.check().field);
}
