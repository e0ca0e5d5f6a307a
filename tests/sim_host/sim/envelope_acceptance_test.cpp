// The envelope's promises (docs/envelope.md), closed loop: firmware mode over the in-memory bus with the default
// motor model, each controller with the scenario's own gains.
//   - feasible references (the atrv2-* scenarios within the envelope, the yard loop, and references of this file
//     at other speeds and friction): RMS of z against the reference in time within 1.5 x + 0.05 m of the same
//     controller with the motor limits off;
//   - the paper's references, which the motors cannot follow in time: bounded, no spin (|omega| <= 4 rad/s), never
//     above the motors' top speed; the path followed where it can be (paper-poly after 3 s: path RMS <= 0.3 m; the
//     tangent circle at W = 1 after 5 s: <= 0.5 m);
//   - the stretch that cannot be followed in time (atrv2-poly-bump): RMS <= 0.5 m and the lag recovered.
#include <cmath>
#include <cstdio>
#include <string>

#include "check/reference_check.hpp"
#include "scenario/scenario_parser.hpp"
#include "sim/controller_factory.hpp"
#include "sim/run.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;

namespace {

sim::Scenario builtin(const std::string& name) {
  return sim::load_scenario(std::string(SKID_SOURCE_DIR "/scenarios/") + name + ".yaml");
}

constexpr control::ControllerKind kAll[] = {control::ControllerKind::kIol, control::ControllerKind::kDfl,
                                            control::ControllerKind::kBackstepping};

sim::RunResult firmware_run(const sim::Scenario& sc, control::ControllerKind kind) {
  auto ctrl = sim::make_controller(sc, kind);
  return sim::run_scenario(sc, sim::Mode::kFirmware, *ctrl, nullptr);
}

double position_rms(const sim::RunResult& r) { return std::hypot(r.rms[0], r.rms[1]); }

/// The feasible-reference promise on one scenario, for the given controllers.
template <class Kinds>
void check_within_free_run(const sim::Scenario& sc, const Kinds& kinds) {
  sim::Scenario free = sc;
  free.robot.motor.enabled = false;
  for (control::ControllerKind kind : kinds) {
    const sim::RunResult bounded = firmware_run(sc, kind);
    const sim::RunResult unbounded = firmware_run(free, kind);
    const std::string what = std::string(sc.robot.name) + " " + control::to_string(kind);
    CHECK_TEXT(bounded.completed, (what + ": " + bounded.failure).c_str());
    CHECK_TEXT(unbounded.completed, (what + " (no motor limits): " + unbounded.failure).c_str());
    const double limit = 1.5 * position_rms(unbounded) + 0.05;
    if (!(position_rms(bounded) <= limit))
      std::printf("%s: RMS %.4f m, without motor limits %.4f m\n", what.c_str(), position_rms(bounded),
                  position_rms(unbounded));
    CHECK_TEXT(position_rms(bounded) <= limit, what.c_str());
  }
}

/// The paper's references with the default motors: bounded, no spin, within the top speed.
sim::RunResult check_bounded(const sim::Scenario& sc, control::ControllerKind kind) {
  const sim::RunResult r = firmware_run(sc, kind);
  const std::string what = std::string(sc.robot.name) + " " + control::to_string(kind);
  CHECK_TEXT(r.completed, (what + ": " + r.failure).c_str());
  CHECK_TEXT(r.max_abs_omega_radps <= 4.0, what.c_str());
  CHECK_TEXT(r.max_wheel_speed_radps <= sc.robot.motor.no_load_speed_radps, what.c_str());
  return r;
}

}  // namespace

TEST_GROUP(EnvelopeAcceptance){};

TEST(EnvelopeAcceptance, FeasibleScenariosTrackAsWithoutMotorLimits) {
  for (const char* name : {"atrv2-poly", "atrv2-sine", "atrv2-yard-ice", "example-yard-loop"})
    check_within_free_run(builtin(name), kAll);
}

TEST(EnvelopeAcceptance, FeasibleReferencesOfOtherSpeedsAndFriction) {
  // The slowed polynomial driven at 1.5 m/s along X (a flatter curve) on mu = 0.5.
  sim::Scenario fast = builtin("atrv2-poly");
  fast.robot.trajectory.polynomial.x_coeffs[1] = 1.5;
  fast.robot.duration_s = 25;
  fast.metrics.rms_window_s = {0, 25};
  fast.metrics.path_window_s = {3, 25};
  fast.terrain.mu = 0.5;
  CHECK_TRUE(sim::check_reference(fast).feasible());
  check_within_free_run(fast, kAll);
}

TEST(EnvelopeAcceptance, PaperPolynomialIsBoundedAndFollowsThePath) {
  const sim::Scenario sc = builtin("paper-poly");
  for (control::ControllerKind kind : kAll) {
    const sim::RunResult r = check_bounded(sc, kind);
    CHECK_TEXT(r.path_rms_m <= 0.3, control::to_string(kind));
  }
}

TEST(EnvelopeAcceptance, TangentCircleIsBoundedAndFollowsThePath) {
  const sim::Scenario sc = builtin("atrv2-circle-tangent");
  for (control::ControllerKind kind : kAll) {
    const sim::RunResult r = check_bounded(sc, kind);
    CHECK_TEXT(r.path_rms_m <= 0.5, control::to_string(kind));
  }
}

TEST(EnvelopeAcceptance, PapersOtherReferencesStayBounded) {
  // With the heading as written the circles ask for sideways motion: bounded and no spin is what counts.
  for (const char* name : {"paper-circle-w1", "paper-circle-w2", "paper-circle-w3"})
    for (control::ControllerKind kind : kAll) (void)check_bounded(builtin(name), kind);
  // paper-sine: without the yaw-rate guard (allocation.max_yaw_rate_radps) the DFL reached |omega| = 4.9 rad/s
  // on the mu = 1.8 stretch; with it every controller stays below 4.
  for (control::ControllerKind kind : kAll) (void)check_bounded(builtin("paper-sine"), kind);
}

TEST(EnvelopeAcceptance, BumpIsCrossedWithinHalfAMetreAndTheLagRecovered) {
  // The slowed polynomial over the paper's bump, with the scenario's own gains and allocation: bounded, no spin,
  // within the top speed; the position RMS against the reference in time <= 0.5 m, and the reference time back
  // at t by the end (the governor's lag t - s within one control period).
  const sim::Scenario sc = builtin("atrv2-poly-bump");
  const double period_s = 1.0 / sc.robot.timing.rate_hz;
  for (control::ControllerKind kind : kAll) {
    const sim::RunResult r = check_bounded(sc, kind);
    if (!(position_rms(r) <= 0.5 && r.lag_end_s <= period_s))
      std::printf("atrv2-poly-bump %s: RMS %.4f m, lag at the end %.3f s\n", control::to_string(kind), position_rms(r),
                  r.lag_end_s);
    CHECK_TEXT(position_rms(r) <= 0.5, control::to_string(kind));
    CHECK_TEXT(r.lag_end_s <= period_s, control::to_string(kind));
  }
}
