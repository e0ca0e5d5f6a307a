// The paper's published RMS values (Tables 1, 3 and 5) and the Markdown report that sets ours beside them.
#pragma once

#include <string>
#include <vector>

#include "apps/run_outputs.hpp"

namespace skid::sim {

struct PaperReportInput {
  std::vector<NamedRun> paper_runs;     ///< paper mode, every scenario x controller
  std::vector<NamedRun> firmware_runs;  ///< firmware mode at the scenarios' rate
  struct Rate {
    std::string scenario;
    control::ControllerKind controller;
    RateSweep sweep;
  };
  std::vector<Rate> rates;
};

/// Tables 1, 3, 5 (ours next to the paper's, with the P_M% columns computed the same way), then the
/// per-run summary with peak forces, firmware-mode RMS and the lowest stable control rates.
std::string paper_report_markdown(const PaperReportInput& in);

/// The firmware-mode table of the envelope (docs/envelope.md): one row per run (default motors, the governor):
/// position RMS of z against the reference in time, path RMS, reference time reached and lag, time saturated,
/// peak motor torque, largest |omega| and wheel speed.
std::string envelope_table_markdown(const std::vector<NamedRun>& firmware_runs);

/// Improvement of value over reference in percent, as the paper's % and P_M% columns: 100 (ref - v) / ref.
double improvement_percent(double reference, double value);

}  // namespace skid::sim
