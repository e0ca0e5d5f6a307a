// The reference time governor: the time-scaled reference against the analytic derivatives of a time-scaled
// circle and against finite differences of p_r(s(t)) along the governor's own s(t); its bounds (s_dot, s_ddot,
// s_dddot, s <= t); the feed-forward cap; slowing for a robot that falls behind and catching up afterwards;
// fixed point against double.
#include <cmath>

#include "control/reference_governor.hpp"
#include "math/fixed/q31_32.hpp"
#include "trajectory/any_trajectory.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;
using control::GovernorConfig;
using control::GovernorEnvelope;
using control::ReferenceGovernor;

namespace {

trajectory::AnyTrajectory<double>& circle(double radius, double rate) {
  static trajectory::AnyTrajectory<double> t;
  trajectory::TrajectoryConfig<double> c;
  c.type = trajectory::TrajectoryKind::kCircle;
  c.circle.radius_m = radius;
  c.circle.rate_radps = rate;
  c.circle.heading = trajectory::CircleHeading::kTangent;
  CHECK(t.init(c).ok());
  return t;
}

trajectory::AnyTrajectory<double>& paper_polynomial() {
  static trajectory::AnyTrajectory<double> t;
  trajectory::TrajectoryConfig<double> c;
  c.type = trajectory::TrajectoryKind::kPolynomial;
  CHECK(t.init(c).ok());
  return t;
}

GovernorEnvelope<double> default_envelope() {
  return GovernorEnvelope<double>::of(model::VehicleParams<double>{}, model::MotorEnvelope<double>{}, 0.9);
}

}  // namespace

TEST_GROUP(ReferenceGovernor){};

TEST(ReferenceGovernor, TimeScaledCircleHasTheAnalyticDerivatives) {
  // p_r(s) on a circle of radius R at rate W, s(t) = a t^2 + b t + c sin(t): theta(t) = W s(t) and
  // X = R cos(theta), so X_dot = -R sin(theta) theta_dot, X_ddot = -R cos(theta) theta_dot^2 - R sin(theta)
  // theta_ddot, X_dddot = R sin(theta) theta_dot^3 - 3 R cos(theta) theta_dot theta_ddot - R sin(theta) theta_dddot.
  const double R = 4.0, W = 0.7, a = 0.05, b = 0.6, c = 0.2;
  const auto& traj = circle(R, W);
  for (double t : {0.0, 0.3, 1.7, 4.2, 9.9}) {
    const double s = a * t * t + b * t + c * std::sin(t);
    const double sd = 2 * a * t + b + c * std::cos(t), sdd = 2 * a - c * std::sin(t), sddd = -c * std::cos(t);
    const auto r = control::time_scaled(traj.sample(s), sd, sdd, sddd);
    const double th = W * s, thd = W * sd, thdd = W * sdd, thddd = W * sddd;
    DOUBLES_EQUAL(R * std::cos(th), r.p[0], 1e-12);
    DOUBLES_EQUAL(-R * std::sin(th) * thd, r.dp[0], 1e-12);
    DOUBLES_EQUAL(R * std::cos(th) * thd, r.dp[1], 1e-12);
    DOUBLES_EQUAL(-R * std::cos(th) * thd * thd - R * std::sin(th) * thdd, r.ddp[0], 1e-12);
    DOUBLES_EQUAL(-R * std::sin(th) * thd * thd + R * std::cos(th) * thdd, r.ddp[1], 1e-12);
    DOUBLES_EQUAL(R * std::sin(th) * thd * thd * thd - 3 * R * std::cos(th) * thd * thdd - R * std::sin(th) * thddd,
                  r.dddz[0], 1e-11);
    DOUBLES_EQUAL(-R * std::cos(th) * thd * thd * thd - 3 * R * std::sin(th) * thd * thdd + R * std::cos(th) * thddd,
                  r.dddz[1], 1e-11);
    // Tangent heading theta_r = W s + pi/2: its rate W s_dot, its acceleration W s_ddot.
    DOUBLES_EQUAL(thd, r.dp[2], 1e-12);
    DOUBLES_EQUAL(thdd, r.ddp[2], 1e-12);
  }
}

TEST(ReferenceGovernor, OutputIsTheDerivativeOfTheReferenceAlongItsOwnTime) {
  // The paper's polynomial (3 m/s and more) with the default motors: the governor slows s from the start.
  const auto& traj = paper_polynomial();
  ReferenceGovernor<double> g;
  const double T = 0.002;
  g.init(GovernorConfig<double>{}, default_envelope(), traj.get(), 20.0, T);
  const Eigen::Vector2d far_ahead(1e3, 0);  // the robot is never behind: only the cap and the catch-up act
  int checked = 0;
  for (int k = 0; k < 5000; ++k) {
    const double t = k * T;
    const control::GovernorState<double> st = g.state();  // s, s_dot, s_ddot at t
    const auto ref = g.update(t, far_ahead, control::LimitFlags{});
    const double j = g.state().sdddot;
    if (k % 97 != 0) continue;
    // s(t + u) on this period: the cubic with the jerk applied; forward differences of p_r(s(t + u)).
    auto p_at = [&](double u) {
      const double s = st.s + st.sdot * u + st.sddot * u * u / 2 + j * u * u * u / 6;
      return traj.sample(s);
    };
    const double h = 2e-4;
    const auto p0 = p_at(0), p1 = p_at(h), p2 = p_at(2 * h), p3 = p_at(3 * h), p4 = p_at(4 * h);
    for (int i = 0; i < 2; ++i) {
      // Forward differences of second order in h: f', f'', f'''.
      const double d1 = (-3 * p0.p[i] + 4 * p1.p[i] - p2.p[i]) / (2 * h);
      const double d2 = (2 * p0.p[i] - 5 * p1.p[i] + 4 * p2.p[i] - p3.p[i]) / (h * h);
      const double d3 = (-5 * p0.p[i] + 18 * p1.p[i] - 24 * p2.p[i] + 14 * p3.p[i] - 3 * p4.p[i]) / (2 * h * h * h);
      DOUBLES_EQUAL(d1, ref.dp[i], 1e-5);
      DOUBLES_EQUAL(d2, ref.ddp[i], 2e-3);
      DOUBLES_EQUAL(d3, ref.dddz[i], 0.3);
      DOUBLES_EQUAL(p0.p[i], ref.p[i], 1e-12);
    }
    const double th1 = (-3 * p0.p[2] + 4 * p1.p[2] - p2.p[2]) / (2 * h);
    DOUBLES_EQUAL(th1, ref.dp[2], 1e-5);
    ++checked;
  }
  CHECK(checked > 40);
}

TEST(ReferenceGovernor, StaysWithinItsBoundsAndTheEnvelopeCap) {
  const auto& traj = paper_polynomial();
  ReferenceGovernor<double> g;
  const double T = 0.002;
  GovernorConfig<double> c;
  g.init(c, default_envelope(), traj.get(), 17.0, T);
  const double top = c.speed_fraction * 15 * 0.2;  // 2.1 m/s at the outer wheel
  double prev_sdot = g.state().sdot, prev_sddot = g.state().sddot;
  for (int k = 0; k < 8500; ++k) {
    const double t = k * T;
    const auto ref = g.update(t, Eigen::Vector2d(1e3, 0), control::LimitFlags{});
    const auto& st = g.state();
    CHECK(st.s <= t + T + 1e-12);
    CHECK(st.sdot >= 0 && st.sdot <= c.sdot_max + 1e-12);
    CHECK(std::fabs(st.sddot) <= c.sddot_max_per_s + 1e-9);
    CHECK(std::fabs(st.sdddot) <= c.sdddot_max_per_s2 + 1e-9);
    CHECK(std::fabs(st.sdot - prev_sdot) <= (c.sddot_max_per_s + 1e-9) * T);
    CHECK(std::fabs(st.sddot - prev_sddot) <= (c.sdddot_max_per_s2 + 1e-9) * T);
    prev_sdot = st.sdot;
    prev_sddot = st.sddot;
    // The reference the controller gets keeps to the cap (within what the jerk-limited tracking lags, 5 %).
    const double wheel = ref.dp.head<2>().norm() + 0.315 * std::fabs(ref.dp[2]);
    if (k > 500) CHECK(wheel <= 1.05 * top);
  }
  // The paper's path is too fast: at 17 s the reference time is far behind, at the cap's rate.
  CHECK(g.state().s < 12.0);
  CHECK(g.state().s > 4.0);
}

TEST(ReferenceGovernor, SlowsForARobotBehindAndCatchesUpAfterwards) {
  // A slow circle (1 m/s, well inside the envelope). The robot is stuck at the start for 6 s, its drives at the
  // limit (F1_high), then follows the reference point exactly: s_dot drops to 0 (stopping s from s_dot = 1 takes
  // 2 s at s_ddot = 0.5) once the robot is more than band + span behind, and once it has caught up the reference
  // time returns to t at up to sdot_max.
  const auto& traj = circle(5.0, 0.2);
  ReferenceGovernor<double> g;
  const double T = 0.002;
  GovernorConfig<double> c;
  g.init(c, default_envelope(), traj.get(), 60.0, T);
  const Eigen::Vector2d start = traj.sample(0).p.head<2>();
  double min_sdot = 1, max_sdot = 0;
  for (int k = 0; k < 30000; ++k) {
    const double t = k * T;
    const double s_before = g.state().s;
    const bool stuck = t < 6.0;
    const Eigen::Vector2d z = stuck ? start : Eigen::Vector2d(traj.sample(s_before).p.head<2>());
    control::LimitFlags pushing;
    pushing.F1_high = stuck;
    (void)g.update(t, z, pushing);
    if (stuck) min_sdot = std::fmin(min_sdot, g.state().sdot);
    if (t > 6.5) max_sdot = std::fmax(max_sdot, g.state().sdot);
    if (t > 5.8 && stuck) CHECK(g.state().s < 2.5);  // it waited for the robot
  }
  CHECK(min_sdot < 0.05);
  CHECK(max_sdot > 1.2);                      // caught up faster than real time
  DOUBLES_EQUAL(60.0 - T, g.state().s, 0.01);  // and the lag is gone
}

TEST(ReferenceGovernor, SaturatedThrustLowersTheRateAndAYawLimitHoldsIt) {
  const auto& traj = circle(5.0, 0.2);
  ReferenceGovernor<double> g;
  const double T = 0.002;
  g.init(GovernorConfig<double>{}, default_envelope(), traj.get(), 60.0, T);
  auto z_of = [&] { return Eigen::Vector2d(traj.sample(g.state().s).p.head<2>()); };
  control::LimitFlags thrust;
  thrust.F1_high = true;
  for (int k = 0; k < 1000; ++k) (void)g.update(k * T, z_of(), thrust);  // 2 s of F1 saturated forwards
  const double slowed = g.state().sdot;
  const double decelerating = g.state().sddot;
  CHECK(slowed < 0.5);
  control::LimitFlags yaw;
  yaw.F2_left = true;
  yaw.F1_high = true;  // cut because the yaw moment came first: slowing would not help
  for (int k = 1000; k < 2000; ++k) (void)g.update(k * T, z_of(), yaw);
  CHECK(g.state().sdot <= slowed + 0.05);  // held, not raised (the s_ddot already under way decays)
  // and not lowered further than the s_ddot under way takes it at the jerk bound: s_ddot^2 / (2 sdddot_max)
  CHECK(g.state().sdot >= slowed - (decelerating * decelerating / (2 * GovernorConfig<double>{}.sdddot_max_per_s2) + 0.01));
  for (int k = 2000; k < 6000; ++k) (void)g.update(k * T, z_of(), control::LimitFlags{});
  CHECK(g.state().sdot > 1.0);  // recovering and catching up
}

TEST(ReferenceGovernor, DisabledIsTheReferenceInTime) {
  const auto& traj = paper_polynomial();
  ReferenceGovernor<double> g;
  GovernorConfig<double> c;
  c.enabled = false;
  g.init(c, default_envelope(), traj.get(), 17.0, 0.002);
  for (double t : {0.0, 1.234, 16.0}) {
    const auto r = g.update(t, Eigen::Vector2d::Zero(), control::LimitFlags{});
    const auto e = traj.sample(t);
    CHECK(r.p == e.p && r.dp == e.dp && r.ddp == e.ddp && r.dddz == e.dddz);
  }
}

TEST(ReferenceGovernor, FixedPointFollowsDouble) {
  using Q = math::fixed::Q31_32;
  static trajectory::AnyTrajectory<Q> tq;
  trajectory::TrajectoryConfig<Q> cq;
  cq.type = trajectory::TrajectoryKind::kPolynomial;
  CHECK(tq.init(cq).ok());
  const auto& td = paper_polynomial();
  static ReferenceGovernor<Q> gq;
  static ReferenceGovernor<double> gd;
  math::ArithmeticEvents ev;
  {
    const math::ArithmeticScope<Q> scope(ev);
    gq.init(GovernorConfig<double>{}.cast<Q>(), default_envelope().cast<Q>(), tq.get(), Q(17), Q(0.002));
  }
  gd.init(GovernorConfig<double>{}, default_envelope(), td.get(), 17.0, 0.002);
  for (int k = 0; k < 3000; ++k) {
    trajectory::ReferenceSample<Q> rq;
    {
      const math::ArithmeticScope<Q> scope(ev);
      rq = gq.update(Q(k) * Q(0.002), math::Vec2<Q>(Q(1000), Q(0)), control::LimitFlags{});
    }
    const auto rd = gd.update(k * 0.002, Eigen::Vector2d(1000, 0), control::LimitFlags{});
    if (k % 100 != 0) continue;
    DOUBLES_EQUAL(gd.state().s, static_cast<double>(gq.state().s), 1e-4);
    DOUBLES_EQUAL(rd.p[1], static_cast<double>(rq.p[1]), 1e-3);
    DOUBLES_EQUAL(rd.dp[0], static_cast<double>(rq.dp[0]), 1e-3);
  }
  CHECK_EQUAL(0u, ev.total());
}
