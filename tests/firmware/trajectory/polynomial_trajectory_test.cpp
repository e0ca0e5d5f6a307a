// Polynomial path of paper 4.2 and general polynomials (polynomial_trajectory.hpp).
#include <cmath>

#include "math/scalar_math.hpp"
#include "trajectory/polynomial_trajectory.hpp"
#include "trajectory_test_support.hpp"

using skid::trajectory::evaluate_polynomial;
using skid::trajectory::PolynomialCoefficients;
using skid::trajectory::PolynomialConfig;
using skid::trajectory::PolynomialTrajectory;
using skid::trajectory::PolynomialValue;
using skid::trajectory::ReferenceSample;
using skid::trajectory::test::check_derivatives;
using skid::trajectory::test::guarded_sample;

namespace {
constexpr double kPi = 3.14159265358979323846;

// X = (t-2)^2 - 1, Y = (t-2)^3 - (t-2): a loop; with s = t - 2, z' = (2s, 3s^2 - 1) never vanishes and the
// tangent turns from atan2(11, -4) at t = 0 through pi (s = -1/sqrt 3), 3 pi/2 (s = 0), 2 pi (s = 1/sqrt 3)
// towards 5 pi/2: the raw atan2 jumps at +-pi.
PolynomialConfig<double> loop_config() {
  PolynomialConfig<double> cfg;
  cfg.x_coeffs = {3, -4, 1, 0, 0, 0, 0, 0};
  cfg.y_coeffs = {-6, 11, -6, 1, 0, 0, 0, 0};
  cfg.heading_horizon_s = 20;
  return cfg;
}
}  // namespace

TEST_GROUP(PolynomialTrajectory){};

TEST(PolynomialTrajectory, EvaluationMatchesDirectSums) {
  const PolynomialCoefficients<double> c{0.5, -1.0, 2.0, 0.25, -0.125, 0.01, -0.002, 0.0003};
  for (const double t : {-1.3, 0.0, 0.8, 2.5}) {
    double f = 0, df = 0, ddf = 0, dddf = 0;
    for (int k = 0; k < 8; ++k) {
      f += c[k] * std::pow(t, k);
      if (k >= 1) df += k * c[k] * std::pow(t, k - 1);
      if (k >= 2) ddf += k * (k - 1) * c[k] * std::pow(t, k - 2);
      if (k >= 3) dddf += k * (k - 1) * (k - 2) * c[k] * std::pow(t, k - 3);
    }
    const PolynomialValue<double> v = evaluate_polynomial(c, t);
    DOUBLES_EQUAL(f, v.f, 1e-12);
    DOUBLES_EQUAL(df, v.df, 1e-12);
    DOUBLES_EQUAL(ddf, v.ddf, 1e-11);
    DOUBLES_EQUAL(dddf, v.dddf, 1e-11);
    const skid::trajectory::PolynomialSlope<double> s = skid::trajectory::evaluate_polynomial_slope(c, t);
    CHECK_TRUE(s.f == v.f && s.df == v.df);  // the same recurrences: to the bit
  }
}

// Section 4.2: X = 3t, Y = -0.018 t^3 + 0.3 t^2 + 0.3 t, theta_r = atan2(Ydot, Xdot).
TEST(PolynomialTrajectory, PaperPath) {
  const PolynomialTrajectory<double> traj;  // default config = paper 4.2
  for (const double t : {0.0, 2.0, 8.5, 17.0}) {
    const ReferenceSample<double> r = guarded_sample(traj, t);
    const double yd = -0.054 * t * t + 0.6 * t + 0.3;
    DOUBLES_EQUAL(3 * t, r.p(0), 1e-12);
    DOUBLES_EQUAL(-0.018 * t * t * t + 0.3 * t * t + 0.3 * t, r.p(1), 1e-12);
    DOUBLES_EQUAL(std::atan2(yd, 3.0), r.p(2), 1e-14);
    DOUBLES_EQUAL(3.0, r.dp(0), 1e-14);
    DOUBLES_EQUAL(yd, r.dp(1), 1e-12);
    DOUBLES_EQUAL(-0.108 * t + 0.6, r.ddp(1), 1e-12);
    DOUBLES_EQUAL(-0.108, r.dddz(1), 1e-14);
    DOUBLES_EQUAL(0.0, r.dddz(0), 0);
  }
}

// |d^k p/dt^k|, k = 3..5, within 2e-4 s of the test times (evaluated symbolically from the closed forms):
// paper path below 0.05 (theta = atan(Ydot/3)); loop: z''' = (0, 6), the heading's up to 363 (t = 2.6 s).
TEST(PolynomialTrajectory, DerivativesMatchFiniteDifferences) {
  const PolynomialTrajectory<double> paper;
  for (const double t : {0.5, 3.3, 9.0, 16.0}) check_derivatives(paper, t, 1e-4, 1.0, 200.0);
  PolynomialTrajectory<double> loop;
  CHECK_TRUE(loop.init(loop_config()).ok());
  for (const double t : {0.4, 1.5, 2.0, 2.6, 4.0}) check_derivatives(loop, t, 1e-4, 1000.0, 100.0);
}

// Random-access heading of the loop equals a forward, sequential unwrap of atan2 on a fine grid.
TEST(PolynomialTrajectory, LoopHeadingIsContinuousOutOfOrder) {
  PolynomialTrajectory<double> traj;
  CHECK_TRUE(traj.init(loop_config()).ok());
  constexpr int kSteps = 1000;  // t in [0, 10] s
  double forward[kSteps + 1];
  double theta = std::atan2(11.0, -4.0);
  for (int k = 0; k <= kSteps; ++k) {
    const double s = 0.01 * k - 2.0;
    theta = skid::math::unwrap_near(std::atan2(3 * s * s - 1, 2 * s), theta);
    forward[k] = theta;
  }
  DOUBLES_EQUAL(3 * kPi / 2, forward[200], 1e-12);  // t = 2: z' = (0, -1)
  for (int i = 0; i <= kSteps; ++i) {
    const int k = (i * 617) % (kSteps + 1);  // a permutation of 0..kSteps
    DOUBLES_EQUAL(forward[k], guarded_sample(traj, 0.01 * k).p(2), 1e-12);
  }
}

// pose() is sample().p to the bit (the simulation's tracking error uses it at every plant step), on the paper's
// path and on the loop whose raw heading wraps, before the start, within and beyond the heading table's horizon,
// with the leading coefficients zero or not.
TEST(PolynomialTrajectory, PoseIsTheSamplesPoseBitForBit) {
  PolynomialTrajectory<double> loop, full;
  CHECK_TRUE(loop.init(loop_config()).ok());
  PolynomialConfig<double> cfg;
  cfg.x_coeffs = {0.5, 1.0, 0.2, 0.25, -0.125, 0.01, -0.002, 0.0003};
  cfg.heading_horizon_s = 5;
  CHECK_TRUE(full.init(cfg).ok());
  const PolynomialTrajectory<double> paper;
  int compared = 0;
  const PolynomialTrajectory<double>* const trajectories[] = {&paper, &loop, &full};
  for (const PolynomialTrajectory<double>* traj : trajectories) {
    for (double t = -1.0; t <= 130.0; t += 0.0137) {
      const Eigen::Vector3d p = traj->sample(t).p;
      const Eigen::Vector3d q = traj->pose(t);
      for (int i = 0; i < 3; ++i) CHECK_TRUE(p(i) == q(i) || (std::isnan(p(i)) && std::isnan(q(i))));
      ++compared;
    }
  }
  CHECK(compared > 20000);
}

TEST(PolynomialTrajectory, RejectsInvalidConfig) {
  PolynomialConfig<double> cfg;
  cfg.x_coeffs = {0, 0, 1, 0, 0, 0, 0, 0};  // X = t^2, Y = 0: at rest at t = 0
  cfg.y_coeffs = {};
  STRCMP_EQUAL("x_coeffs", cfg.check().field);
  cfg = {};
  cfg.y_coeffs[7] = std::nan("");
  STRCMP_EQUAL("y_coeffs", cfg.check().field);
  cfg = {};
  cfg.heading_horizon_s = 0;
  STRCMP_EQUAL("heading_horizon_s", cfg.check().field);
  // The loop turns at up to 2 rad/s: a 1000 s horizon gives cells of 0.98 s and > pi/2 per cell.
  cfg = loop_config();
  cfg.heading_horizon_s = 1000;
  STRCMP_EQUAL("heading_horizon_s", cfg.check().field);
  PolynomialTrajectory<double> traj;
  CHECK_FALSE(traj.init(cfg).ok());
  DOUBLES_EQUAL(3.0, traj.config().x_coeffs[1], 0);  // unchanged (paper default)
}
