// Clamped cubic spline through waypoints (spline_trajectory.hpp).
#include <cmath>
#include <limits>
#include <string>

#include "math/scalar_math.hpp"
#include "support/config_path.hpp"
#include "trajectory/spline_trajectory.hpp"
#include "trajectory_test_support.hpp"

using skid::trajectory::kMaxWaypoints;
using skid::trajectory::ReferenceSample;
using skid::trajectory::SplineConfig;
using skid::trajectory::SplineTrajectory;
using skid::trajectory::test::check_derivatives;
using skid::trajectory::test::guarded_sample;
using skid::test::path_of;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// A global cubic: the clamped spline through its samples with its exact end velocities is the cubic itself
// (the clamped interpolant is unique and cubics are in the spline space).
double cx(double t) { return 1.0 + 2.0 * t - 0.3 * t * t + 0.05 * t * t * t; }
double cy(double t) { return -0.5 + 0.4 * t + 0.2 * t * t - 0.02 * t * t * t; }
double dcx(double t) { return 2.0 - 0.6 * t + 0.15 * t * t; }
double dcy(double t) { return 0.4 + 0.4 * t - 0.06 * t * t; }

SplineConfig<double> cubic_config() {
  SplineConfig<double> cfg;
  for (const double t : {0.0, 0.7, 1.1, 2.5, 3.0, 4.6, 6.0}) cfg.push_back(t, cx(t), cy(t));
  cfg.start_velocity_given = true;
  cfg.start_velocity_mps << dcx(0.0), dcy(0.0);
  cfg.end_velocity_given = true;
  cfg.end_velocity_mps << dcx(6.0), dcy(6.0);
  return cfg;
}

// Irregular waypoints, chord end velocities.
SplineConfig<double> zigzag_config() {
  SplineConfig<double> cfg;
  cfg.push_back(0.0, 0.0, 0.0);
  cfg.push_back(1.0, 1.0, 0.5);
  cfg.push_back(2.5, 2.0, -0.5);
  cfg.push_back(3.0, 2.8, 0.2);
  cfg.push_back(4.5, 4.0, 1.5);
  cfg.push_back(6.0, 5.5, 1.0);
  return cfg;
}

// Two turns around a circle of radius 5 m: a waypoint every 30 deg, one per 0.5 s, tangent end velocities.
SplineConfig<double> loop_config() {
  SplineConfig<double> cfg;
  const double w = (kPi / 6) / 0.5;
  for (int i = 0; i <= 24; ++i) {
    const double t = 0.5 * i;
    cfg.push_back(t, 5 * std::cos(w * t), 5 * std::sin(w * t));
  }
  cfg.start_velocity_given = true;
  cfg.start_velocity_mps << 0.0, 5 * w;
  cfg.end_velocity_given = true;
  cfg.end_velocity_mps << 0.0, 5 * w;
  return cfg;
}
}  // namespace

TEST_GROUP(SplineTrajectory){};

TEST(SplineTrajectory, ReproducesAGlobalCubic) {
  SplineTrajectory<double> s;
  CHECK_TRUE(s.init(cubic_config()).ok());
  for (const double t : {0.0, 0.3, 1.05, 2.0, 3.7, 5.99, 6.0}) {
    const ReferenceSample<double> r = guarded_sample(s, t);
    DOUBLES_EQUAL(cx(t), r.p(0), 1e-12);
    DOUBLES_EQUAL(cy(t), r.p(1), 1e-12);
    DOUBLES_EQUAL(dcx(t), r.dp(0), 1e-12);
    DOUBLES_EQUAL(dcy(t), r.dp(1), 1e-12);
    DOUBLES_EQUAL(-0.6 + 0.3 * t, r.ddp(0), 1e-11);
    DOUBLES_EQUAL(0.3, r.dddz(0), 1e-10);
    DOUBLES_EQUAL(-0.12, r.dddz(1), 1e-10);
    DOUBLES_EQUAL(std::atan2(dcy(t), dcx(t)), r.p(2), 1e-12);
  }
}

TEST(SplineTrajectory, PassesThroughWaypointsWithClampedEnds) {
  const SplineConfig<double> cfg = zigzag_config();
  SplineTrajectory<double> s;
  CHECK_TRUE(s.init(cfg).ok());
  LONGS_EQUAL(6, s.waypoint_count());
  for (int i = 0; i < cfg.count; ++i) {
    const ReferenceSample<double> r = guarded_sample(s, cfg.waypoints[i].t_s);
    DOUBLES_EQUAL(cfg.waypoints[i].x_m, r.p(0), 1e-12);
    DOUBLES_EQUAL(cfg.waypoints[i].y_m, r.p(1), 1e-12);
  }
  // Chord end velocities: (z1 - z0)/1 = (1, 0.5) and (z5 - z4)/1.5 = (1, -1/3).
  const ReferenceSample<double> a = guarded_sample(s, 0.0);
  DOUBLES_EQUAL(1.0, a.dp(0), 1e-12);
  DOUBLES_EQUAL(0.5, a.dp(1), 1e-12);
  const ReferenceSample<double> b = guarded_sample(s, 6.0);
  DOUBLES_EQUAL(1.0, b.dp(0), 1e-12);
  DOUBLES_EQUAL(-1.0 / 3.0, b.dp(1), 1e-12);
  // Given end velocities.
  SplineConfig<double> given = cfg;
  given.start_velocity_given = true;
  given.start_velocity_mps << 0.3, -0.7;
  given.end_velocity_given = true;
  given.end_velocity_mps << 2.0, 0.0;
  CHECK_TRUE(s.init(given).ok());
  DOUBLES_EQUAL(0.3, guarded_sample(s, 0.0).dp(0), 1e-12);
  DOUBLES_EQUAL(-0.7, guarded_sample(s, 0.0).dp(1), 1e-12);
  DOUBLES_EQUAL(2.0, guarded_sample(s, 6.0).dp(0), 1e-12);
  DOUBLES_EQUAL(0.0, guarded_sample(s, 6.0).dp(1), 1e-12);
}

TEST(SplineTrajectory, TwoWaypointsWithChordEndsIsAStraightLine) {
  SplineConfig<double> cfg;
  cfg.push_back(1.0, 2.0, 3.0);
  cfg.push_back(3.0, 6.0, 2.0);
  SplineTrajectory<double> s;
  CHECK_TRUE(s.init(cfg).ok());
  for (const double t : {1.0, 1.5, 2.9}) {
    const ReferenceSample<double> r = guarded_sample(s, t);
    DOUBLES_EQUAL(2.0 + 2.0 * (t - 1), r.p(0), 1e-12);
    DOUBLES_EQUAL(3.0 - 0.5 * (t - 1), r.p(1), 1e-12);
    DOUBLES_EQUAL(std::atan2(-0.5, 2.0), r.p(2), 1e-12);
    DOUBLES_EQUAL(0.0, r.ddp(0), 1e-12);
    DOUBLES_EQUAL(0.0, r.dp(2), 1e-12);
  }
}

// Left and right limits at each interior knot, delta = 1e-7 s: z, z', z'' differ by at most
// 2 delta max|next derivative| (the jerk is piecewise constant and may jump: the spline is C2, not C3).
TEST(SplineTrajectory, C2ContinuousAtKnots) {
  const SplineConfig<double> cfg = zigzag_config();
  SplineTrajectory<double> s;
  CHECK_TRUE(s.init(cfg).ok());
  const double delta = 1e-7;
  bool jerk_jumps = false;
  for (int i = 1; i + 1 < cfg.count; ++i) {
    const double t = cfg.waypoints[i].t_s;
    const ReferenceSample<double> l = guarded_sample(s, t - delta);
    const ReferenceSample<double> r = guarded_sample(s, t + delta);
    const double jerk = std::max(l.dddz.cwiseAbs().maxCoeff(), r.dddz.cwiseAbs().maxCoeff());
    const double acc = std::max(l.ddp.head<2>().cwiseAbs().maxCoeff(), r.ddp.head<2>().cwiseAbs().maxCoeff());
    const double vel = std::max(l.dp.head<2>().cwiseAbs().maxCoeff(), r.dp.head<2>().cwiseAbs().maxCoeff());
    for (int k = 0; k < 2; ++k) {
      DOUBLES_EQUAL(l.p(k), r.p(k), 2 * delta * vel + 1e-12);
      DOUBLES_EQUAL(l.dp(k), r.dp(k), 2 * delta * acc + 1e-12);
      DOUBLES_EQUAL(l.ddp(k), r.ddp(k), 2 * delta * jerk + 1e-10);
      if (std::abs(l.dddz(k) - r.dddz(k)) > 1e-3) jerk_jumps = true;
    }
    DOUBLES_EQUAL(l.p(2), r.p(2), 1e-5);  // heading continuous across the knot (and its table entry)
  }
  CHECK_TRUE(jerk_jumps);  // the knots are real: the spline is not one cubic
}

// Inside segments (t at least 2h from a knot) the spline is a cubic: z'''' = 0, so the difference quotients of
// z are exact up to rounding. The heading's 3rd..5th derivatives near the test times, evaluated symbolically
// on the same clamped splines built independently (scipy CubicSpline), reach 134 (zigzag, t = 2.7 s) and
// 1.3 (loop).
TEST(SplineTrajectory, DerivativesMatchFiniteDifferences) {
  SplineTrajectory<double> s;
  CHECK_TRUE(s.init(zigzag_config()).ok());
  for (const double t : {0.4, 1.7, 2.7, 3.6, 5.2}) check_derivatives(s, t, 1e-4, 300.0, 20.0);
  CHECK_TRUE(s.init(loop_config()).ok());
  for (const double t : {0.2, 3.3, 7.7, 11.8}) check_derivatives(s, t, 1e-4, 10.0, 50.0);
}

// Two turns: the random-access heading equals a forward, sequential unwrap of atan2(Ydot, Xdot) and grows by
// about 4 pi, crossing +-pi four times.
TEST(SplineTrajectory, LoopHeadingIsContinuousOutOfOrder) {
  SplineTrajectory<double> s;
  CHECK_TRUE(s.init(loop_config()).ok());
  constexpr int kSteps = 1200;  // t in [0, 12] s
  double forward[kSteps + 1];
  double theta = kPi / 2;
  for (int k = 0; k <= kSteps; ++k) {
    const ReferenceSample<double> r = s.sample(0.01 * k);
    theta = skid::math::unwrap_near(std::atan2(r.dp(1), r.dp(0)), theta);
    forward[k] = theta;
  }
  DOUBLES_EQUAL(kPi / 2 + 4 * kPi, forward[kSteps], 1e-9);
  for (int i = 0; i <= kSteps; ++i) {
    const int k = (i * 701) % (kSteps + 1);
    DOUBLES_EQUAL(forward[k], guarded_sample(s, 0.01 * k).p(2), 1e-12);
  }
}

// pose() is sample().p to the bit (the simulation's tracking error uses it at every plant step): on the loop
// whose heading unwraps over two turns, the cubic and the zigzag, before the first waypoint, on and between the
// knots, and after the last; and NaN (the start's continuation) and an empty trajectory.
TEST(SplineTrajectory, PoseIsTheSamplesPoseBitForBit) {
  SplineTrajectory<double> loop, cubic, zigzag;
  CHECK_TRUE(loop.init(loop_config()).ok());
  CHECK_TRUE(cubic.init(cubic_config()).ok());
  CHECK_TRUE(zigzag.init(zigzag_config()).ok());
  const auto same = [](const SplineTrajectory<double>& s, double t) {
    const Eigen::Vector3d p = s.sample(t).p;
    const Eigen::Vector3d q = s.pose(t);
    for (int i = 0; i < 3; ++i) CHECK_TRUE(p(i) == q(i) || (std::isnan(p(i)) && std::isnan(q(i))));
  };
  int compared = 0;
  for (const SplineTrajectory<double>* s : {&loop, &cubic, &zigzag}) {
    for (double t = -2.0; t <= 15.0; t += 0.0031) {
      same(*s, t);
      ++compared;
    }
    for (const double t : {0.0, 0.5, 0.7, 1.0, 1.1, 2.5, 3.0, 4.5, 4.6, 6.0, 12.0}) same(*s, t);
    same(*s, std::numeric_limits<double>::quiet_NaN());
  }
  CHECK(compared > 15000);
  const SplineTrajectory<double> empty;
  CHECK_TRUE(empty.pose(1.0) == empty.sample(1.0).p);
}

// Beyond the last waypoint (and before the first): constant velocity along the end tangent.
TEST(SplineTrajectory, ContinuesAtConstantVelocityOutsideTheWaypoints) {
  SplineTrajectory<double> s;
  CHECK_TRUE(s.init(loop_config()).ok());
  const double v = 5 * (kPi / 6) / 0.5;
  const ReferenceSample<double> end = guarded_sample(s, 12.0);
  for (const double dt : {0.5, 3.0, 100.0}) {
    const ReferenceSample<double> r = guarded_sample(s, 12.0 + dt);
    DOUBLES_EQUAL(5.0, r.p(0), 1e-9);
    DOUBLES_EQUAL(v * dt, r.p(1), 1e-9);
    DOUBLES_EQUAL(end.p(2), r.p(2), 1e-12);
    DOUBLES_EQUAL(v, r.dp(1), 1e-12);
    DOUBLES_EQUAL(0.0, r.dp(2), 0);
    DOUBLES_EQUAL(0.0, r.ddp(1), 0);
    DOUBLES_EQUAL(0.0, r.dddz(1), 0);
  }
  const ReferenceSample<double> before = guarded_sample(s, -2.0);
  DOUBLES_EQUAL(5.0, before.p(0), 1e-12);
  DOUBLES_EQUAL(-2.0 * v, before.p(1), 1e-12);
  DOUBLES_EQUAL(kPi / 2, before.p(2), 1e-12);
}

TEST(SplineTrajectory, RejectsBadWaypointsNamingTheField) {
  SplineTrajectory<double> s;
  SplineConfig<double> cfg;
  cfg.push_back(0.0, 0.0, 0.0);
  STRCMP_EQUAL("waypoints", s.init(cfg).field);  // one waypoint
  cfg.push_back(1.0, 1.0, 0.0);
  cfg.push_back(1.0, 2.0, 0.0);  // t not increasing
  STRCMP_EQUAL("waypoints[2].t_s", path_of(s.init(cfg)).c_str());
  cfg.waypoints[2].t_s = 0.5;
  STRCMP_EQUAL("waypoints[2].t_s", path_of(s.init(cfg)).c_str());
  cfg.waypoints[2].t_s = 2.0;
  cfg.waypoints[1].x_m = std::nan("");
  STRCMP_EQUAL("waypoints[1].x_m", path_of(s.init(cfg)).c_str());
  cfg.waypoints[1].x_m = 1.0;
  cfg.end_velocity_given = true;
  cfg.end_velocity_mps << kInf, 0.0;
  STRCMP_EQUAL("end_velocity_mps", cfg.check().field);
  cfg.end_velocity_mps << 1.0, 0.0;
  CHECK_TRUE(s.init(cfg).ok());
  LONGS_EQUAL(3, s.waypoint_count());

  SplineConfig<double> many;
  for (int i = 0; i < kMaxWaypoints; ++i) CHECK_TRUE(many.push_back(i, i, 0.0));
  CHECK_TRUE(s.init(many).ok());
  CHECK_FALSE(many.push_back(kMaxWaypoints, kMaxWaypoints, 0.0));
  const skid::config::ConfigError e = s.init(many);
  STRCMP_EQUAL("waypoints", e.field);
  STRCMP_EQUAL("a list of 2 to 64 entries [t_s, x_m, y_m], t_s [0, 1e5], x_m [-1e6, 1e6], y_m [-1e6, 1e6]", e.allowed);
  LONGS_EQUAL(0, s.waypoint_count());
}

TEST(SplineTrajectory, RejectsZeroSpeedNamingTheSegment) {
  SplineTrajectory<double> s;
  // Repeated first position: the chord start velocity is zero at t = 0.
  SplineConfig<double> cfg;
  cfg.push_back(0.0, 0.0, 0.0);
  cfg.push_back(1.0, 0.0, 0.0);
  cfg.push_back(2.0, 1.0, 0.0);
  cfg.push_back(3.0, 2.0, 0.0);
  STRCMP_EQUAL("waypoints[0]", path_of(s.init(cfg)).c_str());
  DOUBLES_EQUAL(0.0, s.failure_time_s(), 1e-12);
  // Given zero end velocity: at rest at the last waypoint, in the segment from waypoint 2.
  cfg.waypoints[1].x_m = 0.5;
  cfg.end_velocity_given = true;
  cfg.end_velocity_mps << 0.0, 0.0;
  STRCMP_EQUAL("waypoints[2]", path_of(s.init(cfg)).c_str());
  DOUBLES_EQUAL(3.0, s.failure_time_s(), 1e-12);
  // Stop-and-go in the middle: x goes 0 -> 1 -> 1 (held) -> 2; the speed vanishes inside segment 1 or 2.
  SplineConfig<double> stop;
  stop.push_back(0.0, 0.0, 0.0);
  stop.push_back(1.0, 1.0, 0.0);
  stop.push_back(2.0, 1.0, 0.0);
  stop.push_back(3.0, 2.0, 0.0);
  const skid::config::ConfigError e = s.init(stop);
  CHECK_FALSE(e.ok());
  CHECK_TRUE(path_of(e) == "waypoints[1]" || path_of(e) == "waypoints[2]");
  CHECK_TRUE(s.failure_time_s() >= 1.0 && s.failure_time_s() <= 3.0);
  // A rejected init leaves the trajectory empty.
  LONGS_EQUAL(0, s.waypoint_count());
  DOUBLES_EQUAL(0.0, s.sample(1.0).p.norm(), 0);
}

// A loop squeezed into one 0.25 s segment turns by more than pi/2 per cell (1/16 of the segment).
TEST(SplineTrajectory, RejectsTooFastTurn) {
  SplineConfig<double> cfg;
  cfg.push_back(0.0, 0.0, 0.0);
  cfg.push_back(0.25, 0.01, 0.0);
  cfg.start_velocity_given = true;
  cfg.start_velocity_mps << 0.0, 5.0;
  cfg.end_velocity_given = true;
  cfg.end_velocity_mps << 0.0, -5.0;
  SplineTrajectory<double> s;
  const skid::config::ConfigError e = s.init(cfg);
  STRCMP_EQUAL("waypoints[0]", path_of(e).c_str());
}
