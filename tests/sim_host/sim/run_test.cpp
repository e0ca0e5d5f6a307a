// The runner: determinism, divergence reports, the RMS window, firmware mode against paper mode, RK4 order.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "apps/run_outputs.hpp"
#include "plant/plant.hpp"
#include "scenario/scenario_parser.hpp"
#include "sim/controller_factory.hpp"
#include "sim/error_accumulator.hpp"
#include "sim/run.hpp"
#include "support/temp_dir.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;

namespace {
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

sim::Scenario builtin(const char* name) { return sim::load_scenario(std::string(SKID_SOURCE_DIR "/scenarios/") + name + ".yaml"); }

}  // namespace

TEST_GROUP(Run){};

TEST(Run, TwoRunsWriteIdenticalBytes) {
  sim::Scenario sc = builtin("paper-poly");
  sc.robot.duration_s = 3.0;
  sc.metrics.rms_window_s[1] = 3.0;
  for (sim::Mode mode : {sim::Mode::kPaper, sim::Mode::kFirmware})
    for (auto kind : {control::ControllerKind::kIol, control::ControllerKind::kDfl, control::ControllerKind::kBackstepping}) {
      const test::TempDir dir_a("a"), dir_b("b");
      const std::string &a = dir_a.path(), &b = dir_b.path();
      const auto ra = sim::run_one(sc, kind, mode, a);
      const auto rb = sim::run_one(sc, kind, mode, b);
      const std::string ca = slurp(ra.control_csv), cb = slurp(rb.control_csv);
      CHECK(ca.size() > 1000);
      CHECK(ca == cb);
      CHECK(slurp(ra.plant_csv) == slurp(rb.plant_csv));
    }
}

TEST(Run, DivergenceStopsWithTimeAndReason) {
  sim::Scenario sc = builtin("paper-poly");
  sc.divergence.max_position_error_m = 0.05;  // the initial error is 0.18 m (z is d0 ahead of G)
  auto ctrl = sim::make_controller(sc, control::ControllerKind::kIol);
  const sim::RunResult r = sim::run_scenario(sc, sim::Mode::kPaper, *ctrl, nullptr);
  CHECK_FALSE(r.completed);
  STRCMP_CONTAINS("diverged at t = 0.0000 s", r.failure.c_str());
  STRCMP_CONTAINS("divergence.max_position_error_m", r.failure.c_str());
}

TEST(Run, NonFiniteStateIsReported) {
  sim::Scenario sc = builtin("paper-poly");
  sc.initial_state[model::kVy] = kNan;
  auto ctrl = sim::make_controller(sc, control::ControllerKind::kDfl);
  const sim::RunResult r = sim::run_scenario(sc, sim::Mode::kFirmware, *ctrl, nullptr);
  CHECK_FALSE(r.completed);
  STRCMP_CONTAINS("not finite", r.failure.c_str());
}

TEST(Run, FirmwareModeAtHighRateWithoutLimitsApproachesPaperMode) {
  sim::Scenario sc = builtin("paper-poly");
  sc.robot.timing.rate_hz = 10000;  // one substep per period
  sc.robot.motor.enabled = false;
  for (auto kind : {control::ControllerKind::kIol, control::ControllerKind::kDfl, control::ControllerKind::kBackstepping}) {
    auto c1 = sim::make_controller(sc, kind);
    auto c2 = sim::make_controller(sc, kind);
    const auto p = sim::run_scenario(sc, sim::Mode::kPaper, *c1, nullptr);
    const auto f = sim::run_scenario(sc, sim::Mode::kFirmware, *c2, nullptr);
    CHECK(p.completed && f.completed);
    for (int i = 0; i < 3; ++i) DOUBLES_EQUAL(p.rms[i], f.rms[i], 0.02 * p.rms[i]);
  }
}

TEST(Run, ErrorAccumulatorIntegratesTheSquareOverTheWindow) {
  // p_tilde_x = sin(t): RMS over [0, 2 pi] is 1/sqrt(2); p_tilde_y = t: RMS over [1, 2] is sqrt(7/3).
  sim::ErrorAccumulator wx(0.0, 2 * M_PI), wy(1.0, 2.0);
  for (int i = 0; i <= 100000; ++i) {
    const double t = 2 * M_PI * i / 100000.0;
    wx.add(t, Eigen::Vector3d(std::sin(t), 0, 0));
    wy.add(t, Eigen::Vector3d(0, t, 0));
  }
  DOUBLES_EQUAL(1.0 / std::sqrt(2.0), wx.rms()[0], 1e-8);
  DOUBLES_EQUAL(std::sqrt(7.0 / 3.0), wy.rms()[1], 1e-8);
  DOUBLES_EQUAL(1.0, wy.covered_s(), 1e-12);
}

TEST(Run, PlantRk4IsFourthOrder) {
  // Coasting with constant inputs on smooth terrain (beta = 5 keeps the friction smooth at this scale):
  // the error against a fine reference falls by about 2^4 when the step halves.
  const sim::TerrainMap terrain;
  const sim::Plant plant(model::VehicleParams<double>{}, 5.0, terrain);
  sim::State x0;
  x0 << 0, 0, 0.3, 1.2, 0.1, 0.5;
  const sim::Input u(150.0, 40.0);
  auto integrate = [&](double h) {
    sim::State x = x0;
    const int n = static_cast<int>(std::llround(1.0 / h));
    for (int i = 0; i < n; ++i) x = plant.rk4_step(x, u, h);
    return x;
  };
  const sim::State ref = integrate(1e-4);
  const double e1 = (integrate(0.02) - ref).norm(), e2 = (integrate(0.01) - ref).norm();
  const double order = std::log2(e1 / e2);
  CHECK(order > 3.7);
  CHECK(order < 4.3);
}
