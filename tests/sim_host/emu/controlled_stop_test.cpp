// The controlled stop at the end of a run, closed loop (ControlNode + RobotEmulator on the in-memory bus, lock
// step): the master brakes the robot within supervisor.stop_decel_mps2 / stop_yaw_decel_radps2 through the
// allocation, then quick stop, the drives' report, NMT stop. Expectations from the limits alone: the robot
// is at standstill within max(v0 / a_max, w0 / alpha_max) plus a few periods; the braking the drives apply
// (the plant's F1, F2) never exceeds m a_max, J alpha_max by more than the torque grid's rounding; the
// plant's deceleration exceeds a_max by at most the rolling resistance's f_r g (eq. 5 with |tanh| <= 1).
#include <cmath>
#include <cstdint>
#include <vector>

#include "closed_loop_support.hpp"
#include "scenario/scenario_parser.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;

namespace {

struct StopRun {
  test::ClosedLoop loop;
  sim::Scenario sc;
};

void run_and_stop(StopRun& out, double decel_mps2, double yaw_decel_radps2) {
  out.sc = sim::load_scenario(SKID_SOURCE_DIR "/scenarios/atrv2-circle-tangent.yaml");
  sim::Scenario& sc = out.sc;
  sc.robot.duration_s = 4.0;
  sc.metrics.rms_window_s[1] = 4.0;
  sc.metrics.path_window_s[0] = 0.0;
  sc.metrics.path_window_s[1] = 4.0;
  sc.robot.output.log_period_s = 0.002;  // every cycle
  sc.robot.supervisor.stop_decel_mps2 = decel_mps2;
  sc.robot.supervisor.stop_yaw_decel_radps2 = yaw_decel_radps2;
  out.loop.run(sc);
}

}  // namespace

TEST_GROUP(ControlledStop){};

TEST(ControlledStop, BrakesToStandstillWithinTheLimitsThenQuickStopsTheDrivesToZeroTorque) {
  const double a_max = 2.0, alpha_max = 4.0;
  StopRun run;
  run_and_stop(run, a_max, alpha_max);
  CHECK(run.loop.outcome == app::LockstepOutcome::kFinished);
  const sim::Scenario& sc = run.sc;
  const double T = 0.002, m = sc.plant.vehicle.mass_kg, J = sc.plant.vehicle.inertia_kgm2;
  const double v0 = std::fabs(run.loop.last_run.truth[model::kVx]);
  const double w0 = std::fabs(run.loop.last_run.truth[model::kOmega]);
  CHECK(v0 > 1.0);  // a real stop: the robot moves at the end of the run

  // The torque grid: 0.1 % of the rated torque per wheel, rounded to the nearest step.
  const double q_wheel_nm = 0.5e-3 * sc.robot.motor.rated_torque_nm;
  const double q_F1 = 4.0 * q_wheel_nm / sc.robot.vehicle.wheel_radius_m;
  const double q_F2 = sc.robot.vehicle.tau_m * q_F1;

  // Standstill within the limits' time plus a margin of 3 periods (the cycle in progress, the feedback, the
  // band's last step).
  const double t_bound = std::fmax(v0 / a_max, w0 / alpha_max) + 3 * T;
  const std::size_t bound_periods = static_cast<std::size_t>(std::ceil(t_bound / T));
  const double band_v = sc.robot.supervisor.standstill_mps, band_w = sc.robot.supervisor.standstill_radps;
  std::size_t stopped_at = run.loop.stop.size();
  for (std::size_t i = 0; i < run.loop.stop.size(); ++i) {
    const sim::State& x = run.loop.stop[i].truth;
    if (std::fabs(x[model::kVx]) < band_v && std::fabs(x[model::kOmega]) < band_w) {
      stopped_at = i;
      break;
    }
  }
  CHECK(stopped_at < run.loop.stop.size());
  CHECK(stopped_at + 1 <= bound_periods);
  // The braking ended at standstill, not at its bound, and took as many periods as the plant (+- 2).
  CHECK_FALSE(run.loop.decel_timed_out);
  CHECK(run.loop.counters.braking_cycles + 2 >= stopped_at + 1);
  CHECK(run.loop.counters.braking_cycles <= stopped_at + 3);
  CHECK(run.loop.wait_began_us - run.loop.began_us <= static_cast<std::uint64_t>(t_bound * 1e6));

  // The applied braking within the limits; the deceleration within the limit plus the rolling resistance.
  double v_prev = run.loop.last_run.truth[model::kVx];
  double peak_F1 = 0;
  for (std::size_t i = 0; i < stopped_at; ++i) {
    const emu::PlantSample& s = run.loop.stop[i];
    CHECK(std::fabs(s.u_applied[0]) <= m * a_max + q_F1 + 1e-9);
    CHECK(std::fabs(s.u_applied[1]) <= J * alpha_max + q_F2 + 1e-9);
    CHECK(s.u_applied[0] * v_prev <= q_F1 * std::fabs(v_prev) + 1e-9);  // it brakes, never drives on
    peak_F1 = std::fmax(peak_F1, std::fabs(s.u_applied[0]));
    const double v = s.truth[model::kVx];
    const double decel = (std::fabs(v_prev) - std::fabs(v)) / T;
    CHECK(decel <= a_max + s.friction.fr * sc.plant.vehicle.gravity_mps2 + q_F1 / m + 0.05);
    v_prev = v;
  }
  CHECK(peak_F1 > 0.9 * m * a_max);  // the limit is used, not a gentler braking

  // Then the drives: quick stop, zero torque at the end.
  for (int w = 0; w < 4; ++w) DOUBLES_EQUAL(0.0, run.loop.final_targets_nm[w], 0.0);
  const emu::PlantSample& last = run.loop.stop.back();
  for (int w = 0; w < 4; ++w) DOUBLES_EQUAL(0.0, last.torque_applied.nm[w], 0.0);
}

TEST(ControlledStop, AGentlerLimitTakesProportionallyLonger) {
  StopRun fast, slow;
  run_and_stop(fast, 2.0, 4.0);
  run_and_stop(slow, 1.0, 4.0);
  CHECK(fast.loop.outcome == app::LockstepOutcome::kFinished);
  CHECK(slow.loop.outcome == app::LockstepOutcome::kFinished);
  // The same run up to the stop; the braking phase about twice as long at half the limit (the rolling
  // resistance, up to f_r g = 0.98 m/s^2, shortens both).
  DOUBLES_EQUAL(fast.loop.last_run.truth[model::kVx], slow.loop.last_run.truth[model::kVx], 0.0);
  CHECK(slow.loop.counters.braking_cycles > fast.loop.counters.braking_cycles * 5 / 4);
  const double v0 = std::fabs(slow.loop.last_run.truth[model::kVx]);
  CHECK(static_cast<double>(slow.loop.counters.braking_cycles) * 0.002 <= v0 / 1.0 + 0.006);
}
