// The controllers' reactions to the previous step's actuation (docs/envelope.md): the IOL's smooth outer-loop
// limit against its own derivative (finite differences) and its bound; the DFL's back-calculation of xi; the
// substitute's adaptation frozen while saturated; and none of it without actuation knowledge (paper mode).
#include <cmath>

#include <Eigen/Core>

#include "control/backstepping_controller.hpp"
#include "control/dfl_controller.hpp"
#include "control/iol_controller.hpp"
#include "trajectory/any_trajectory.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;
using namespace skid::control;

namespace {

trajectory::AnyTrajectory<double>& polynomial() {
  static trajectory::AnyTrajectory<double> t;
  trajectory::TrajectoryConfig<double> c;
  c.type = trajectory::TrajectoryKind::kPolynomial;
  CHECK(t.init(c).ok());
  return t;
}

model::StateVector<double> off_the_reference() {
  model::StateVector<double> x;
  x << 1.5, -2.0, 0.6, 0.4, 0.05, -0.3;  // metres away: a large correction Kp p~
  return x;
}

Actuation<double> saturated_step(double F1_commanded, double F1_achieved) {
  Actuation<double> a;
  a.bounded = true;
  a.valid = true;
  a.u_commanded << F1_commanded, 50.0;
  a.u_achieved << F1_achieved, 50.0;
  a.limits.F1_high = F1_achieved < F1_commanded;
  return a;
}

}  // namespace

TEST_GROUP(SaturationResponse){};

TEST(SaturationResponse, SmoothLimitIsBoundedAndItsDerivativeIsExact) {
  const double L = 0.8;
  const Eigen::Vector2d c0(3.0, -1.0), c1(-2.0, 5.0);  // c(t) = c0 + c1 t
  for (double t : {0.0, 0.3, 0.7, 1.4}) {
    Eigen::Vector2d s, sd, sp, sdp, sm, sdm;
    smooth_saturation<double, 2>(c0 + c1 * t, c1, L, s, sd);
    CHECK(s.norm() < L);
    const double h = 1e-6;
    smooth_saturation<double, 2>(c0 + c1 * (t + h), c1, L, sp, sdp);
    smooth_saturation<double, 2>(c0 + c1 * (t - h), c1, L, sm, sdm);
    const Eigen::Vector2d fd = (sp - sm) / (2 * h);
    DOUBLES_EQUAL(fd[0], sd[0], 1e-6);
    DOUBLES_EQUAL(fd[1], sd[1], 1e-6);
  }
  // Far below L the limit is the identity to second order: sigma = c (1 - |c|^2 / (2 L^2) + ...).
  Eigen::Vector2d s, sd;
  const Eigen::Vector2d small(1e-3, -2e-3);
  smooth_saturation<double, 2>(small, small, L, s, sd);
  DOUBLES_EQUAL(small[0], s[0], 1e-8);
  DOUBLES_EQUAL(small[1], s[1], 1e-8);
}

TEST(SaturationResponse, IolOuterLoopLimitsOnlyWhenBounded) {
  const ControllerModel<double> model{};
  IolGains<double> g;
  g.Kp = Eigen::Vector3d(40, 40, 40).asDiagonal();
  const IolController<double> iol(model, g);
  const auto ref = polynomial().get().sample(2.0);
  const model::StateVector<double> x = off_the_reference();
  const IolController<double>::State xc = IolController<double>::State::Zero();
  const ControlOutput<double> plain = iol.evaluate(ref, x, xc, nullptr);
  Actuation<double> unbounded;  // valid but not bounded: the law as published
  unbounded.valid = true;
  const ControlOutput<double> same = iol.evaluate_actuated(ref, x, xc, nullptr, unbounded);
  CHECK(plain.u == same.u);
  Actuation<double> bounded;
  bounded.bounded = true;
  const ControlOutput<double> limited = iol.evaluate_actuated(ref, x, xc, nullptr, bounded);
  // The outer loop's demand: v_d - R*^T p_r_dot is bounded by the limits (|position part| < L per axis pair).
  const OuterLoopOutput<double> ol =
      iol_outer_loop(model.vehicle, g.Kp, g.kinematics, ref, x,
                     OuterLoopLimits<double>{true, g.correction_limit_mps, g.correction_limit_radps});
  const OuterLoopOutput<double> free = iol_outer_loop(model.vehicle, g.Kp, g.kinematics, ref, x);
  const Eigen::Matrix3d Rs = math::rotation_star(x[model::kTheta]);
  const Eigen::Vector3d ff = Rs.transpose() * ref.dp;
  const Eigen::Vector3d corr_limited = Rs * (ol.vd - ff), corr_free = Rs * (free.vd - ff);
  CHECK(corr_limited.head<2>().norm() < g.correction_limit_mps);
  CHECK(std::fabs(corr_limited[2]) < g.correction_limit_radps);
  CHECK(corr_free.head<2>().norm() > 10 * g.correction_limit_mps);
  CHECK(std::fabs(limited.u[0]) < std::fabs(plain.u[0]));  // asks for less force
}

TEST(SaturationResponse, DflBackCalculatesXiFromTheAchievedThrust) {
  const ControllerModel<double> model{};
  const DflController<double> dfl(model, DflGains<double>{});
  DflController<double>::State xc = DflController<double>::State::Zero();
  xc[0] = 2.0;  // xi [m/s^2]
  DflController<double>::State q = xc;
  dfl.condition(q, saturated_step(900.0, 400.0));
  DOUBLES_EQUAL(2.0 + (400.0 - 900.0) / model.vehicle.mass_kg, q[0], 1e-12);
  q = xc;
  dfl.condition(q, saturated_step(300.0, 300.0));  // delivered: nothing to correct
  DOUBLES_EQUAL(2.0, q[0], 0);
  q = xc;
  dfl.condition(q, Actuation<double>{});  // no knowledge (paper mode)
  DOUBLES_EQUAL(2.0, q[0], 0);
}

TEST(SaturationResponse, SubstituteFreezesItsAdaptationWhileSaturated) {
  const ControllerModel<double> model{};
  const BacksteppingController<double> bs(model, BacksteppingGains<double>{});
  const auto ref = polynomial().get().sample(2.0);
  const model::StateVector<double> x = off_the_reference();
  const BacksteppingController<double>::State xc = bs.initial_state(ref, x);
  BacksteppingController<double>::State free_dot, frozen_dot, paper_dot;
  const ControlOutput<double> a = bs.evaluate_actuated(ref, x, xc, &free_dot, saturated_step(300.0, 300.0));
  const ControlOutput<double> b = bs.evaluate_actuated(ref, x, xc, &frozen_dot, saturated_step(900.0, 400.0));
  const ControlOutput<double> c = bs.evaluate(ref, x, xc, &paper_dot);
  CHECK(free_dot.head<2>().norm() > 0);
  DOUBLES_EQUAL(0.0, frozen_dot[0], 0);
  DOUBLES_EQUAL(0.0, frozen_dot[1], 0);
  CHECK(free_dot == paper_dot);
  CHECK(a.u == b.u && a.u == c.u);  // the law's output is the same: only the adaptation stops
}
