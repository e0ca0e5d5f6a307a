// controllers.scalar: the key selects the arithmetic of the controller the simulator and the firmware build;
// a fixed-point output is a whole number of 2^-32 (Q31.32), a float output is a float; the closed loop in fixed
// point stays within 5 % + 5 mm of double on a feasible firmware-mode scenario with no saturated step.
#include <cmath>
#include <string>

#include "app/controller_set.hpp"
#include "apps/scalar_comparison.hpp"
#include "check/reference_check.hpp"
#include "scenario/scenario_parser.hpp"
#include "sim/controller_factory.hpp"
#include "sim/run.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;

namespace {

sim::Scenario builtin(const char* name) {
  return sim::load_scenario(std::string(SKID_SOURCE_DIR "/scenarios/") + name + ".yaml");
}

bool is_q31_32(double v) {
  const double scaled = std::ldexp(v, 32);
  return std::isfinite(v) && scaled == std::floor(scaled);
}
bool is_float(double v) { return static_cast<double>(static_cast<float>(v)) == v; }

/// Records the first outputs of a run.
class FirstOutputs final : public sim::RunObserver {
 public:
  void on_sample(const sim::RunSample& s) override {
    if (n_ < kN) u_[n_++] = s.control.u;
  }
  static constexpr int kN = 50;
  int n_ = 0;
  sim::Input u_[kN];
};

/// Every (F1, F2) of the first samples of a short firmware run passes `pred`, and at least one fails `other`
/// when require_other_fails (so the check would see a wrong arithmetic: a fixed-point output needs more than a
/// float's 24 bits, a double output more than both; float outputs of these magnitudes happen to be whole
/// multiples of 2^-32, so the float runs are checked against the double's instead).
template <class Pred, class Other>
void check_outputs(const sim::Scenario& sc, control::ControllerKind kind, control::ScalarKind scalar, Pred pred,
                   Other other, bool require_other_fails = true) {
  auto ctrl = sim::make_controller(sc, kind, scalar);
  FirstOutputs rec;
  (void)sim::run_scenario(sc, sim::Mode::kFirmware, *ctrl, &rec);
  CHECK_EQUAL(FirstOutputs::kN, rec.n_);
  bool other_failed = false;
  for (int i = 0; i < rec.n_; ++i)
    for (int j = 0; j < 2; ++j) {
      CHECK(pred(rec.u_[i](j)));
      other_failed = other_failed || !other(rec.u_[i](j));
    }
  CHECK(other_failed || !require_other_fails);
}

}  // namespace

TEST_GROUP(ScalarSelection){};

TEST(ScalarSelection, TheFileKeySelectsTheArithmetic) {
  const std::string base =
      "name: s\nduration_s: 1\ninitial_state: {X_m: 2}\n"
      "trajectory: {type: circle, radius_m: 2, rate_radps: 0.5}\n";
  CHECK(sim::parse_scenario(base, "t.yaml").robot.controllers.scalar == control::ScalarKind::kDouble);
  CHECK(sim::parse_scenario(base + "controllers: {scalar: fixed}\n", "t.yaml").robot.controllers.scalar ==
        control::ScalarKind::kFixed);
  CHECK(sim::parse_scenario(base + "controllers: {scalar: float}\n", "t.yaml").robot.controllers.scalar ==
        control::ScalarKind::kFloat);
  try {
    (void)sim::parse_scenario(base + "controllers: {scalar: half}\n", "t.yaml");
    FAIL("an unknown scalar was accepted");
  } catch (const sim::ScenarioError& e) {
    const std::string what = e.what();
    CHECK(what.find("controllers.scalar") != std::string::npos);
    CHECK(what.find("fixed") != std::string::npos);
  }
}

TEST(ScalarSelection, FixedAndFloatOutputsCarryTheirArithmetic) {
  sim::Scenario sc = builtin("paper-poly");
  sc.robot.duration_s = 0.6;
  sc.metrics.rms_window_s[1] = 0.6;
  for (auto kind : {control::ControllerKind::kIol, control::ControllerKind::kDfl, control::ControllerKind::kBackstepping}) {
    check_outputs(sc, kind, control::ScalarKind::kFixed, is_q31_32, is_float);
    check_outputs(sc, kind, control::ScalarKind::kFloat, is_float, is_q31_32, false);
    // and the double law's outputs are not all floats
    check_outputs(sc, kind, control::ScalarKind::kDouble, [](double v) { return std::isfinite(v); }, is_float);
  }
}

TEST(ScalarSelection, TheFirmwaresControllerSetRunsTheConfiguredArithmetic) {
  sim::Scenario sc = builtin("paper-poly");
  const auto ref = sc.robot.controllers;
  for (auto scalar : {control::ScalarKind::kDouble, control::ScalarKind::kFloat, control::ScalarKind::kFixed}) {
    auto cfg = ref;
    cfg.scalar = scalar;
    app::ControllerSet set(sc.controller_model(), cfg);
    for (auto kind : {control::ControllerKind::kIol, control::ControllerKind::kDfl, control::ControllerKind::kBackstepping}) {
      control::TrackingController<double>& c = set.get(kind);
      CHECK(c.kind() == kind);
      // The same output as the simulator's controller of that arithmetic, on the same inputs.
      auto expected = sim::make_controller(sc, kind, scalar);
      trajectory::ReferenceSample<double> r;
      r.p << 1.0, 0.5, 0.3;
      r.dp << 0.6, 0.2, 0.1;
      r.ddp << 0.05, -0.02, 0.01;
      r.dddz << 0.0, 0.0;
      model::StateVector<double> x;
      x << 0.9, 0.45, 0.28, 0.5, 0.05, 0.08;
      c.reset(r, x);
      expected->reset(r, x);
      const auto a = c.step(r, x, 0.01);
      const auto b = expected->step(r, x, 0.01);
      CHECK(a.u(0) == b.u(0));
      CHECK(a.u(1) == b.u(1));
      if (scalar == control::ScalarKind::kFixed) CHECK(is_q31_32(a.u(0)) && is_q31_32(a.u(1)));
      if (scalar == control::ScalarKind::kFloat) CHECK(is_float(a.u(0)) && is_float(a.u(1)));
    }
  }
}

// The firmware-mode promise of the fixed-point controllers on the feasible scenarios (default motors): every
// scenario whose reference skid-sim check finds within the envelope.
TEST(ScalarSelection, FixedPointTracksLikeDoubleOnTheFeasibleScenarios) {
  for (const char* name : {"example-yard-loop", "atrv2-poly", "atrv2-sine", "atrv2-yard-ice"}) {
    const sim::Scenario sc = builtin(name);
    CHECK_TEXT(sim::check_reference(sc).feasible(), name);
    for (auto kind : {control::ControllerKind::kIol, control::ControllerKind::kDfl, control::ControllerKind::kBackstepping}) {
      const sim::ScalarComparison c = sim::compare_scalars(sc, kind, sim::Mode::kFirmware);
      const auto& d = c.by_scalar[static_cast<int>(control::ScalarKind::kDouble)];
      const auto& q = c.by_scalar[static_cast<int>(control::ScalarKind::kFixed)];
      CHECK_TEXT(d.result.completed, name);
      CHECK_TEXT(q.result.completed, name);
      CHECK_EQUAL_TEXT(0u, q.saturated_steps, name);
      CHECK_TEXT(std::abs(q.position_rms_m - d.position_rms_m) <= 0.05 * d.position_rms_m + 0.005, name);
      CHECK_TEXT(fixed_point_within_tolerance(c), name);
    }
  }
}
