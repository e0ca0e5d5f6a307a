// RobotPlant::advance_period with each integrator on a short open-loop run of paper-poly's plant (motor envelope
// on, beta = 100 s/m): torque targets held per 2 ms period, varied per period so that the wheels accelerate, turn,
// reverse and run into the envelope.
//   - rk4 through advance_period is advance() with period / substep substeps, bit for bit (what firmware mode,
//     skid-plant and the HIL identity rely on);
//   - dopri5 through advance_period is Dopri5Integrator on the model evaluated afresh at every stage, bit for bit
//     (the state terms kept from one span's last evaluation for the next span's first change nothing);
//   - dopri5 ends every period exactly at its boundary, and its truth error against RK4 at 1e-5 s is no larger
//     than that of RK4 at 1e-4 s (the default substep), with fewer right-hand side evaluations and no forced
//     steps (the friction's steep tanh does not make the step control chatter).
#include <algorithm>
#include <cmath>
#include <vector>

#include "model/friction.hpp"
#include "model/input_map.hpp"
#include "plant/dopri5_integrator.hpp"
#include "plant/robot_plant.hpp"
#include "scenario/scenario_parser.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;

namespace {

constexpr double kPeriodS = 2e-3;
constexpr int kPeriods = 750;  // 1.5 s

sim::Scenario scenario() { return sim::load_scenario(SKID_SOURCE_DIR "/scenarios/paper-poly.yaml"); }

model::WheelTorques<double> targets(int k) {
  const double t = k * kPeriodS;
  const double left = 40 + 90 * std::sin(2 * M_PI * 0.7 * t);
  const double right = 50 + 90 * std::cos(2 * M_PI * 1.1 * t);
  return {{left, right, right, left}};
}

struct Run {
  std::vector<sim::State> at_boundaries;
  sim::AdaptiveStats stats;
  bool ends_on_boundaries = true;
  std::uint64_t calls = 0;
};

Run integrate(const sim::Scenario& sc, sim::RobotPlantConfig cfg) {
  const sim::Plant plant(sc.plant.vehicle, sc.plant.beta, sc.terrain);
  sim::RobotPlant robot(plant, cfg, sc.initial_state);
  Run r;
  for (int k = 0; k < kPeriods; ++k) {
    robot.set_torque_targets(targets(k));
    double last_t = -1;
    robot.advance_period(kPeriodS, [&](double t_rel_s, double, const sim::State& x) {
      ++r.calls;
      last_t = t_rel_s;
      if (!(x == robot.state())) r.ends_on_boundaries = false;
      return true;
    });
    if (!(std::fabs(last_t - kPeriodS) <= 1e-15)) r.ends_on_boundaries = false;
    r.at_boundaries.push_back(robot.state());
  }
  r.stats = robot.integration_stats();
  return r;
}

sim::RobotPlantConfig rk4(const sim::Scenario& sc, double substep_s) {
  sim::RobotPlantConfig c = sim::robot_plant_config(sc);
  c.integrator = sim::PlantIntegrator::kRk4;
  c.substep_s = substep_s;
  return c;
}

/// Largest |difference| per state component over the period boundaries.
sim::State max_error(const Run& a, const Run& ref) {
  sim::State e = sim::State::Zero();
  for (std::size_t k = 0; k < ref.at_boundaries.size(); ++k)
    e = e.cwiseMax((a.at_boundaries[k] - ref.at_boundaries[k]).cwiseAbs());
  return e;
}

}  // namespace

TEST_GROUP(RobotPlantIntegrator){};

TEST(RobotPlantIntegrator, rk4_over_a_period_is_advance_with_its_substeps_bit_for_bit) {
  const sim::Scenario sc = scenario();
  const sim::Plant plant(sc.plant.vehicle, sc.plant.beta, sc.terrain);
  sim::RobotPlant a(plant, rk4(sc, 1e-4), sc.initial_state), b(plant, rk4(sc, 1e-4), sc.initial_state);
  for (int k = 0; k < 200; ++k) {
    a.set_torque_targets(targets(k));
    b.set_torque_targets(targets(k));
    int calls = 0;
    a.advance_period(kPeriodS, [&](double, double h, const sim::State&) {
      ++calls;
      CHECK_EQUAL(1e-4, h);
      return true;
    });
    b.advance(20, [](double, const sim::State&) { return true; });
    CHECK_EQUAL(20, calls);
    CHECK_TRUE(a.state() == b.state());
  }
  CHECK(a.state()[model::kVx] > 0.1);  // the run moved
}

TEST(RobotPlantIntegrator, dopri5_is_at_least_as_accurate_as_rk4_at_the_default_substep) {
  const sim::Scenario sc = scenario();
  const Run ref = integrate(sc, rk4(sc, 1e-5));
  const Run today = integrate(sc, rk4(sc, 1e-4));
  sim::RobotPlantConfig cfg = sim::robot_plant_config(sc);
  cfg.integrator = sim::PlantIntegrator::kDopri5;
  const Run dp = integrate(sc, cfg);

  CHECK_TRUE(dp.ends_on_boundaries);
  const sim::State e_rk4 = max_error(today, ref), e_dp = max_error(dp, ref);
  for (int i = 0; i < 6; ++i) CHECK(e_dp[i] <= e_rk4[i]);
  CHECK(e_rk4.head<2>().maxCoeff() > 1e-9);  // the reference differs from RK4 at 1e-4 s at all
  CHECK(e_dp.head<2>().maxCoeff() < 1e-4);   // [m]

  CHECK_EQUAL(static_cast<std::uint64_t>(kPeriods), dp.stats.periods);
  CHECK_EQUAL(0u, dp.stats.forced);
  CHECK(dp.stats.rejected * 4 < dp.stats.accepted);      // no chattering
  CHECK(dp.stats.rhs_evals < 4u * 20u * kPeriods / 2u);  // fewer evaluations than RK4's 4 per substep, by half
  CHECK_EQUAL(dp.stats.accepted, dp.calls);
  CHECK(ref.at_boundaries.back()[model::kVx] > 0.1 || ref.at_boundaries.back()[model::kOmega] > 0.1);
}

namespace {

/// dx/dt at x for held targets, every part evaluated afresh from the model: the envelope at x's wheel speeds
/// (limit() per wheel), the side forces and inputs, the terrain and friction at x.
struct FreshRhs {
  const sim::Plant* plant;
  const model::MotorEnvelope<double>* motor;
  model::WheelTorques<double> targets;
  int calls = 0;
};

void fresh_rhs(void* p, const sim::State& x, sim::State& dxdt) {
  FreshRhs& r = *static_cast<FreshRhs*>(p);
  ++r.calls;
  const model::VehicleParams<double>& v = r.plant->vehicle();
  const model::WheelSlip<double> w = model::wheel_slip(v, x[model::kVx], x[model::kVy], x[model::kOmega]);
  const double speed[4] = {w.vx1 / v.wheel_radius_m, w.vx2 / v.wheel_radius_m, w.vx2 / v.wheel_radius_m,
                           w.vx1 / v.wheel_radius_m};
  model::WheelTorques<double> applied;
  for (int i = 0; i < 4; ++i) applied.nm[i] = r.motor->limit(r.targets.nm[i], speed[i]);
  sim::Input u;
  model::side_forces_to_inputs(v, model::wheel_torques_to_side_forces(v, applied), u[0], u[1]);
  dxdt = r.plant->derivative(x, u);
}

}  // namespace

// RobotPlant keeps what depends on the state alone (friction, terrain, the heading's sine and cosine) from a
// span's last evaluation for the next span's first, where only the targets are new: the same bits as evaluating
// every stage afresh, period after period, with the targets changing every period.
TEST(RobotPlantIntegrator, dopri5_over_periods_is_the_integrator_on_the_model_evaluated_afresh_bit_for_bit) {
  const sim::Scenario sc = scenario();
  const sim::Plant plant(sc.plant.vehicle, sc.plant.beta, sc.terrain);
  sim::RobotPlantConfig cfg = sim::robot_plant_config(sc);
  cfg.integrator = sim::PlantIntegrator::kDopri5;
  CHECK_TRUE(cfg.motor.enabled);
  sim::RobotPlant robot(plant, cfg, sc.initial_state);
  sim::Dopri5Integrator reference(cfg.tolerance);
  FreshRhs rhs{&plant, &cfg.motor, {{0, 0, 0, 0}}};
  sim::State x = sc.initial_state;
  const auto no_check = [](void*, double, double, const sim::State&) { return true; };
  for (int k = 0; k < kPeriods; ++k) {
    robot.set_torque_targets(targets(k));
    rhs.targets = targets(k);
    robot.advance_period(kPeriodS, [](double, double, const sim::State&) { return true; });
    reference.advance(fresh_rhs, &rhs, x, kPeriodS, no_check, nullptr);
    CHECK_TRUE(robot.state() == x);
  }
  CHECK_EQUAL(reference.stats().rhs_evals, robot.integration_stats().rhs_evals);
  CHECK_EQUAL(static_cast<std::uint64_t>(rhs.calls), reference.stats().rhs_evals);
  CHECK(robot.integration_stats().rejected > 0);  // the envelope and the slip made the step control work
  CHECK(x[model::kVx] > 0.1 || x[model::kOmega] > 0.1);
}
