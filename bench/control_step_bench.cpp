// Speed of the control steps, the plant's RK4 step and whole scenarios (Google Benchmark). Figures only,
// no thresholds. Run: build/host/bench/control_step_bench (or bench/run-bench for these plus callgrind counts).
#include <benchmark/benchmark.h>

#include <string>

#include "control/backstepping_controller.hpp"
#include "control/dfl_controller.hpp"
#include "control/iol_controller.hpp"
#include "math/fixed/q31_32.hpp"
#include "plant/plant.hpp"
#include "scenario/scenario_parser.hpp"
#include "sim/controller_factory.hpp"
#include "sim/run.hpp"
#include "trajectory/polynomial_trajectory.hpp"

namespace {

using namespace skid;

template <class S, class C, class G>
void BM_ControlStep(benchmark::State& st) {
  trajectory::PolynomialTrajectory<S> traj;
  traj.init(trajectory::PolynomialConfig<S>{});
  const control::ControllerModel<S> model{};
  C ctrl(model, G{});
  model::StateVector<S> x;
  x << S(0.1), S(-0.1), S(0.17), S(0.5), S(0.5), S(-2.2);
  ctrl.reset(traj.sample(S(0)), x);
  // Precomputed references so that only the step is timed.
  trajectory::ReferenceSample<S> refs[64];
  for (int i = 0; i < 64; ++i) refs[i] = traj.sample(S(i) * S(0.1));
  int i = 0;
  for (auto _ : st) {
    const auto out = ctrl.step(refs[i & 63], x, S(0.002));
    benchmark::DoNotOptimize(out);
    ++i;
  }
  st.SetItemsProcessed(st.iterations());
}

BENCHMARK_TEMPLATE(BM_ControlStep, double, control::IolController<double>, control::IolGains<double>)->Name("step/iol/double");
BENCHMARK_TEMPLATE(BM_ControlStep, float, control::IolController<float>, control::IolGains<float>)->Name("step/iol/float");
BENCHMARK_TEMPLATE(BM_ControlStep, double, control::DflController<double>, control::DflGains<double>)->Name("step/dfl/double");
BENCHMARK_TEMPLATE(BM_ControlStep, float, control::DflController<float>, control::DflGains<float>)->Name("step/dfl/float");
BENCHMARK_TEMPLATE(BM_ControlStep, double, control::BacksteppingController<double>, control::BacksteppingGains<double>)
    ->Name("step/backstepping/double");
BENCHMARK_TEMPLATE(BM_ControlStep, float, control::BacksteppingController<float>, control::BacksteppingGains<float>)
    ->Name("step/backstepping/float");
using Q = math::fixed::Q31_32;
BENCHMARK_TEMPLATE(BM_ControlStep, Q, control::IolController<Q>, control::IolGains<Q>)->Name("step/iol/fixed");
BENCHMARK_TEMPLATE(BM_ControlStep, Q, control::DflController<Q>, control::DflGains<Q>)->Name("step/dfl/fixed");
BENCHMARK_TEMPLATE(BM_ControlStep, Q, control::BacksteppingController<Q>, control::BacksteppingGains<Q>)
    ->Name("step/backstepping/fixed");

void BM_PlantRk4Step(benchmark::State& st) {
  const sim::Plant plant(model::VehicleParams<double>{}, 100.0, sim::TerrainMap{});
  sim::State x;
  x << 0, 0, 0.3, 1.2, 0.1, 0.5;
  const sim::Input u(150.0, 40.0);
  for (auto _ : st) {
    x = plant.rk4_step(x, u, 1e-4);
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_PlantRk4Step)->Name("plant/rk4_step");

void BM_Scenario(benchmark::State& st, sim::Mode mode) {
  const sim::Scenario sc = sim::load_scenario(SKID_SOURCE_DIR "/scenarios/paper-poly.yaml");
  double simulated = 0;
  for (auto _ : st) {
    auto ctrl = sim::make_controller(sc, control::ControllerKind::kIol);
    const auto r = sim::run_scenario(sc, mode, *ctrl, nullptr);
    benchmark::DoNotOptimize(r);
    simulated += sc.robot.duration_s;
  }
  // Simulated seconds per wall second ("real-time factor").
  st.counters["sim_s_per_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_Scenario, paper_mode, sim::Mode::kPaper)->Name("scenario/paper-poly/iol/paper")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Scenario, firmware_mode, sim::Mode::kFirmware)
    ->Name("scenario/paper-poly/iol/firmware")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
