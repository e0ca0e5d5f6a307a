// Circle of paper 4.1 (circle_trajectory.hpp).
#include <cmath>

#include "math/scalar_math.hpp"
#include "trajectory/circle_trajectory.hpp"
#include "trajectory_test_support.hpp"

using skid::trajectory::CircleConfig;
using skid::trajectory::CircleHeading;
using skid::trajectory::CircleTrajectory;
using skid::trajectory::ReferenceSample;
using skid::trajectory::test::check_derivatives;
using skid::trajectory::test::guarded_sample;

namespace {
constexpr double kPi = 3.14159265358979323846;

CircleTrajectory<double> make(double wr, CircleHeading heading, double xc = 0, double yc = 0, double rc = 10) {
  CircleTrajectory<double> c;
  CircleConfig<double> cfg;
  cfg.center_m[0] = xc;
  cfg.center_m[1] = yc;
  cfg.radius_m = rc;
  cfg.rate_radps = wr;
  cfg.heading = heading;
  CHECK_TRUE(c.init(cfg).ok());
  return c;
}
}  // namespace

TEST_GROUP(CircleTrajectory){};

TEST(CircleTrajectory, DefaultIsPaperCircleWr1) {
  const CircleConfig<double> cfg;
  DOUBLES_EQUAL(0.0, cfg.center_m[0], 0);
  DOUBLES_EQUAL(0.0, cfg.center_m[1], 0);
  DOUBLES_EQUAL(10.0, cfg.radius_m, 0);
  DOUBLES_EQUAL(1.0, cfg.rate_radps, 0);
  CHECK_TRUE(cfg.heading == CircleHeading::kAsWritten);
}

// Section 4.1: z_r = (rc cos(Wr t), rc sin(Wr t)), theta_r = Wr t exactly (no wrapping), Wr = 1, 2, 3.
TEST(CircleTrajectory, PaperCircleAsWritten) {
  for (const double wr : {1.0, 2.0, 3.0}) {
    const CircleTrajectory<double> c = make(wr, CircleHeading::kAsWritten);
    for (const double t : {0.0, 0.7, 5.0, 100.0}) {
      const ReferenceSample<double> r = guarded_sample(c, t);
      DOUBLES_EQUAL(10 * std::cos(wr * t), r.p(0), 1e-12);
      DOUBLES_EQUAL(10 * std::sin(wr * t), r.p(1), 1e-12);
      DOUBLES_EQUAL(wr * t, r.p(2), 0);
      DOUBLES_EQUAL(wr, r.dp(2), 0);
      DOUBLES_EQUAL(0.0, r.ddp(2), 0);
    }
  }
}

// Bound of d^k z/dt^k for k = 3..5 is rc Wr^5 (<= 2430 for Wr = 3); theta is linear in t.
TEST(CircleTrajectory, DerivativesMatchFiniteDifferences) {
  for (const double wr : {1.0, -2.0, 3.0}) {
    for (const CircleHeading mode : {CircleHeading::kAsWritten, CircleHeading::kTangent}) {
      const CircleTrajectory<double> c = make(wr, mode, 1.5, -2.0, 10.0);
      const double bound = 10 * std::pow(std::abs(wr), 5);
      const double scale = 12 + 10 * wr * wr + std::abs(wr) * 400;  // |p| incl. theta up to t ~ 100 s
      for (const double t : {0.0, 0.3, 2.1, 7.9, 31.0}) check_derivatives(c, t, 1e-4, bound, scale);
    }
  }
}

// Tangent mode: theta_r = atan2(Ydot, Xdot) modulo 2 pi, continuous (Wr t + sign(Wr) pi/2) for any t and
// sampling order, through many turns.
TEST(CircleTrajectory, TangentHeadingIsContinuousAtan2) {
  for (const double wr : {1.0, 3.0, -2.0}) {
    const CircleTrajectory<double> c = make(wr, CircleHeading::kTangent);
    const double offset = wr > 0 ? kPi / 2 : -kPi / 2;
    // Out-of-order times over ~10 turns.
    for (int k = 0; k < 200; ++k) {
      const double t = 0.1 * ((k * 73) % 200);
      const ReferenceSample<double> r = guarded_sample(c, t);
      DOUBLES_EQUAL(wr * t + offset, r.p(2), 1e-12);
      DOUBLES_EQUAL(0.0, skid::math::wrap_pi(r.p(2) - std::atan2(r.dp(1), r.dp(0))), 1e-12);
    }
  }
}

TEST(CircleTrajectory, AsWrittenIsQuarterTurnOffTheTangent) {
  const CircleTrajectory<double> c = make(1.0, CircleHeading::kAsWritten);
  const ReferenceSample<double> r = guarded_sample(c, 0.4);
  DOUBLES_EQUAL(-kPi / 2, skid::math::wrap_pi(r.p(2) - std::atan2(r.dp(1), r.dp(0))), 1e-12);
}

TEST(CircleTrajectory, RejectsInvalidConfig) {
  CircleConfig<double> cfg;
  cfg.radius_m = 0;
  STRCMP_EQUAL("radius_m", cfg.check().field);
  cfg = {};
  cfg.center_m[0] = std::nan("");
  STRCMP_EQUAL("center_m", cfg.check().field);
  cfg = {};
  cfg.rate_radps = 0;
  CHECK_TRUE(cfg.check().ok());  // as written: a fixed pose, heading defined
  cfg.heading = CircleHeading::kTangent;
  STRCMP_EQUAL("rate_radps", cfg.check().field);
  CircleTrajectory<double> c;
  CHECK_FALSE(c.init(cfg).ok());
  DOUBLES_EQUAL(1.0, c.config().rate_radps, 0);  // unchanged
}
