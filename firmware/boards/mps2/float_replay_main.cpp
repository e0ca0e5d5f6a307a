// Cortex-M4F test image: replays a recorded paper-poly run (sim_host/apps/replay_recorder.cpp, header
// generated at build time) through IolController<float> and checks its forces against the host's
// double results. Also measures, per control step, the executed instructions and the stack used.
// Exit status 0: every sample within tolerance.
//
// Tolerance, per sample and component j of u = (F1 [N], F2 [N m]):
//   |u_float - u_double| <= 4 du_in + 1e-4 |u_double| + 1e-3
// - du_in (from the recorder): first-order effect on u of rounding the 15 inputs (p, dp, ddp, x) to
//   float. It dominates: the pose error p_tilde = p(x) - p_r is a difference of numbers of up to 51 m,
//   whose float rounding (~3e-6 m) the law amplifies by about m K0 Kp = 116 * 40 * 40 N/m.
// - factor 4: the float intermediates of the same magnitude (X + d0 cos(theta), p_tilde, R*^T rhs)
//   are rounded again, once or twice per input path, each at most the same half-ulp as an input.
// - 1e-4 relative: about 100 float operations of the law and the float rounding of the parameters
//   and gains, each <= 2^-24 relative, plus tanhf/sinf/cosf (few ulp): 100 * 6e-8 = 6e-6, with margin.
// - 1e-3 absolute: a floor for components passing through zero.
#include <cstdint>

#include <Eigen/Core>

#include "control/iol_controller.hpp"
#include "instruction_counter.hpp"
#include "poly_replay_data.hpp"
#include "semihosting.hpp"
#include "stack_probe.hpp"
#include "text_line.hpp"

namespace {

using skid::board::InstructionCounter;
using skid::board::TextLine;
using skid::control::ControlOutput;
using skid::control::ControlStatus;
using skid::control::ControllerModel;
using skid::control::IolController;
using skid::control::IolGains;
using skid::control::TrackingController;

constexpr double kInputRoundingFactor = 4.0;
constexpr double kRelTol = 1e-4;
constexpr double kAbsTol = 1e-3;
constexpr float kPeriod_s = 0.002f;  // 500 Hz (docs/timing.md); the IOL law has no internal state
constexpr int kN = skid::replay::kPolySampleCount;

IolController<float> make_controller() {
  using namespace skid::replay;
  ControllerModel<float> cm;
  cm.estimates = {static_cast<float>(kMuHat), static_cast<float>(kFrHat), static_cast<float>(kBetaHat)};
  IolGains<float> g;
  g.Kp = skid::math::Mat3<float>::Identity() * static_cast<float>(kKp);
  g.K0 = skid::math::Mat2<float>::Identity() * static_cast<float>(kK0);
  g.k11 = static_cast<float>(kK11);
  g.k12 = static_cast<float>(kK12);
  g.k22 = static_cast<float>(kK22);
  g.alpha1 = static_cast<float>(kAlpha1);
  g.alpha2 = static_cast<float>(kAlpha2);
  return IolController<float>(cm, g);
}

IolController<float> g_controller = make_controller();

struct StepResult {
  float u[2];
  ControlStatus status;
  std::uint32_t ticks;
};
StepResult g_results[kN];

template <int N>
Eigen::Matrix<float, N, 1> to_float(const double (&v)[N]) {
  Eigen::Matrix<float, N, 1> r;
  for (int i = 0; i < N; ++i) r[i] = static_cast<float>(v[i]);
  return r;
}

}  // namespace

/// One control step of the firmware: the unit whose stack and instruction count tools/mcu-report reports.
// noipa: no constant propagation or devirtualization from the call site; the step runs as the firmware runs it.
extern "C" __attribute__((noipa)) ControlOutput<float> skid_mcu_control_step(
    TrackingController<float>& controller, const skid::trajectory::ReferenceSample<float>& ref,
    const skid::model::StateVector<float>& x) {
  return controller.step(ref, x, kPeriod_s);
}

int main() {
  TextLine line;
  if (!g_controller.gains().check().ok()) {
    line << "FAIL: gains invalid: " << g_controller.gains().check().field;
    line.flush();
    return 1;
  }
  InstructionCounter::start();
  constexpr std::uint32_t kCalibIterations = 100000;
  const std::uint32_t calib_ticks = InstructionCounter::calibrate(kCalibIterations);
  const std::uint32_t t_empty0 = InstructionCounter::now();
  const std::uint32_t overhead_ticks = InstructionCounter::elapsed(t_empty0, InstructionCounter::now());

  // Pass 1: the control steps only, on a painted stack.
  skid::board::paint_stack();
  std::uintptr_t sp_at_call = 0;
  for (int k = 0; k < kN; ++k) {
    const skid::replay::PolySample& s = skid::replay::kPolySamples[k];
    skid::trajectory::ReferenceSample<float> ref;
    ref.p = to_float(s.p);
    ref.dp = to_float(s.dp);
    ref.ddp = to_float(s.ddp);
    ref.dddz = to_float(s.dddz);
    const skid::model::StateVector<float> x = to_float(s.x);
    sp_at_call = skid::board::stack_pointer();
    const std::uint32_t t0 = InstructionCounter::now();
    const ControlOutput<float> out = skid_mcu_control_step(g_controller, ref, x);
    const std::uint32_t t1 = InstructionCounter::now();
    g_results[k] = {{out.u[0], out.u[1]}, out.status, InstructionCounter::elapsed(t0, t1) - overhead_ticks};
  }
  const std::uintptr_t stack_used = sp_at_call - skid::board::stack_low_water();

  // Pass 2: compare with the double recording.
  int failures = 0, worst_k = 0;
  double worst_ratio = 0, max_err[2] = {0, 0};
  std::uint64_t ticks_sum = 0;
  std::uint32_t ticks_min = 0xFFFFFFFFu, ticks_max = 0;
  for (int k = 0; k < kN; ++k) {
    const skid::replay::PolySample& s = skid::replay::kPolySamples[k];
    const StepResult& r = g_results[k];
    ticks_sum += r.ticks;
    ticks_min = r.ticks < ticks_min ? r.ticks : ticks_min;
    ticks_max = r.ticks > ticks_max ? r.ticks : ticks_max;
    bool ok = r.status == ControlStatus::kOk;
    for (int j = 0; j < 2; ++j) {
      const double ud = s.u[j];
      const double err = skid::math::abs(static_cast<double>(r.u[j]) - ud);
      const double tol = kInputRoundingFactor * s.du_in[j] + kRelTol * skid::math::abs(ud) + kAbsTol;
      const double ratio = err / tol;
      if (!(ratio <= 1.0)) ok = false;
      if (!(ratio <= worst_ratio)) worst_ratio = ratio, worst_k = k;
      if (!(err <= max_err[j])) max_err[j] = err;
    }
    if (!ok) {
      ++failures;
      if (failures <= 5) {
        line << "mismatch t=";
        line.sci(s.t_s) << " F1 float=";
        line.sci(static_cast<double>(r.u[0])) << " double=";
        line.sci(s.u[0]) << " F2 float=";
        line.sci(static_cast<double>(r.u[1])) << " double=";
        line.sci(s.u[1]);
        line.flush();
      }
    }
  }

  line << "replay: samples=" << kN << " failures=" << failures << " worst_err_over_tol=";
  line.sci(worst_ratio) << " at_t=";
  line.sci(skid::replay::kPolySamples[worst_k].t_s) << " max_err_F1_n=";
  line.sci(max_err[0]) << " max_err_F2_nm=";
  line.sci(max_err[1]);
  line.flush();
  line << "calibration: insns=" << 2u * kCalibIterations << " ticks=" << calib_ticks
       << " read_overhead_ticks=" << overhead_ticks;
  line.flush();
  const std::uint64_t insns_per_tick_x1000 = 2000ull * kCalibIterations / (calib_ticks == 0u ? 1u : calib_ticks);
  line << "step_instructions: min=" << ticks_min * insns_per_tick_x1000 / 1000u
       << " mean=" << ticks_sum * insns_per_tick_x1000 / 1000u / static_cast<std::uint64_t>(kN)
       << " max=" << ticks_max * insns_per_tick_x1000 / 1000u << " resolution=" << insns_per_tick_x1000 / 1000u;
  line.flush();
  line << "step_stack_measured_bytes=" << static_cast<std::uint32_t>(stack_used);
  line.flush();
  line << (failures == 0 ? "RESULT: PASS" : "RESULT: FAIL");
  line.flush();
  return failures == 0 ? 0 : 1;
}
