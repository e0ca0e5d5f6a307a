// TrajectoryConfig / AnyTrajectory (trajectory_config.hpp, any_trajectory.hpp) and the float instantiation.
#include <cmath>

#include "trajectory/any_trajectory.hpp"
#include "trajectory/trajectory_config.hpp"
#include "trajectory_test_support.hpp"

using skid::trajectory::AnyTrajectory;
using skid::trajectory::CircleHeading;
using skid::trajectory::ReferenceSample;
using skid::trajectory::TrajectoryConfig;
using skid::trajectory::TrajectoryKind;
using skid::trajectory::test::guarded_sample;

namespace {
void fill_spline(TrajectoryConfig<double>& cfg) {
  cfg.spline.push_back(0.0, 0.0, 0.0);
  cfg.spline.push_back(2.0, 3.0, 1.0);
  cfg.spline.push_back(4.0, 5.0, -1.0);
  cfg.spline.push_back(7.0, 9.0, 0.0);
}

void check_same(const ReferenceSample<double>& a, const ReferenceSample<double>& b) {
  for (int i = 0; i < 3; ++i) {
    DOUBLES_EQUAL(a.p(i), b.p(i), 0);
    DOUBLES_EQUAL(a.dp(i), b.dp(i), 0);
    DOUBLES_EQUAL(a.ddp(i), b.ddp(i), 0);
  }
  DOUBLES_EQUAL(a.dddz(0), b.dddz(0), 0);
  DOUBLES_EQUAL(a.dddz(1), b.dddz(1), 0);
}
}  // namespace

TEST_GROUP(AnyTrajectory){};

TEST(AnyTrajectory, BuildsEachKindLikeTheConcreteType) {
  TrajectoryConfig<double> cfg;
  cfg.circle.rate_radps = 2;
  cfg.circle.heading = CircleHeading::kTangent;
  cfg.polynomial.heading_horizon_s = 30;
  cfg.sine.amplitude_m = 2;
  fill_spline(cfg);
  AnyTrajectory<double> any;
  CHECK_TRUE(any.kind() == TrajectoryKind::kCircle);

  cfg.type = TrajectoryKind::kCircle;
  CHECK_TRUE(cfg.check().ok());
  CHECK_TRUE(any.init(cfg).ok());
  skid::trajectory::CircleTrajectory<double> circle;
  CHECK_TRUE(circle.init(cfg.circle).ok());
  check_same(circle.sample(1.3), guarded_sample(any.get(), 1.3));
  CHECK_TRUE(any.pose(1.3) == any.sample(1.3).p);  // pose(): the sample's p, whichever kind

  cfg.type = TrajectoryKind::kPolynomial;
  CHECK_TRUE(any.init(cfg).ok());
  skid::trajectory::PolynomialTrajectory<double> poly;
  CHECK_TRUE(poly.init(cfg.polynomial).ok());
  check_same(poly.sample(4.2), guarded_sample(any.get(), 4.2));
  CHECK_TRUE(any.pose(4.2) == any.sample(4.2).p);  // pose(): the sample's p, whichever kind

  cfg.type = TrajectoryKind::kSine;
  CHECK_TRUE(any.init(cfg).ok());
  skid::trajectory::SineTrajectory<double> sine;
  CHECK_TRUE(sine.init(cfg.sine).ok());
  check_same(sine.sample(2.2), guarded_sample(any.get(), 2.2));
  CHECK_TRUE(any.pose(2.2) == any.sample(2.2).p);  // pose(): the sample's p, whichever kind

  cfg.type = TrajectoryKind::kSpline;
  CHECK_TRUE(any.init(cfg).ok());
  CHECK_TRUE(any.kind() == TrajectoryKind::kSpline);
  skid::trajectory::SplineTrajectory<double> spline;
  CHECK_TRUE(spline.init(cfg.spline).ok());
  check_same(spline.sample(5.5), guarded_sample(any.get(), 5.5));
  check_same(spline.sample(5.5), any.sample(5.5));
  CHECK_TRUE(any.pose(5.5) == any.sample(5.5).p);
}

TEST(AnyTrajectory, FailedInitKeepsThePreviousTrajectory) {
  TrajectoryConfig<double> cfg;
  cfg.type = TrajectoryKind::kSine;
  AnyTrajectory<double> any;
  CHECK_TRUE(any.init(cfg).ok());
  cfg.type = TrajectoryKind::kSpline;  // no waypoints
  STRCMP_EQUAL("waypoints", cfg.check().field);
  STRCMP_EQUAL("waypoints", any.init(cfg).field);
  CHECK_TRUE(any.kind() == TrajectoryKind::kSine);
  DOUBLES_EQUAL(0.5 * 3.0, any.sample(3.0).p(0), 1e-15);
  cfg.type = TrajectoryKind::kCircle;
  cfg.circle.radius_m = -1;
  STRCMP_EQUAL("radius_m", any.init(cfg).field);
  STRCMP_EQUAL("circle", skid::trajectory::to_string(cfg.type));
}

// Float against double. Tolerances: float's relative precision is 6e-8; arguments of cos/sin up to ~20 rad
// and positions up to ~60 m carry absolute errors of a few 1e-6 m; the spline's linear solve loses a few
// more digits. 1e-4 (relative to 1 + |value|) leaves margin without hiding a wrong formula.
TEST(AnyTrajectory, FloatInstantiationMatchesDouble) {
  TrajectoryConfig<double> cfg;
  cfg.circle.heading = CircleHeading::kTangent;
  cfg.circle.rate_radps = 3;
  cfg.polynomial.heading_horizon_s = 20;
  fill_spline(cfg);
  for (const TrajectoryKind kind :
       {TrajectoryKind::kCircle, TrajectoryKind::kPolynomial, TrajectoryKind::kSine, TrajectoryKind::kSpline}) {
    cfg.type = kind;
    AnyTrajectory<double> d;
    AnyTrajectory<float> f;
    CHECK_TRUE(d.init(cfg).ok());
    CHECK_TRUE(f.init(cfg.cast<float>()).ok());
    for (const double t : {0.0, 0.9, 3.3, 6.1}) {
      const ReferenceSample<double> rd = d.sample(t);
      const ReferenceSample<float> rf = f.sample(static_cast<float>(t));
      for (int i = 0; i < 3; ++i) {
        DOUBLES_EQUAL(rd.p(i), static_cast<double>(rf.p(i)), 1e-4 * (1 + std::abs(rd.p(i))));
        DOUBLES_EQUAL(rd.dp(i), static_cast<double>(rf.dp(i)), 1e-4 * (1 + std::abs(rd.dp(i))));
        DOUBLES_EQUAL(rd.ddp(i), static_cast<double>(rf.ddp(i)), 1e-4 * (1 + std::abs(rd.ddp(i))));
      }
      for (int i = 0; i < 2; ++i) {
        DOUBLES_EQUAL(rd.dddz(i), static_cast<double>(rf.dddz(i)), 1e-4 * (1 + std::abs(rd.dddz(i))));
      }
    }
  }
}
