// skid-sim --mode firmware end to end (ControlNode + RobotEmulator on the in-memory bus): the controller
// sees the state as quantized on the wire, sends torques on the 0.1 %-of-rated grid, and the plant applies
// the command of cycle k over [t_k, t_k+1] (delay 0) or [t_k+1, t_k+2] (delay 1).
#include <cmath>
#include <vector>

#include "scenario/scenario_parser.hpp"
#include "sim/controller_factory.hpp"
#include "sim/run.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;

namespace {

struct Capture final : sim::RunObserver {
  std::vector<sim::RunSample> s;
  void on_sample(const sim::RunSample& x) override { s.push_back(x); }
};

std::vector<sim::RunSample> run_firmware_mode(int delay) {
  sim::Scenario sc = sim::load_scenario(SKID_SOURCE_DIR "/scenarios/paper-poly.yaml");
  sc.robot.duration_s = 0.5;
  sc.metrics.rms_window_s[1] = 0.5;
  sc.robot.output.log_period_s = 0.002;  // every cycle
  sc.robot.motor.enabled = false;  // applied = commanded (no motor envelope)
  sc.robot.timing.actuation_delay_periods = delay;
  auto ctrl = sim::make_controller(sc, control::ControllerKind::kBackstepping);
  Capture cap;
  const sim::RunResult r = sim::run_scenario(sc, sim::Mode::kFirmware, *ctrl, &cap);
  CHECK_TRUE(r.completed);
  DOUBLES_EQUAL(0.5, r.rms_window_covered_s, 1e-9);
  return cap.s;
}

}  // namespace

TEST_GROUP(FirmwareRun){};

TEST(FirmwareRun, ControllerSeesTheWireQuantizedState) {
  const auto s = run_firmware_mode(0);
  CHECK_EQUAL(251u, s.size());  // t = 0, 2 ms, ..., 0.5 s
  for (const auto& x : s) {
    CHECK(std::fabs(x.measured[model::kX] - x.truth[model::kX]) <= 0.5e-4 + 1e-12);
    CHECK(std::fabs(x.measured[model::kY] - x.truth[model::kY]) <= 0.5e-4 + 1e-12);
    CHECK(std::fabs(x.measured[model::kTheta] - x.truth[model::kTheta]) <= M_PI / 65536 + 1e-12);
    CHECK(std::fabs(x.measured[model::kVx] - x.truth[model::kVx]) <= 0.5e-3 + 1e-12);
    CHECK(std::fabs(x.measured[model::kOmega] - x.truth[model::kOmega]) <= 0.5e-3 + 1e-12);
    for (int w = 0; w < 4; ++w) {
      const double permille = x.torque_command.nm[w] / 0.03;  // 0.1 % of 30 N m
      DOUBLES_EQUAL(std::round(permille), permille, 1e-6);
    }
  }
}

TEST(FirmwareRun, CommandOfCycleKActsOverTheNextIntervalWithDelay0) {
  const auto s = run_firmware_mode(0);
  for (std::size_t k = 0; k + 1 < s.size() - 1; ++k)
    for (int w = 0; w < 4; ++w) DOUBLES_EQUAL(s[k].torque_command.nm[w], s[k + 1].torque_applied.nm[w], 1e-9);
}

TEST(FirmwareRun, CommandOfCycleKActsOneIntervalLaterWithDelay1) {
  const auto s = run_firmware_mode(1);
  for (int w = 0; w < 4; ++w) DOUBLES_EQUAL(0.0, s[1].torque_applied.nm[w], 0.0);  // [t0, t1]: nothing latched yet
  for (std::size_t k = 0; k + 2 < s.size() - 1; ++k)
    for (int w = 0; w < 4; ++w) DOUBLES_EQUAL(s[k].torque_command.nm[w], s[k + 2].torque_applied.nm[w], 1e-9);
}

// A logged instant whose control cycle did not run (its feedback frame dropped) still has its plant row, as
// skid-plant writes every plant sample: on_plant_only, with the plant's truth of that instant, in time order.
TEST(FirmwareRun, APlantSampleWhoseCycleDidNotRunIsLoggedAlone) {
  struct Halves final : sim::RunObserver {
    std::vector<double> full, plant_only, all;
    void on_sample(const sim::RunSample& x) override {
      full.push_back(x.t_s);
      all.push_back(x.t_s);
    }
    void on_plant_only(const sim::RunSample& x) override {
      plant_only.push_back(x.t_s);
      all.push_back(x.t_s);
      CHECK(std::isfinite(x.truth[model::kX]) && x.truth[model::kX] != 0.0);
    }
  } h;
  sim::Scenario sc = sim::load_scenario(SKID_SOURCE_DIR "/scenarios/paper-poly.yaml");
  sc.robot.duration_s = 0.5;
  sc.metrics.rms_window_s[1] = 0.5;
  sc.robot.output.log_period_s = 0.01;  // every 5th cycle
  sc.faults.drop[0] = {0.1995, 0.2005, 0x181, 1.0};  // drive 1's feedback of cycle 100
  sc.faults.drop[1] = {0.2015, 0.2025, 0x181, 1.0};  // and of cycle 101 (not logged)
  sc.faults.drop_count = 2;
  auto ctrl = sim::make_controller(sc, control::ControllerKind::kIol);
  const sim::RunResult r = sim::run_scenario(sc, sim::Mode::kFirmware, *ctrl, &h);
  CHECK_TRUE(r.completed);
  CHECK_EQUAL(50u, h.full.size());  // t = 0, 0.01, ..., 0.5 but 0.2
  CHECK_EQUAL(1u, h.plant_only.size());
  DOUBLES_EQUAL(0.2, h.plant_only[0], 1e-12);
  CHECK_EQUAL(51u, h.all.size());
  for (std::size_t i = 1; i < h.all.size(); ++i) CHECK(h.all[i] > h.all[i - 1]);
}
