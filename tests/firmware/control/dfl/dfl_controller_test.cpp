// DFL baseline: the law at hand-computed states, the velocity floor, check() and the controller state.
#include <cmath>
#include <numbers>
#include <string>

#include "control/dfl_controller.hpp"
#include "support/config_path.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using skid::config::ConfigError;
using skid::test::path_of;
using skid::control::ControllerModel;
using skid::control::ControlOutput;
using skid::control::ControlStatus;
using skid::control::DflController;
using skid::control::DflGains;
using skid::control::diagonal2;
using skid::trajectory::ReferenceSample;
using StateD = skid::model::StateVector<double>;
using XcD = skid::control::ControllerStateVector<double>;

// Nominal ATRV-2 parameters (m = 116 kg, J = 20 kg m^2, d0 = 0.18 m, a = 0.37, b = 0.55, tau = 0.315 m)
// and estimates mu_hat = 0.9, fr_hat = 0.1, beta_hat = 100 s/m (the defaults).
ControllerModel<double> nominal_model() { return {}; }

// The hand state: theta = pi/2 (R = [[0,-1],[1,0]]), X = 1, Y = 2, vx = 1, vy = 0.2, omega = 1, xi = 0.5.
StateD hand_state() {
  StateD x;
  x << 1.0, 2.0, std::numbers::pi / 2.0, 1.0, 0.2, 1.0;
  return x;
}

ReferenceSample<double> hand_reference() {
  ReferenceSample<double> r;
  r.p << 1.1, 2.0, 0.0;
  r.dp << 0.2, 1.5, 0.0;
  r.ddp << -0.5, 0.0, 0.0;
  r.dddz << 0.3, -0.4;
  return r;
}

XcD xc_of(double xi) {
  XcD xc = XcD::Zero();
  xc[0] = xi;
  return xc;
}

}  // namespace

TEST_GROUP(DflLaw){};

// Hand computation, Table 2 gains Kp = diag(300,195), Kv = diag(100,65), Ka = diag(20,13).
//   z   = (X + d0 cos th, Y + d0 sin th) = (1, 2.18)
//   z'  = R (vx, 0) = (0, 1);   z'' = R (xi, vx omega) = R (0.5, 1) = (-1, 0.5)
//   e = (0.1, -0.18), e' = (0.2, 0.5), e'' = (0.5, -0.5)
//   v_x = 0.3 + 20*0.5 + 100*0.2 + 300*0.1          =  60.3
//   v_y = -0.4 + 13*(-0.5) + 65*0.5 + 195*(-0.18)  =  -9.5
//   b = R^T v = (v_y, -v_x) = (-9.5, -60.3)
//   a1 = b1 + vx omega^2 = -8.5;   u2 = (b2 - 2 xi omega) / vx = -61.3
// Friction at the hand state: slips vx1 = 0.685, vx2 = 1.315, vy1 = 0.57, vy3 = -0.35, all |beta v| >= 35,
// so every tanh is +-1 to double precision. With m g = 1137.96 N:
//   Rx = fr m g = 113.796 N
//   Fy = mu m g / (a+b) (b - a) = 200.379913043... N
//   Mr = mu a b m g / (a+b) * 2 = 453.081247826... N m   (the f_r tau term vanishes: tanh(vx2) - tanh(vx1) = 0)
//   F1 = m (xi + d0 omega^2) + Rx = 116 * 0.68 + 113.796 = 192.676 N
//   F2 = (J + m d0^2) u2 - m d0 vx omega + Mr - d0 Fy
//      = 23.7584 * (-61.3) - 20.88 + 453.081247826 - 36.068384348 = -1060.257056522 N m
TEST(DflLaw, MatchesHandComputedValue) {
  const DflController<double> c(nominal_model(), DflGains<double>{});
  XcD xc_dot = XcD::Constant(7.0);
  const ControlOutput<double> out = c.evaluate(hand_reference(), hand_state(), xc_of(0.5), &xc_dot);
  CHECK(out.status == ControlStatus::kOk);
  DOUBLES_EQUAL(-8.5, xc_dot[0], 1e-12);
  DOUBLES_EQUAL(0.0, xc_dot[1], 0.0);
  DOUBLES_EQUAL(0.0, xc_dot[3], 0.0);
  DOUBLES_EQUAL(192.676, out.u[0], 1e-9);
  DOUBLES_EQUAL(-1060.257056522, out.u[1], 1e-8);
  // det_kg: determinant of the decoupling matrix R diag(1, vx) = vx; the IOL-only diagnostics are NaN.
  DOUBLES_EQUAL(1.0, out.det_kg, 0.0);
  CHECK(std::isnan(out.e[0]) && std::isnan(out.e[1]) && std::isnan(out.e[2]));
  CHECK(std::isnan(out.y[0]) && std::isnan(out.y[1]));
  CHECK(std::isnan(out.eta));
}

// The output-error helper at the hand state (the e, e', e'' listed above).
TEST(DflLaw, OutputErrorUsesConstraintModelDerivatives) {
  const auto err = skid::control::dfl_output_error(nominal_model().vehicle, hand_reference(), hand_state(), 0.5);
  DOUBLES_EQUAL(0.1, err.e[0], 1e-12);
  DOUBLES_EQUAL(-0.18, err.e[1], 1e-12);
  DOUBLES_EQUAL(0.2, err.e_dot[0], 1e-12);   // measured vy = 0.2 does not enter z'
  DOUBLES_EQUAL(0.5, err.e_dot[1], 1e-12);
  DOUBLES_EQUAL(0.5, err.e_ddot[0], 1e-12);
  DOUBLES_EQUAL(-0.5, err.e_ddot[1], 1e-12);
}

// Friction enters through the estimates: with mu_hat = fr_hat = 0 the forces are the bare inertial terms
// F1 = 116 * 0.68 = 78.88 N and F2 = 23.7584 * (-61.3) - 20.88 = -1477.26992 N m.
TEST(DflLaw, FrictionCompensationUsesEstimates) {
  ControllerModel<double> mdl = nominal_model();
  mdl.estimates.mu = 0.0;
  mdl.estimates.fr = 0.0;
  const DflController<double> c(mdl, DflGains<double>{});
  const ControlOutput<double> out = c.evaluate(hand_reference(), hand_state(), xc_of(0.5), nullptr);
  DOUBLES_EQUAL(78.88, out.u[0], 1e-10);
  DOUBLES_EQUAL(-1477.26992, out.u[1], 1e-9);
}

// The float instantiation computes the same law.
TEST(DflLaw, FloatInstantiationAgrees) {
  const DflController<float> c(nominal_model().cast<float>(), DflGains<double>{}.cast<float>());
  skid::model::StateVector<float> x = hand_state().cast<float>();
  ReferenceSample<double> rd = hand_reference();
  ReferenceSample<float> r{rd.p.cast<float>(), rd.dp.cast<float>(), rd.ddp.cast<float>(), rd.dddz.cast<float>()};
  skid::control::ControllerStateVector<float> xc = skid::control::ControllerStateVector<float>::Zero();
  xc[0] = 0.5f;
  skid::control::ControllerStateVector<float> xc_dot;
  const ControlOutput<float> out = c.evaluate(r, x, xc, &xc_dot);
  DOUBLES_EQUAL(-8.5, static_cast<double>(xc_dot[0]), 1e-4);
  DOUBLES_EQUAL(192.676, static_cast<double>(out.u[0]), 1e-3);
  DOUBLES_EQUAL(-1060.257056522, static_cast<double>(out.u[1]), 1e-2);
}

TEST_GROUP(DflVelocityFloor){};

// At vx = 0 the divisor is +vx_min (sign(0) = +1): with the hand reference and theta = pi/2, X = 1, Y = 2,
// vy = 0.2, omega = 1, xi = 0.5 but vx = 0:
//   z' = (0, 0), z'' = R (0.5, 0) = (0, 0.5); e = (0.1, -0.18), e' = (0.2, 1.5), e'' = (-0.5, -0.5)
//   v_x = 0.3 + 20*(-0.5) + 100*0.2 + 300*0.1 = 40.3;  v_y = -0.4 - 6.5 + 97.5 - 35.1 = 55.5
//   b = (55.5, -40.3); a1 = 55.5 (vx omega^2 = 0); u2 = (-40.3 - 1) / 0.05 = -826
TEST(DflVelocityFloor, ZeroVelocityUsesPositiveFloor) {
  const DflController<double> c(nominal_model(), DflGains<double>{});
  StateD x = hand_state();
  x[skid::model::kVx] = 0.0;
  XcD xc_dot;
  const ControlOutput<double> out = c.evaluate(hand_reference(), x, xc_of(0.5), &xc_dot);
  CHECK(out.status == ControlStatus::kVelocityFloor);
  CHECK(std::isfinite(out.u[0]) && std::isfinite(out.u[1]));
  DOUBLES_EQUAL(55.5, xc_dot[0], 1e-12);
  DOUBLES_EQUAL(0.05, out.det_kg, 0.0);
  // F2 - (J + m d0^2) u2 is the friction part, independent of the floor (m d0 vx omega = 0 at vx = 0).
  const ControllerModel<double> mdl = nominal_model();
  const auto fr = skid::model::dissipative_forces(mdl.vehicle, mdl.estimates, 0.0, 0.2, 1.0);
  DOUBLES_EQUAL(23.7584 * (-826.0) + fr.Mr_nm - 0.18 * fr.Fy_n, out.u[1], 1e-8);
}

// Slightly negative vx: the divisor is -vx_min. Same state with vx = -0.01:
//   z' = (0, -0.01), z'' = R (0.5, -0.01) = (0.01, 0.5); e' = (0.2, 1.51), e'' = (-0.51, -0.5)
//   v_x = 0.3 - 10.2 + 20 + 30 = 40.1;  v_y = -0.4 - 6.5 + 98.15 - 35.1 = 56.15
//   b = (56.15, -40.1); a1 = 56.15 + (-0.01)(1) = 56.14; u2 = (-40.1 - 1) / (-0.05) = 822
TEST(DflVelocityFloor, SmallNegativeVelocityUsesNegativeFloor) {
  ControllerModel<double> mdl = nominal_model();
  mdl.estimates.mu = 0.0;
  mdl.estimates.fr = 0.0;
  const DflController<double> c(mdl, DflGains<double>{});
  StateD x = hand_state();
  x[skid::model::kVx] = -0.01;
  XcD xc_dot;
  const ControlOutput<double> out = c.evaluate(hand_reference(), x, xc_of(0.5), &xc_dot);
  CHECK(out.status == ControlStatus::kVelocityFloor);
  DOUBLES_EQUAL(-0.05, out.det_kg, 0.0);
  DOUBLES_EQUAL(56.14, xc_dot[0], 1e-11);
  // F2 = 23.7584 * 822 - 116 * 0.18 * (-0.01) * 1 = 19529.4048 + 0.2088
  DOUBLES_EQUAL(19529.6136, out.u[1], 1e-8);
}

// Just above the floor the law is unregularised.
TEST(DflVelocityFloor, AboveFloorIsOk) {
  const DflController<double> c(nominal_model(), DflGains<double>{});
  StateD x = hand_state();
  x[skid::model::kVx] = 0.051;
  const ControlOutput<double> out = c.evaluate(hand_reference(), x, xc_of(0.5), nullptr);
  CHECK(out.status == ControlStatus::kOk);
  DOUBLES_EQUAL(0.051, out.det_kg, 0.0);
}

TEST(DflVelocityFloor, NonFiniteInputGivesZeroForceAndNoStateMotion) {
  const DflController<double> c(nominal_model(), DflGains<double>{});
  StateD x = hand_state();
  x[skid::model::kOmega] = std::nan("");
  XcD xc_dot = XcD::Constant(3.0);
  const ControlOutput<double> out = c.evaluate(hand_reference(), x, xc_of(0.5), &xc_dot);
  CHECK(out.status == ControlStatus::kNonFinite);
  DOUBLES_EQUAL(0.0, out.u[0], 0.0);
  DOUBLES_EQUAL(0.0, out.u[1], 0.0);
  DOUBLES_EQUAL(0.0, xc_dot[0], 0.0);
}

TEST_GROUP(DflState){};

TEST(DflState, InterfaceAndInitialState) {
  const DflController<double> c(nominal_model(), DflGains<double>{});
  CHECK(c.kind() == skid::control::ControllerKind::kDfl);
  LONGS_EQUAL(1, c.state_dim());
  // xi(0) = (cos th, sin th) . z''_d = (0, 1) . (-0.5, 0.7) = 0.7 at th = pi/2.
  ReferenceSample<double> r = hand_reference();
  r.ddp << -0.5, 0.7, 0.0;
  const XcD xc0 = c.initial_state(r, hand_state());
  DOUBLES_EQUAL(0.7, xc0[0], 1e-15);
  DOUBLES_EQUAL(0.0, xc0[1], 0.0);
}

// step(): output at the current xi, then xi += dt * a1 (forward Euler of the interface).
TEST(DflState, StepAdvancesXiByA1) {
  DflController<double> c(nominal_model(), DflGains<double>{});
  c.set_state(xc_of(0.5));
  const ControlOutput<double> out = c.step(hand_reference(), hand_state(), 0.002);
  DOUBLES_EQUAL(192.676, out.u[0], 1e-9);
  DOUBLES_EQUAL(0.5 + 0.002 * (-8.5), c.state()[0], 1e-14);
}

TEST_GROUP(DflGainsCheck){};

TEST(DflGainsCheck, PaperGainsPass) {
  CHECK(DflGains<double>{}.check().ok());
  CHECK(skid::control::dfl_gains_polynomial_path<double>().check().ok());
  CHECK(skid::control::dfl_gains_sine_path<double>().check().ok());
  CHECK(skid::control::dfl_gains_sine_path<float>().check().ok());
  const DflGains<double> t4 = skid::control::dfl_gains_sine_path<double>();
  DOUBLES_EQUAL(250.0, t4.Kp(1, 1), 0.0);
  DOUBLES_EQUAL(50.0, t4.Kv(0, 0), 0.0);
  DOUBLES_EQUAL(100.0, t4.Ka(1, 1), 0.0);
}

TEST(DflGainsCheck, RejectionsNameTheField) {
  DflGains<double> g;
  g.Kp(0, 1) = 1.0;
  STRCMP_EQUAL("Kp", g.check().field);

  g = DflGains<double>{};
  g.Kv(1, 1) = -1.0;
  STRCMP_EQUAL("Kv", g.check().field);

  g = DflGains<double>{};
  g.Ka(0, 0) = 0.0;
  STRCMP_EQUAL("Ka", g.check().field);

  g = DflGains<double>{};
  g.Ka(1, 1) = std::nan("");
  STRCMP_EQUAL("Ka", g.check().field);

  // ka kv = kp is marginal (poles on the imaginary axis): rejected.
  g = DflGains<double>{};
  g.Kp = diagonal2(6.0, 6.0);
  g.Kv = diagonal2(3.0, 11.0);
  g.Ka = diagonal2(2.0, 6.0);
  STRCMP_EQUAL("Kp[0]", path_of(g.check()).c_str());
  g.Kv = diagonal2(11.0, 3.0);
  g.Ka = diagonal2(6.0, 1.0);
  const ConfigError e = g.check();
  STRCMP_EQUAL("Kp[1]", path_of(e).c_str());
  CHECK(e.allowed != nullptr);

  g = DflGains<double>{};
  g.vx_min_mps = 0.0;
  STRCMP_EQUAL("vx_min_mps", g.check().field);
  g.vx_min_mps = std::nan("");
  STRCMP_EQUAL("vx_min_mps", g.check().field);
}
