// Substitute backstepping law at a hand-computed state, its check(), projection, initial state and
// the float instantiation.
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include "control/backstepping_controller.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using skid::control::BacksteppingController;
using skid::control::BacksteppingGains;
using skid::config::ConfigError;
using skid::control::ControllerKind;
using skid::control::ControllerModel;
using skid::control::ControlOutput;
using skid::control::ControlStatus;
using skid::trajectory::ReferenceSample;
using StateD = skid::model::StateVector<double>;
using XcD = skid::control::ControllerStateVector<double>;

const double kSqrt3 = std::numbers::sqrt3;

// Hand state: X = 1, Y = 2, th = pi/2, vx = 1, omega = 1, vy = -d0 omega = -0.18 (on the constraint).
StateD hand_state() {
  StateD x;
  x << 1.0, 2.0, std::numbers::pi / 2.0, 1.0, -0.18, 1.0;
  return x;
}

// Reference: z_r = (1.1, 2.38), th_r = 2 pi/3 (heading error pi/6), forward speed 1.2 along th_r,
// z_r'' = (0.3, -0.4), th_r' = 0.5, th_r'' = 0.2.
ReferenceSample<double> hand_reference() {
  ReferenceSample<double> r;
  r.p << 1.1, 2.38, 2.0 * std::numbers::pi / 3.0;
  r.dp << -0.6, 0.6 * kSqrt3, 0.5;
  r.ddp << 0.3, -0.4, 0.2;
  r.dddz << 0.0, 0.0;
  return r;
}

XcD xc_of(double fr_hat, double mu_hat) {
  XcD xc = XcD::Zero();
  xc[0] = fr_hat;
  xc[1] = mu_hat;
  return xc;
}

ReferenceSample<float> to_float(const ReferenceSample<double>& d) {
  ReferenceSample<float> r;
  r.p = d.p.cast<float>();
  r.dp = d.dp.cast<float>();
  r.ddp = d.ddp.cast<float>();
  r.dddz = d.dddz.cast<float>();
  return r;
}

bool field_is(const ConfigError& e, const char* name) { return e.field != nullptr && std::strcmp(e.field, name) == 0; }

}  // namespace

TEST_GROUP(BacksteppingLaw){};

TEST(BacksteppingLaw, InterfaceAndDescription) {
  const BacksteppingController<double> ctl(ControllerModel<double>{}, BacksteppingGains<double>{});
  CHECK(ctl.kind() == ControllerKind::kBackstepping);
  LONGS_EQUAL(2, ctl.state_dim());
  CHECK(std::strstr(BacksteppingController<double>::kDescription, "SUBSTITUTE") != nullptr);
}

// Hand computation with the default (paper) gains kx=3, ky=15.8, kth=7.95, kv=1, gamma_fr=5e-4,
// kw=5, gamma_mu=4.05 and fr_hat = 0.1, mu_hat = 0.9, beta_hat = 100:
//   z = (1, 2.18); z_r - z = (0.1, 0.2); R(pi/2)^T (0.1, 0.2) = (0.2, -0.1) = (ex, ey); eth = pi/6
//   v_r = 1.2, v_r' = (-1/2)(0.3) + (sqrt3/2)(-0.4) + 0.5*0 = -0.15 - 0.2 sqrt3
//   e' = R^T z_r' - (vx, 0) + omega (ey, -ex) = (0.6 sqrt3 - 1.1, 0.6 - 0.2) ; eth' = 0.5 - 1 = -0.5
//   v_c = 1.2 (sqrt3/2) + 3*0.2 = 0.6 sqrt3 + 0.6
//   omega_c = 0.5 + 1.2 (15.8*(-0.1) + 7.95*0.5) = 0.5 + 1.2*2.395 = 3.374
//   v_c' = v_r' (sqrt3/2) - 1.2*0.5*(-0.5) + 3 (0.6 sqrt3 - 1.1)
//   omega_c' = 0.2 + v_r' 2.395 + 1.2 (15.8*0.4 + 7.95 (sqrt3/2)(-0.5))
// Slip velocities vx1 = 0.685, vx2 = 1.315, vy1 = 0.19, vy3 = -0.73: every |beta v| >= 19, all tanh = +-1:
//   phi_x = mg, phi_Mf = 0, phi_y = mg (b - a)/(a + b), phi_Mmu = 2 a b mg/(a + b)
TEST(BacksteppingLaw, HandComputedOutput) {
  const BacksteppingController<double> ctl(ControllerModel<double>{}, BacksteppingGains<double>{});
  XcD xc_dot = XcD::Constant(42.0);
  const ControlOutput<double> out = ctl.evaluate(hand_reference(), hand_state(), xc_of(0.1, 0.9), &xc_dot);

  const double m = 116.0, mg = 116.0 * 9.81, a = 0.37, b = 0.55, d0 = 0.18, M = 20.0 + 116.0 * d0 * d0;
  const double ex = 0.2, eth_s = 0.5, eth_c = kSqrt3 / 2.0;
  const double v_r = 1.2, v_r_dot = -0.15 - 0.2 * kSqrt3;
  const double ex_dot = 0.6 * kSqrt3 - 1.1, ey_dot = 0.4, eth_dot = -0.5;
  const double v_c = 0.6 * kSqrt3 + 0.6, omega_c = 3.374;
  const double v_c_dot = v_r_dot * eth_c - v_r * eth_s * eth_dot + 3.0 * ex_dot;
  const double omega_c_dot = 0.2 + v_r_dot * 2.395 + v_r * (15.8 * ey_dot + 7.95 * eth_c * eth_dot);
  const double ev = 1.0 - v_c, ew = 1.0 - omega_c;
  const double phi_x = mg, phi_y = mg * (b - a) / (a + b), phi_Mmu = 2.0 * a * b * mg / (a + b);
  const double F1 = m * (v_c_dot + 0.18 * 1.0 - 1.0 * ev + ex) + 0.1 * phi_x;  // - vy omega = +0.18
  const double F2 = M * (omega_c_dot - 5.0 * ew + eth_s / 15.8) - m * d0 * 1.0 * 1.0 + 0.9 * (phi_Mmu - d0 * phi_y);
  const double fr_dot = -0.0005 * (ev * phi_x / m);
  const double mu_dot = -4.05 * ew * (phi_Mmu - d0 * phi_y) / M;

  CHECK(out.status == ControlStatus::kOk);
  DOUBLES_EQUAL(F1, out.u[0], 1e-9 * std::abs(F1));
  DOUBLES_EQUAL(F2, out.u[1], 1e-9 * std::abs(F2));
  DOUBLES_EQUAL(ev, out.e[0], 1e-12);
  DOUBLES_EQUAL(ew, out.e[1], 1e-12);
  DOUBLES_EQUAL(0.0, out.e[2], 1e-15);  // on the constraint: no sideways slip of z
  CHECK(std::isnan(out.y[0]) && std::isnan(out.y[1]) && std::isnan(out.eta) && std::isnan(out.det_kg));
  DOUBLES_EQUAL(fr_dot, xc_dot[0], 1e-12);
  DOUBLES_EQUAL(mu_dot, xc_dot[1], 1e-9 * std::abs(mu_dot));
  DOUBLES_EQUAL(0.0, xc_dot[2], 0.0);
  DOUBLES_EQUAL(0.0, xc_dot[3], 0.0);
  // ev < 0 (slower than commanded) and phi_x > 0 (moving forward): the law raises fr_hat.
  CHECK(xc_dot[0] > 0.0);
}

// The kinematic layer's derivatives are the time derivatives of v_c, omega_c: central differences
// along the exact motion of the state and reference (off the constraint, inconsistent reference).
TEST(BacksteppingLaw, VirtualControlDerivativesMatchFiniteDifferences) {
  const skid::model::VehicleParams<double> vp;
  const BacksteppingGains<double> g;
  ReferenceSample<double> r0 = hand_reference();
  r0.dp[0] += 0.07;  // reference not tangent to th_r: exercises the full projection derivative
  const StateD x0 = [] {
    StateD x;
    x << 0.3, -0.2, 0.4, 0.8, 0.05, -0.3;  // vy + d0 omega = -0.004: off the constraint
    return x;
  }();
  // Constant body accelerations; the state and reference move along smooth curves in time.
  auto state_at = [&](double t) {
    StateD x = x0;
    const double vx_dot = 0.3, vy_dot = -0.1, w_dot = 0.2;
    x[5] = x0[5] + w_dot * t;
    x[2] = x0[2] + x0[5] * t + 0.5 * w_dot * t * t;
    x[3] = x0[3] + vx_dot * t;
    x[4] = x0[4] + vy_dot * t;
    return x;
  };
  // Position by Simpson integration of (1) over [0, t] (exact to O(t^5), ample for t ~ 1e-4).
  auto integrate_pos = [&](double t) {
    auto rate = [&](double s) {
      const StateD x = state_at(s);
      return Eigen::Vector2d(std::cos(x[2]) * x[3] - std::sin(x[2]) * x[4],
                             std::sin(x[2]) * x[3] + std::cos(x[2]) * x[4]);
    };
    const Eigen::Vector2d d = t / 6.0 * (rate(0) + 4.0 * rate(t / 2) + rate(t));
    StateD x = state_at(t);
    x[0] = x0[0] + d[0];
    x[1] = x0[1] + d[1];
    return x;
  };
  auto ref_at = [&](double t) {
    ReferenceSample<double> r = r0;
    const Eigen::Vector3d jerk(0.5, -0.2, 0.1);
    r.p = r0.p + r0.dp * t + 0.5 * r0.ddp * t * t + jerk * t * t * t / 6.0;
    r.dp = r0.dp + r0.ddp * t + 0.5 * jerk * t * t;
    r.ddp = r0.ddp + jerk * t;
    return r;
  };
  const double h = 1e-4;
  const auto kp = skid::control::backstepping_kinematics(vp, g, ref_at(h), integrate_pos(h));
  const auto km = skid::control::backstepping_kinematics(vp, g, ref_at(-h), integrate_pos(-h));
  const auto k0 = skid::control::backstepping_kinematics(vp, g, ref_at(0), x0);
  DOUBLES_EQUAL((kp.v_c - km.v_c) / (2 * h), k0.v_c_dot, 1e-6);
  DOUBLES_EQUAL((kp.omega_c - km.omega_c) / (2 * h), k0.omega_c_dot, 1e-6);
  DOUBLES_EQUAL((kp.v_r - km.v_r) / (2 * h), k0.v_r_dot, 1e-7);
}

TEST(BacksteppingLaw, FloatAgreesWithDouble) {
  const BacksteppingController<double> cd(ControllerModel<double>{}, BacksteppingGains<double>{});
  const BacksteppingController<float> cf(ControllerModel<double>{}.cast<float>(), BacksteppingGains<double>{}.cast<float>());
  skid::control::ControllerStateVector<float> xcf_dot;
  XcD xcd_dot;
  const auto od = cd.evaluate(hand_reference(), hand_state(), xc_of(0.1, 0.9), &xcd_dot);
  const auto of = cf.evaluate(to_float(hand_reference()), hand_state().cast<float>(), xc_of(0.1, 0.9).cast<float>(),
                              &xcf_dot);
  CHECK(of.status == ControlStatus::kOk);
  DOUBLES_EQUAL(od.u[0], of.u[0], 1e-4 * std::abs(od.u[0]));
  DOUBLES_EQUAL(od.u[1], of.u[1], 1e-4 * std::abs(od.u[1]));
  DOUBLES_EQUAL(xcd_dot[1], xcf_dot[1], 1e-4 * std::abs(xcd_dot[1]));
}

TEST(BacksteppingLaw, NonFiniteInputGivesZeroOutputAndFrozenState) {
  const BacksteppingController<double> ctl(ControllerModel<double>{}, BacksteppingGains<double>{});
  StateD x = hand_state();
  x[3] = std::numeric_limits<double>::quiet_NaN();
  XcD xc_dot = XcD::Constant(1.0);
  const auto out = ctl.evaluate(hand_reference(), x, xc_of(0.1, 0.9), &xc_dot);
  CHECK(out.status == ControlStatus::kNonFinite);
  DOUBLES_EQUAL(0.0, out.u[0], 0.0);
  DOUBLES_EQUAL(0.0, out.u[1], 0.0);
  DOUBLES_EQUAL(0.0, xc_dot.norm(), 0.0);
}

TEST_GROUP(BacksteppingProjection){};

TEST(BacksteppingProjection, InitialStateIsTheModelEstimateClampedIntoTheBox) {
  ControllerModel<double> m;
  m.estimates.fr = 0.2;
  m.estimates.mu = 0.7;
  const BacksteppingController<double> ctl(m, BacksteppingGains<double>{});
  const XcD xc = ctl.initial_state(hand_reference(), hand_state());
  DOUBLES_EQUAL(0.2, xc[0], 0.0);
  DOUBLES_EQUAL(0.7, xc[1], 0.0);
  m.estimates.fr = 5.0;   // above fr_max = 1
  m.estimates.mu = 0.01;  // below mu_min = 0.05
  const BacksteppingController<double> ctl2(m, BacksteppingGains<double>{});
  const XcD xc2 = ctl2.initial_state(hand_reference(), hand_state());
  DOUBLES_EQUAL(1.0, xc2[0], 0.0);
  DOUBLES_EQUAL(0.05, xc2[1], 0.0);
}

TEST(BacksteppingProjection, ProjectClampsAndRateIsZeroedOutwardOnly) {
  const BacksteppingController<double> ctl(ControllerModel<double>{}, BacksteppingGains<double>{});
  XcD xc = xc_of(-0.3, 7.0);
  ctl.project(xc);
  DOUBLES_EQUAL(0.005, xc[0], 0.0);
  DOUBLES_EQUAL(3.0, xc[1], 0.0);
  // At the hand state the nominal rates are fr_dot > 0, mu_dot > 0 (see HandComputedOutput).
  XcD d_free, d_upper, d_lower;
  ctl.evaluate(hand_reference(), hand_state(), xc_of(0.1, 0.9), &d_free);
  CHECK(d_free[0] > 0.0 && d_free[1] > 0.0);
  ctl.evaluate(hand_reference(), hand_state(), xc_of(1.0, 3.0), &d_upper);  // on the upper faces
  DOUBLES_EQUAL(0.0, d_upper[0], 0.0);
  DOUBLES_EQUAL(0.0, d_upper[1], 0.0);
  ctl.evaluate(hand_reference(), hand_state(), xc_of(0.005, 0.05), &d_lower);  // lower faces: inward, kept
  DOUBLES_EQUAL(d_free[0], d_lower[0], 1e-12);
  CHECK(d_lower[1] > 0.0);
}

TEST(BacksteppingProjection, StepKeepsTheEstimatesInTheBox) {
  BacksteppingGains<double> g;
  g.k7 = 400.0;  // large, so that one Euler step would overshoot mu_max
  BacksteppingController<double> ctl(ControllerModel<double>{}, g);
  ctl.set_state(xc_of(0.1, 2.9));
  ctl.step(hand_reference(), hand_state(), 0.01);
  DOUBLES_EQUAL(3.0, ctl.state()[1], 0.0);
  CHECK(ctl.state()[0] > 0.1 && ctl.state()[0] <= 1.0);
}

TEST_GROUP(BacksteppingGainsCheck){};

TEST(BacksteppingGainsCheck, DefaultsArePaperValuesAndValid) {
  const BacksteppingGains<double> g;
  CHECK(g.check().ok());
  DOUBLES_EQUAL(3.0, g.k1, 0.0);
  DOUBLES_EQUAL(15.8, g.k2, 0.0);
  DOUBLES_EQUAL(7.95, g.k3, 0.0);
  DOUBLES_EQUAL(1.0, g.k4, 0.0);
  DOUBLES_EQUAL(0.0005, g.k5, 0.0);
  DOUBLES_EQUAL(5.0, g.k6, 0.0);
  DOUBLES_EQUAL(4.05, g.k7, 0.0);
  CHECK(BacksteppingGains<float>{}.check().ok());
}

TEST(BacksteppingGainsCheck, RejectionsNameTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    double BacksteppingGains<double>::*field;
    double value;
    const char* name;
  };
  const Case cases[] = {
      {&BacksteppingGains<double>::k1, 0.0, "k1"},          {&BacksteppingGains<double>::k1, nan, "k1"},
      {&BacksteppingGains<double>::k2, -1.0, "k2"},         {&BacksteppingGains<double>::k3, 0.0, "k3"},
      {&BacksteppingGains<double>::k4, inf, "k4"},          {&BacksteppingGains<double>::k5, -1e-6, "k5"},
      {&BacksteppingGains<double>::k6, 0.0, "k6"},          {&BacksteppingGains<double>::k7, nan, "k7"},
      {&BacksteppingGains<double>::fr_min, -0.1, "fr_min"}, {&BacksteppingGains<double>::fr_max, 0.001, "fr_max"},
      {&BacksteppingGains<double>::mu_min, 0.0, "mu_min"},  {&BacksteppingGains<double>::mu_max, 0.05, "mu_max"},
  };
  for (const Case& c : cases) {
    BacksteppingGains<double> g;
    g.*(c.field) = c.value;
    const ConfigError e = g.check();
    CHECK_TEXT(field_is(e, c.name), c.name);
    CHECK(e.allowed != nullptr);
  }
  BacksteppingGains<double> g0;
  g0.k5 = 0.0;  // zero adaptation gain freezes the estimate: allowed
  g0.k7 = 0.0;
  CHECK(g0.check().ok());
}
