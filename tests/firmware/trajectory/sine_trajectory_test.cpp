// Sine path of paper 4.3 (sine_trajectory.hpp).
#include <cmath>
#include <limits>

#include "math/scalar_math.hpp"
#include "trajectory/sine_trajectory.hpp"
#include "trajectory_test_support.hpp"

using skid::trajectory::ReferenceSample;
using skid::trajectory::SineConfig;
using skid::trajectory::SineTrajectory;
using skid::trajectory::test::check_derivatives;
using skid::trajectory::test::guarded_sample;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
}

TEST_GROUP(SineTrajectory){};

// Section 4.3: X = b t, Y = a sin(b t), a = 3 m, b = 0.5; theta_r = atan2(Ydot, Xdot) = atan(3 cos(t/2)).
TEST(SineTrajectory, PaperPath) {
  const SineTrajectory<double> traj;  // default config = paper 4.3
  for (const double t : {0.0, 1.0, 6.2, 20.0}) {
    const ReferenceSample<double> r = guarded_sample(traj, t);
    DOUBLES_EQUAL(0.5 * t, r.p(0), 1e-14);
    DOUBLES_EQUAL(3 * std::sin(0.5 * t), r.p(1), 1e-14);
    DOUBLES_EQUAL(std::atan(3 * std::cos(0.5 * t)), r.p(2), 1e-14);
    DOUBLES_EQUAL(1.5 * std::cos(0.5 * t), r.dp(1), 1e-14);
    DOUBLES_EQUAL(-0.375 * std::cos(0.5 * t), r.dddz(1), 1e-14);
  }
}

// |d^k p/dt^k|, k = 3..5, within 2e-4 s of the test times (evaluated symbolically from the closed forms):
// Y's are <= 3 * 0.5^3; the heading's reach 25 (paper path, near t = 2.9 s) and 280 (backward path, t = 1.1 s).
TEST(SineTrajectory, DerivativesMatchFiniteDifferences) {
  const SineTrajectory<double> paper;
  for (const double t : {0.3, 2.9, 7.0, 13.1}) check_derivatives(paper, t, 1e-4, 50.0, 20.0);
  SineConfig<double> cfg;
  cfg.x0_m = 2;
  cfg.y0_m = -1;
  cfg.vx_mps = -0.8;
  cfg.amplitude_m = 1.5;
  cfg.w_radps = 1.2;
  cfg.phase_rad = 0.4;
  SineTrajectory<double> back;
  CHECK_TRUE(back.init(cfg).ok());
  // Heading near pi: the raw atan2 jumps at +-pi here, the difference quotient of theta would fail if it did.
  for (const double t : {0.1, 1.1, 2.5, 4.0}) check_derivatives(back, t, 1e-4, 500.0, 20.0);
}

TEST(SineTrajectory, BackwardHeadingStaysNearPi) {
  SineConfig<double> cfg;
  cfg.vx_mps = -0.5;
  SineTrajectory<double> traj;
  CHECK_TRUE(traj.init(cfg).ok());
  for (int k = 0; k < 100; ++k) {
    const double t = 0.37 * ((k * 41) % 100);
    const ReferenceSample<double> r = guarded_sample(traj, t);
    CHECK_TRUE(std::abs(r.p(2) - kPi) < kPi / 2);
    DOUBLES_EQUAL(0.0, skid::math::wrap_pi(r.p(2) - std::atan2(r.dp(1), r.dp(0))), 1e-13);
  }
}

TEST(SineTrajectory, RejectsInvalidConfig) {
  SineConfig<double> cfg;
  cfg.vx_mps = 0;
  STRCMP_EQUAL("vx_mps", cfg.check().field);
  cfg = {};
  cfg.amplitude_m = kInf;
  STRCMP_EQUAL("amplitude_m", cfg.check().field);
  cfg = {};
  cfg.phase_rad = std::nan("");
  STRCMP_EQUAL("phase_rad", cfg.check().field);
}
