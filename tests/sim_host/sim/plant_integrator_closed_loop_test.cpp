// Firmware mode in closed loop (control node, emulated drives and localization, in-memory bus) with the plant
// integrated by dopri5 at the default tolerance, against the same run with fixed-step RK4 at 1e-5 s, on 3 s of
// paper-poly with each controller. The controller reacts to each integrator's states, so a difference feeds back.
//
// The bound is not the tolerance's: in closed loop the wire's quantization dominates. The controller sees the
// state as the localization frames carry it (mm, mm/s, mrad steps) and sends INTEGER16 torque targets, so a
// difference of 1e-9 in the truth can move a measurement by one step, and the runs then part by what the loop
// makes of one quantum. The fixed-step runs show that spread themselves: RK4 at 1e-6 s and at 1e-4 s differ from
// RK4 at 1e-5 s by 1.6e-4 / 1.5e-4 m (IOL), 1.3e-2 / 1.6e-3 m (DFL), 4.9e-4 / 1.7e-3 m (backstepping), more than
// the integration error of any of them (open loop, docs/plant-integration.md: 6e-5 m at 1e-4 s), so a finer
// reference would not be a better one. dopri5 must stay within that spread: at most 2 times the difference of
// RK4 at the default 1e-4 s (measured 0.87, 1.45, 1.02 times; the 1e-6 s runs are left out for the test's time),
// and within 5 mm absolutely.
#include <algorithm>
#include <cmath>
#include <vector>

#include "scenario/scenario_parser.hpp"
#include "sim/controller_factory.hpp"
#include "sim/run.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;

namespace {

struct Trace final : sim::RunObserver {
  std::vector<sim::State> truth;
  void on_sample(const sim::RunSample& s) override { truth.push_back(s.truth); }
};

Trace run_firmware(sim::Scenario sc, control::ControllerKind kind, sim::PlantIntegrator integrator, double substep_s) {
  sc.plant.integrator = integrator;
  sc.timing.substep_s = substep_s;
  auto ctrl = sim::make_controller(sc, kind);
  Trace tr;
  const sim::RunResult r = sim::run_scenario(sc, sim::Mode::kFirmware, *ctrl, &tr);
  CHECK_TRUE(r.completed);
  return tr;
}

double max_position_difference(const Trace& a, const Trace& ref) {
  CHECK_EQUAL(ref.truth.size(), a.truth.size());
  double d = 0;
  for (std::size_t i = 0; i < ref.truth.size(); ++i)
    d = std::max(d, (a.truth[i].head<2>() - ref.truth[i].head<2>()).norm());
  return d;
}

sim::Scenario paper_poly_3s() {
  sim::Scenario sc = sim::load_scenario(SKID_SOURCE_DIR "/scenarios/paper-poly.yaml");
  sc.robot.duration_s = 3;
  sc.metrics.rms_window_s = {0, 3};
  return sc;
}

}  // namespace

TEST_GROUP(PlantIntegratorClosedLoop){};

TEST(PlantIntegratorClosedLoop, dopri5_stays_within_the_spread_of_fixed_step_rk4_with_each_controller) {
  const sim::Scenario sc = paper_poly_3s();
  for (auto kind : {control::ControllerKind::kIol, control::ControllerKind::kDfl, control::ControllerKind::kBackstepping}) {
    const Trace ref = run_firmware(sc, kind, sim::PlantIntegrator::kRk4, 1e-5);
    const Trace dp = run_firmware(sc, kind, sim::PlantIntegrator::kDopri5, 1e-4);
    const Trace coarse = run_firmware(sc, kind, sim::PlantIntegrator::kRk4, 1e-4);
    CHECK(ref.truth.size() > 250);  // 3 s at 10 ms
    const double d = max_position_difference(dp, ref);
    const double spread = max_position_difference(coarse, ref);
    CHECK(d <= 2 * spread);
    CHECK(d < 5e-3);  // [m]
    CHECK(d > 0);     // two integrators, not one run twice
  }
}

TEST(PlantIntegratorClosedLoop, rk4_at_its_default_substep_is_further_from_the_reference_than_dopri5_with_iol) {
  const sim::Scenario sc = paper_poly_3s();
  const auto kind = control::ControllerKind::kIol;
  const Trace ref = run_firmware(sc, kind, sim::PlantIntegrator::kRk4, 1e-5);
  const Trace dp = run_firmware(sc, kind, sim::PlantIntegrator::kDopri5, 1e-4);
  const Trace rk = run_firmware(sc, kind, sim::PlantIntegrator::kRk4, 1e-4);
  CHECK(max_position_difference(dp, ref) < max_position_difference(rk, ref));
}
