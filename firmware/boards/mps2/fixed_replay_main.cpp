// Fixed-point replay image (Cortex-M3 and Cortex-M4F): the recorded paper-poly inputs, already rounded to
// Q31.32 by the host (sim_host/apps/replay_recorder.cpp, header generated at build time), stepped through
// IolController<Q31_32> and DflController<Q31_32> at 500 Hz. Every output word (u of both controllers, the
// DFL state xi, the statuses) must equal the host's, word for word; the image also prints the FNV-1a digest
// of its outputs beside the host's, and per controller the instructions and the stack of one step.
// No floating point anywhere on this path: the data are raw words, the arithmetic is integer.
// Exit status 0: every word identical and the digests equal.
#include <cstdint>

#include <Eigen/Core>

#include "control/dfl_controller.hpp"
#include "control/iol_controller.hpp"
#include "fixed_replay_data.hpp"
#include "instruction_counter.hpp"
#include "math/fixed/q31_32.hpp"
#include "semihosting.hpp"
#include "stack_probe.hpp"
#include "text_line.hpp"

namespace {

using skid::board::InstructionCounter;
using skid::board::TextLine;
using skid::control::ControlOutput;
using skid::control::TrackingController;
using Q = skid::math::fixed::Q31_32;
using skid::replay::kFixedSampleCount;
using skid::replay::kFixedSamples;

constexpr int kN = kFixedSampleCount;

Q w(std::int64_t raw) { return Q::from_raw(raw); }

skid::control::ControllerModel<Q> make_model() {
  const std::int64_t* m = skid::replay::kFixedModel;
  skid::control::ControllerModel<Q> cm;
  cm.vehicle = {w(m[0]), w(m[1]), w(m[2]), w(m[3]), w(m[4]), w(m[5]), w(m[6]), w(m[7])};
  cm.estimates = {w(m[8]), w(m[9]), w(m[10])};
  return cm;
}

skid::control::IolGains<Q> make_iol_gains() {
  const std::int64_t* g = skid::replay::kFixedIolGains;
  skid::control::IolGains<Q> r;
  r.Kp.setZero();
  r.K0.setZero();
  r.Kp.diagonal() << w(g[0]), w(g[1]), w(g[2]);
  r.K0.diagonal() << w(g[3]), w(g[4]);
  r.k11 = w(g[5]);
  r.k12 = w(g[6]);
  r.k22 = w(g[7]);
  r.alpha1 = w(g[8]);
  r.alpha2 = w(g[9]);
  r.det_min = w(g[10]);
  return r;
}

skid::control::DflGains<Q> make_dfl_gains() {
  const std::int64_t* g = skid::replay::kFixedDflGains;
  return {skid::control::diagonal2(w(g[0]), w(g[1])), skid::control::diagonal2(w(g[2]), w(g[3])),
          skid::control::diagonal2(w(g[4]), w(g[5])), w(g[6])};
}

skid::control::IolController<Q> g_iol(make_model(), make_iol_gains());
skid::control::DflController<Q> g_dfl(make_model(), make_dfl_gains());

struct StepResult {
  std::int64_t iol_u[2], dfl_u[2], dfl_xi;
  std::uint8_t iol_status, dfl_status;
  std::uint32_t iol_ticks, dfl_ticks;
};
StepResult g_results[kN];

struct Inputs {
  skid::trajectory::ReferenceSample<Q> ref;
  skid::model::StateVector<Q> x;
};

Inputs inputs(const skid::replay::FixedSample& s) {
  Inputs in;
  in.ref.p << w(s.ref[0]), w(s.ref[1]), w(s.ref[2]);
  in.ref.dp << w(s.ref[3]), w(s.ref[4]), w(s.ref[5]);
  in.ref.ddp << w(s.ref[6]), w(s.ref[7]), w(s.ref[8]);
  in.ref.dddz << w(s.ref[9]), w(s.ref[10]);
  for (int i = 0; i < 6; ++i) in.x[i] = w(s.x[i]);
  return in;
}

/// FNV-1a over 64-bit words, byte by byte (the recorder's digest).
struct Digest {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  void add(std::int64_t v) {
    for (int b = 0; b < 8; ++b) {
      h ^= (static_cast<std::uint64_t>(v) >> (8 * b)) & 0xFFu;
      h *= 0x100000001b3ULL;
    }
  }
};

struct Ticks {
  std::uint64_t sum = 0;
  std::uint32_t min = 0xFFFFFFFFu, max = 0;
  void take(std::uint32_t t) {
    sum += t;
    min = t < min ? t : min;
    max = t > max ? t : max;
  }
};

void print_hex(TextLine& line, std::uint64_t v) {
  char hex[17];
  for (int i = 0; i < 16; ++i) hex[i] = "0123456789abcdef"[(v >> (60 - 4 * i)) & 0xFu];
  hex[16] = '\0';
  line << hex;
}

}  // namespace

/// One fixed-point control step of each law: the units whose stack and instructions tools/mcu-report reports.
// noipa: no constant propagation or devirtualization from the call site; the step runs as the firmware runs it.
extern "C" __attribute__((noipa)) ControlOutput<Q> skid_mcu_fixed_iol_step(
    TrackingController<Q>& controller, const skid::trajectory::ReferenceSample<Q>& ref,
    const skid::model::StateVector<Q>& x) {
  return controller.step(ref, x, Q::from_raw(skid::replay::kFixedPeriod));
}
extern "C" __attribute__((noipa)) ControlOutput<Q> skid_mcu_fixed_dfl_step(
    TrackingController<Q>& controller, const skid::trajectory::ReferenceSample<Q>& ref,
    const skid::model::StateVector<Q>& x) {
  return controller.step(ref, x, Q::from_raw(skid::replay::kFixedPeriod));
}

int main() {
  TextLine line;
  InstructionCounter::start();
  constexpr std::uint32_t kCalibIterations = 100000;
  const std::uint32_t calib_ticks = InstructionCounter::calibrate(kCalibIterations);
  const std::uint32_t t_empty0 = InstructionCounter::now();
  const std::uint32_t overhead_ticks = InstructionCounter::elapsed(t_empty0, InstructionCounter::now());

  {
    const Inputs in0 = inputs(kFixedSamples[0]);
    g_dfl.reset(in0.ref, in0.x);
  }
  const bool xi0_ok = g_dfl.state()[0].raw() == skid::replay::kFixedDflXi0;

  // Pass 1: the control steps only, on a painted stack (one pass per controller, so each has its figure).
  std::uintptr_t stack_used[2] = {0, 0};
  for (int c = 0; c < 2; ++c) {
    skid::board::paint_stack();
    std::uintptr_t sp_at_call = 0;
    for (int k = 0; k < kN; ++k) {
      const Inputs in = inputs(kFixedSamples[k]);
      StepResult& r = g_results[k];
      sp_at_call = skid::board::stack_pointer();
      const std::uint32_t t0 = InstructionCounter::now();
      const ControlOutput<Q> out = c == 0 ? skid_mcu_fixed_iol_step(g_iol, in.ref, in.x)
                                          : skid_mcu_fixed_dfl_step(g_dfl, in.ref, in.x);
      const std::uint32_t ticks = InstructionCounter::elapsed(t0, InstructionCounter::now()) - overhead_ticks;
      if (c == 0) {
        r.iol_u[0] = out.u[0].raw(), r.iol_u[1] = out.u[1].raw();
        r.iol_status = static_cast<std::uint8_t>(out.status);
        r.iol_ticks = ticks;
      } else {
        r.dfl_u[0] = out.u[0].raw(), r.dfl_u[1] = out.u[1].raw();
        r.dfl_xi = g_dfl.state()[0].raw();
        r.dfl_status = static_cast<std::uint8_t>(out.status);
        r.dfl_ticks = ticks;
      }
    }
    stack_used[c] = sp_at_call - skid::board::stack_low_water();
  }

  // Pass 2: word-by-word comparison with the host's outputs, and the digest.
  int mismatches = 0;
  Digest digest;
  Ticks iol_ticks, dfl_ticks;
  for (int k = 0; k < kN; ++k) {
    const skid::replay::FixedSample& s = kFixedSamples[k];
    const StepResult& r = g_results[k];
    iol_ticks.take(r.iol_ticks);
    dfl_ticks.take(r.dfl_ticks);
    const std::int64_t got[5] = {r.iol_u[0], r.iol_u[1], r.dfl_u[0], r.dfl_u[1], r.dfl_xi};
    const std::int64_t want[5] = {s.iol_u[0], s.iol_u[1], s.dfl_u[0], s.dfl_u[1], s.dfl_xi};
    for (const std::int64_t v : got) digest.add(v);
    digest.add(r.iol_status);
    digest.add(r.dfl_status);
    bool same = r.iol_status == s.iol_status && r.dfl_status == s.dfl_status;
    for (int j = 0; j < 5; ++j) same = same && got[j] == want[j];
    if (!same) {
      ++mismatches;
      if (mismatches <= 5) {
        line << "mismatch sample=" << k << " word iol_F1=" << got[0] << " host=" << want[0] << " dfl_F2=" << got[3]
             << " host=" << want[3];
        line.flush();
      }
    }
  }
  const bool digest_ok = digest.h == skid::replay::kFixedDigest;
  line << "fixed replay: samples=" << kN << " words=" << 7 * kN << " mismatches=" << mismatches << " digest=";
  print_hex(line, digest.h);
  line << " host_digest=";
  print_hex(line, skid::replay::kFixedDigest);
  line.flush();
  line << "arithmetic events: iol=" << g_iol.arithmetic_events().total() << " dfl=" << g_dfl.arithmetic_events().total()
       << " dfl_xi0=" << (xi0_ok ? "same" : "DIFFERENT");
  line.flush();
  line << "calibration: insns=" << 2u * kCalibIterations << " ticks=" << calib_ticks
       << " read_overhead_ticks=" << overhead_ticks;
  line.flush();
  const std::uint64_t per_tick_x1000 = 2000ull * kCalibIterations / (calib_ticks == 0u ? 1u : calib_ticks);
  const Ticks* t[2] = {&iol_ticks, &dfl_ticks};
  const char* names[2] = {"iol", "dfl"};
  for (int c = 0; c < 2; ++c) {
    line << names[c] << "_fixed step_instructions: min=" << t[c]->min * per_tick_x1000 / 1000u
         << " mean=" << t[c]->sum * per_tick_x1000 / 1000u / static_cast<std::uint64_t>(kN)
         << " max=" << t[c]->max * per_tick_x1000 / 1000u << " resolution=" << per_tick_x1000 / 1000u
         << " step_stack_measured_bytes=" << static_cast<std::uint32_t>(stack_used[c]);
    line.flush();
  }
  const bool pass = mismatches == 0 && digest_ok && xi0_ok;
  line << (pass ? "RESULT: PASS" : "RESULT: FAIL");
  line.flush();
  return pass ? 0 : 1;
}
