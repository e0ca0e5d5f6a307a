// The trajectories sampled in Q31.32: each kind agrees with its double sampling to the format's rounding
// (amplified by the time powers of the polynomial and the divisions of the tangent heading), with no
// arithmetic event, over the paper's runs.
#include <cmath>
#include <cstdio>

#include <Eigen/Core>

#include "math/fixed/q31_32.hpp"
#include "trajectory/any_trajectory.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;
using Q = math::fixed::Q31_32;

namespace {

double max_difference(const trajectory::ReferenceSample<Q>& q, const trajectory::ReferenceSample<double>& d) {
  double m = 0;
  m = std::fmax(m, (q.p.cast<double>() - d.p).cwiseAbs().maxCoeff());
  m = std::fmax(m, (q.dp.cast<double>() - d.dp).cwiseAbs().maxCoeff());
  m = std::fmax(m, (q.ddp.cast<double>() - d.ddp).cwiseAbs().maxCoeff());
  m = std::fmax(m, (q.dddz.cast<double>() - d.dddz).cwiseAbs().maxCoeff());
  return m;
}

/// Samples both over [0, duration] every 2 ms and returns the largest difference of any component.
double compare(const trajectory::TrajectoryConfig<double>& cfg, double duration_s) {
  static trajectory::AnyTrajectory<double> td;
  static trajectory::AnyTrajectory<Q> tq;
  math::ArithmeticEvents events;
  const math::ArithmeticScope<Q> scope(events);
  CHECK(td.init(cfg).ok());
  CHECK(tq.init(cfg.cast<Q>()).ok());
  double worst = 0;
  for (int k = 0; k * 0.002 <= duration_s; ++k) {
    const double t = 0.002 * k;
    worst = std::fmax(worst, max_difference(tq.sample(Q(t)), td.sample(t)));
  }
  LONGS_EQUAL(0, events.total());
  std::printf("\n  %-10s largest difference %.3g", trajectory::to_string(cfg.type), worst);
  return worst;
}

}  // namespace

TEST_GROUP(FixedPointTrajectories){};

TEST(FixedPointTrajectories, EveryKindFollowsItsDoubleSampling) {
  trajectory::TrajectoryConfig<double> cfg;
  cfg.type = trajectory::TrajectoryKind::kCircle;
  cfg.circle.rate_radps = 3;
  // Circle: t and w t rounded (w = 3: about 5 half-LSB on the argument), then multiplied by r w^3 = 270 in
  // the third derivative: 270 * 5 * 2^-33 = 1.6e-7.
  constexpr double kHalfLsb = 0x1.0p-33;
  CHECK(compare(cfg, 17) <= 270 * 6 * kHalfLsb);
  cfg.circle.heading = trajectory::CircleHeading::kTangent;
  CHECK(compare(cfg, 17) <= 270 * 6 * kHalfLsb);
  // Polynomial of paper 4.2: the coefficients 0.3 and -0.018 rounded by half an LSB, times t + t^2 + t^3 at
  // t = 17 (5219): 6.1e-7 on Y.
  cfg.type = trajectory::TrajectoryKind::kPolynomial;
  CHECK(compare(cfg, 17) <= 2 * 5219 * kHalfLsb);
  cfg.type = trajectory::TrajectoryKind::kSine;
  CHECK(compare(cfg, 20) <= 1e-7);
  cfg.type = trajectory::TrajectoryKind::kSpline;
  cfg.spline.push_back(0, 0, 0);
  cfg.spline.push_back(4, 8, 2);
  cfg.spline.push_back(8, 12, 9);
  cfg.spline.push_back(12, 20, 10);
  CHECK(compare(cfg, 12) <= 1e-7);
}
