// The controllers in double, float and the Q31.32 fixed point side by side (controllers.scalar): each
// (scenario, controller, mode) run three times, once per arithmetic, the plant always in double. Reported:
// the position RMS of each run, the steps whose fixed-point arithmetic saturated, and the worst difference of
// the commanded (F1, F2) against the double run at the same instants (closed loop: it includes the
// trajectories' own drift apart, so it bounds what the arithmetic changes over a run).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "control/scalar_kind.hpp"
#include "scenario/scenario.hpp"
#include "sim/run.hpp"

namespace skid::sim {

struct ScalarRun {
  RunResult result;
  double position_rms_m = 0;          ///< sqrt(rms(p~x)^2 + rms(p~y)^2)
  std::uint64_t saturated_steps = 0;  ///< outputs with ControlStatus::kSaturated
  double worst_dF1_n = 0;             ///< max |F1 - F1_double| over the common samples
  double worst_dF2_nm = 0;            ///< max |F2 - F2_double|
};

struct ScalarComparison {
  std::string scenario;
  control::ControllerKind controller;
  Mode mode;
  ScalarRun by_scalar[3];  ///< indexed by control::ScalarKind
};

/// Runs `kind` on `sc` in `mode` once per arithmetic (no files written).
ScalarComparison compare_scalars(const Scenario& sc, control::ControllerKind kind, Mode mode);

/// True when the fixed-point run meets the firmware-mode promise against double: completed like double, no
/// saturated step, position RMS within 5 % + 5 mm of double's.
bool fixed_point_within_tolerance(const ScalarComparison& c);

/// A Markdown table, one row per comparison.
std::string scalar_report_markdown(const std::vector<ScalarComparison>& rows);

}  // namespace skid::sim
