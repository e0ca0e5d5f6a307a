// The feasibility check (skid-sim check) against hand-computed cases: a straight line at known speeds, a
// skid-turn on mu = 1.8 and on mu = 0.9, the paper's circle with the heading as written (sideways motion).
#include <cmath>
#include <string>

#include "check/reference_check.hpp"
#include "scenario/scenario_parser.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;

namespace {

sim::Scenario scenario(const std::string& trajectory, const std::string& terrain = "{type: constant, mu: 0.9, fr: 0.1}") {
  return sim::parse_scenario("name: t\nduration_s: 10\ninitial_state: {vx_mps: 1}\ntrajectory: " + trajectory +
                                 "\nterrain: " + terrain + "\n",
                             "test.yaml");
}

// The drives' torque limit 0x6072 = round(1000 peak / rated) per mille of the rated torque 30 N m.
constexpr double kCapNm = 3333 * 30.0 / 1000;
constexpr double kMass = 116, kG = 9.81, kA = 0.37, kB = 0.55, kTau = 0.315, kD0 = 0.18, kR = 0.2, kBeta = 100;

}  // namespace

TEST_GROUP(ReferenceCheck){};

TEST(ReferenceCheck, StraightLineAtOneMetrePerSecond) {
  // X = t, Y = 0: heading 0, no turn. F1 = R_x = f_r m g / 2 (tanh(beta 1) + tanh(beta 1)) = 113.80 N, F2 = 0,
  // each wheel F1 / 4 * r = 5.69 N m at 1 / 0.2 = 5 rad/s.
  const sim::FeasibilityReport r = sim::check_reference(scenario("{type: polynomial, x_coeffs: [0, 1], y_coeffs: [0]}"));
  CHECK_TRUE(r.feasible());
  STRCMP_EQUAL("verdict: feasible", r.verdict().c_str());
  const sim::ReferencePoint& p = r.points.at(300);
  DOUBLES_EQUAL(3.0, p.t_s, 1e-12);
  const double Rx = 0.1 * kMass * kG / 2 * 2 * std::tanh(kBeta * 1.0);
  DOUBLES_EQUAL(Rx, p.F1_n, 1e-9);
  DOUBLES_EQUAL(113.796, p.F1_n, 1e-3);
  DOUBLES_EQUAL(0.0, p.F2_nm, 1e-9);
  for (double t : p.torque_nm) DOUBLES_EQUAL(Rx / 4 * kR, t, 1e-9);
  DOUBLES_EQUAL(5.0, p.wheel_speed_radps[0], 1e-12);
  DOUBLES_EQUAL(5.0, p.wheel_speed_radps[1], 1e-12);
  DOUBLES_EQUAL(0.0, p.sideways_mps, 1e-12);
  // At 5 rad/s the motoring line (133 N m) is above the drives' 0x6072 limit: 3333 per mille of the rated 30 N m,
  // 99.99 N m per wheel, F1 up to 4 * 99.99 / 0.2 = 1999.8 N.
  DOUBLES_EQUAL(4 * kCapNm / kR, p.F1_range_n[1], 1e-9);
}

TEST(ReferenceCheck, StraightLineAtTwoAndAHalfMetresPerSecondIsWithinTheMotoringLine) {
  // 12.5 rad/s: the motoring limit 200 (1 - 12.5 / 15) = 33.3 N m per wheel, F1 up to 4 * 33.3 / 0.2 = 667 N.
  const sim::FeasibilityReport r =
      sim::check_reference(scenario("{type: polynomial, x_coeffs: [0, 2.5], y_coeffs: [0]}"));
  CHECK_TRUE(r.feasible());
  DOUBLES_EQUAL(4 * 200.0 * (1 - 12.5 / 15) / kR, r.points.at(10).F1_range_n[1], 1e-9);
}

TEST(ReferenceCheck, StraightLineAboveTheTopSpeed) {
  // 3.2 m/s: 16 rad/s at the wheels, beyond the 15 rad/s (3 m/s) where the motoring torque vanishes.
  const sim::FeasibilityReport r =
      sim::check_reference(scenario("{type: polynomial, x_coeffs: [0, 3.2], y_coeffs: [0]}"));
  CHECK_FALSE(r.feasible());
  STRCMP_EQUAL("verdict: infeasible from t = 0.00 s: speed 3.20 m/s above the motors' top speed 3.00 m/s",
               r.verdict().c_str());
  bool thrust = false, wheel = false;
  for (const sim::EnvelopeStretch& s : r.stretches) {
    DOUBLES_EQUAL(0.0, s.t0_s, 0);
    DOUBLES_EQUAL(10.0, s.t1_s, 1e-9);
    thrust = thrust || s.reason == sim::EnvelopeReason::kThrust;  // no motoring torque left at 16 rad/s
    wheel = wheel || s.reason == sim::EnvelopeReason::kWheelSpeed;
  }
  CHECK_TRUE(thrust && wheel);
  CHECK(r.text().find("| 0.00 | 10.00 | speed 3.20 m/s above") != std::string::npos);
}

TEST(ReferenceCheck, SkidTurnOnHighFriction) {
  // Circle of radius 2 m at 0.25 rad/s, tangent heading: vx = 0.5 m/s, omega = 0.25 rad/s, z without lateral
  // slip so vy = -d0 omega. M_r of (7) with vy1 = vy + a omega, vy3 = vy - b omega; the rolling term vanishes
  // (both sides roll forwards). The drives give at most 2 tau (2 * 99.99 / 0.2) * 2 = 629.94 N m at these wheel
  // speeds (the 0x6072 limit of 99.99 N m per wheel, well below the motoring line).
  const std::string circle = "{type: circle, radius_m: 2, rate_radps: 0.25, heading: tangent}";
  const double w = 0.25, vy = -kD0 * w;
  auto moment = [&](double mu) {
    const double fr_part = 0.1 * kTau * kMass * kG / 2 *
                           (std::tanh(kBeta * (0.5 + kTau * w)) - std::tanh(kBeta * (0.5 - kTau * w)));
    return mu * kA * kB * kMass * kG / (kA + kB) * (std::tanh(kBeta * (vy + kA * w)) - std::tanh(kBeta * (vy - kB * w))) +
           fr_part;
  };
  const sim::FeasibilityReport high = sim::check_reference(scenario(circle, "{type: constant, mu: 1.8, fr: 0.1}"));
  const sim::ReferencePoint& p = high.points.at(100);
  DOUBLES_EQUAL(moment(1.8), p.skid_moment_nm, 1e-6);
  DOUBLES_EQUAL(906.0, p.skid_moment_nm, 1.0);
  DOUBLES_EQUAL(moment(1.8), p.F2_nm, 1e-6);  // constant yaw rate: no inertial part
  DOUBLES_EQUAL(2 * kTau * 2 * (2 * kCapNm / (2 * kR)), p.F2_range_nm[1], 1e-9);
  CHECK_FALSE(high.feasible());
  STRCMP_EQUAL("verdict: infeasible from t = 0.00 s: skid-turn moment 906 N m above the 630 N m the drives give (mu = 1.80)",
               high.verdict().c_str());
  // With the yaw moment first (the default) the check advises the thrust-first allocation; with it, it does not.
  STRCMP_CONTAINS("allocation.priority: thrust keeps the speed", high.advice().c_str());
  STRCMP_CONTAINS(high.advice().c_str(), high.text().c_str());
  sim::Scenario thrust_first = scenario(circle, "{type: constant, mu: 1.8, fr: 0.1}");
  thrust_first.robot.allocation.priority = control::AllocationPriority::kThrust;
  STRCMP_EQUAL("", sim::check_reference(thrust_first).advice().c_str());
  // The same turn on mu = 0.9 needs 453 N m: feasible.
  const sim::FeasibilityReport low = sim::check_reference(scenario(circle));
  DOUBLES_EQUAL(moment(0.9), low.points.at(100).skid_moment_nm, 1e-6);
  CHECK_TRUE(low.feasible());
  STRCMP_EQUAL("", low.advice().c_str());
}

TEST(ReferenceCheck, ThePapersCircleAsWrittenAsksForSidewaysMotion) {
  const sim::Scenario sc = sim::load_scenario(SKID_SOURCE_DIR "/scenarios/paper-circle-w1.yaml");
  const sim::FeasibilityReport r = sim::check_reference(sc);
  CHECK_FALSE(r.feasible());
  bool sideways = false;
  for (const sim::EnvelopeStretch& s : r.stretches) sideways = sideways || s.reason == sim::EnvelopeReason::kSideways;
  CHECK_TRUE(sideways);
  // theta_r = W t is the radius' angle: z moves at R W = 10 m/s straight across the heading.
  DOUBLES_EQUAL(10.0, std::fabs(r.points.at(50).sideways_mps), 1e-9);
  DOUBLES_EQUAL(0.0, r.points.at(50).vx_mps, 1e-9);
}
