#include "apps/paper_tables.hpp"

#include <cmath>
#include <cstdio>

namespace skid::sim {
namespace {

using control::ControllerKind;

// RMS of (p_tilde_x [m], p_tilde_y [m], p_tilde_theta [rad]) as published.
struct PaperRms {
  const char* scenario;
  ControllerKind controller;
  double rms[3];
};

constexpr PaperRms kPaper[] = {
    {"paper-circle-w1", ControllerKind::kIol, {8.8907, 9.7074, 0.6042}},   // Table 1
    {"paper-circle-w2", ControllerKind::kIol, {2.1699, 3.9841, 0.1787}},
    {"paper-circle-w3", ControllerKind::kIol, {1.0887, 2.9552, 0.1858}},
    {"paper-poly", ControllerKind::kDfl, {0.2504, 0.2656, 0.0401}},        // Table 3
    {"paper-poly", ControllerKind::kBackstepping, {0.1064, 0.1540, 0.0148}},
    {"paper-poly", ControllerKind::kIol, {0.0987, 0.0941, 0.0044}},
    {"paper-sine", ControllerKind::kDfl, {0.2871, 0.4143, 0.2914}},        // Table 5
    {"paper-sine", ControllerKind::kBackstepping, {0.1423, 0.1627, 0.2246}},
    {"paper-sine", ControllerKind::kIol, {0.1891, 0.0824, 0.0235}},
};

const double* paper_rms(const std::string& sc, ControllerKind k) {
  for (const auto& p : kPaper)
    if (sc == p.scenario && k == p.controller) return p.rms;
  return nullptr;
}

const NamedRun* find(const std::vector<NamedRun>& runs, const std::string& sc, ControllerKind k) {
  for (const auto& r : runs)
    if (r.scenario == sc && r.controller == k) return &r;
  return nullptr;
}

std::string num(double v, int decimals = 4) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

std::string ours(const NamedRun* r, int i) {
  if (r == nullptr) return "-";
  if (!r->result.completed) return "diverged";
  return num(r->result.rms[i]);
}

const char* kRowNames[3] = {"p̃x [m]", "p̃y [m]", "p̃θ [rad]"};

const char* display(ControllerKind k) {
  switch (k) {
    case ControllerKind::kIol: return "Proposed (IOL)";
    case ControllerKind::kDfl: return "Caracciolo et al. (DFL)";
    case ControllerKind::kBackstepping: return "Jun et al. (substitute)";
  }
  return "?";
}

std::string pct(double ref, double v) { return num(improvement_percent(ref, v), 2); }

std::string comparison_table(const PaperReportInput& in, const std::string& sc) {
  const NamedRun* d = find(in.paper_runs, sc, ControllerKind::kDfl);
  const NamedRun* b = find(in.paper_runs, sc, ControllerKind::kBackstepping);
  const NamedRun* p = find(in.paper_runs, sc, ControllerKind::kIol);
  const double* pd = paper_rms(sc, ControllerKind::kDfl);
  const double* pb = paper_rms(sc, ControllerKind::kBackstepping);
  const double* pp = paper_rms(sc, ControllerKind::kIol);
  std::string s =
      "| p̃ | DFL paper | DFL ours | Jun paper | Jun-substitute ours | P_M% paper | P_M% ours | Proposed paper | "
      "Proposed ours | P_M% paper | P_M% ours |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (int i = 0; i < 3; ++i) {
    const bool ok = d && b && p && d->result.completed && b->result.completed && p->result.completed;
    s += std::string("| ") + kRowNames[i] + " | " + num(pd[i]) + " | " + ours(d, i) + " | " + num(pb[i]) + " | " +
         ours(b, i) + " | " + pct(pd[i], pb[i]) + " | " + (ok ? pct(d->result.rms[i], b->result.rms[i]) : "-") +
         " | " + num(pp[i]) + " | " + ours(p, i) + " | " + pct(pd[i], pp[i]) + " | " +
         (ok ? pct(d->result.rms[i], p->result.rms[i]) : "-") + " |\n";
  }
  return s;
}

}  // namespace

double improvement_percent(double reference, double value) { return 100.0 * (reference - value) / reference; }

std::string paper_report_markdown(const PaperReportInput& in) {
  std::string s;
  // Table 1.
  s += "### Table 1 — proposed IOL controller on the circle, RMS over the whole run (paper mode)\n\n";
  s += "| p̃ | W=1 paper | W=1 ours | W=2 paper | W=2 ours | % paper | % ours | W=3 paper | W=3 ours | % paper | % ours |\n";
  s += "|---|---|---|---|---|---|---|---|---|---|---|\n";
  const char* circles[3] = {"paper-circle-w1", "paper-circle-w2", "paper-circle-w3"};
  const NamedRun* c[3];
  const double* pc[3];
  for (int j = 0; j < 3; ++j) {
    c[j] = find(in.paper_runs, circles[j], ControllerKind::kIol);
    pc[j] = paper_rms(circles[j], ControllerKind::kIol);
  }
  for (int i = 0; i < 3; ++i) {
    s += std::string("| ") + kRowNames[i] + " | " + num(pc[0][i]) + " | " + ours(c[0], i);
    for (int j = 1; j < 3; ++j) {
      const bool ok = c[0] && c[j] && c[0]->result.completed && c[j]->result.completed;
      s += " | " + num(pc[j][i]) + " | " + ours(c[j], i) + " | " + pct(pc[0][i], pc[j][i]) + " | " +
           (ok ? pct(c[0]->result.rms[i], c[j]->result.rms[i]) : "-");
    }
    s += " |\n";
  }
  s += "\n### Table 3 — polynomial path, RMS over 0 ≤ t ≤ 17 s (paper mode)\n\n" + comparison_table(in, "paper-poly");
  s += "\n### Table 5 — sine path, RMS over 0 ≤ t ≤ 40 s (paper mode)\n\n" + comparison_table(in, "paper-sine");

  s += "\n### Every run\n\nRMS over each scenario's window; peak |F1| [N] and |F2| [N m] given to the robot (paper mode: the "
       "controller's output; firmware mode: as allocated within the drives' envelope); firmware mode at the scenario's rate with its motor limits; lowest stable rate from the sweep "
       "(10 kHz / N down to 10 Hz, firmware mode over the bus without the motor envelope; the wire's ranges still "
       "apply) with the RMS errors at that rate.\n\n";
  s += "| scenario | controller | paper: RMS p̃x, p̃y, p̃θ | paper: peak |F1|, |F2| | firmware: RMS p̃x, p̃y, p̃θ | "
       "firmware: peak |F1|, |F2| | lowest stable rate [Hz] |\n|---|---|---|---|---|---|---|\n";
  for (const auto& r : in.paper_runs) {
    const NamedRun* f = find(in.firmware_runs, r.scenario, r.controller);
    auto triple = [](const NamedRun* x) -> std::string {
      if (x == nullptr) return "-";
      if (!x->result.completed) return "diverged at " + num(x->result.t_end_s, 3) + " s";
      return num(x->result.rms[0]) + ", " + num(x->result.rms[1]) + ", " + num(x->result.rms[2]);
    };
    auto triple_of = [](const RunResult& x) -> std::string {
      return num(x.rms[0], 3) + ", " + num(x.rms[1], 3) + ", " + num(x.rms[2], 3);
    };
    auto peaks = [](const NamedRun* x) -> std::string {
      if (x == nullptr) return "-";
      return num(x->result.peak_abs_F1_n, 1) + ", " + num(x->result.peak_abs_F2_nm, 1);
    };
    std::string rate = "-";
    for (const auto& rr : in.rates)
      if (rr.scenario == r.scenario && rr.controller == r.controller)
        rate = rr.sweep.lowest_hz > 0 ? num(rr.sweep.lowest_hz, 0) + " (RMS " + triple_of(rr.sweep.at_lowest) + ")"
                                      : "none ≤ 10000";
    s += "| " + r.scenario + " | " + display(r.controller) + " | " + triple(&r) + " | " + peaks(&r) + " | " +
         triple(f) + " | " + peaks(f) + " | " + rate + " |\n";
  }
  return s;
}

std::string envelope_table_markdown(const std::vector<NamedRun>& firmware_runs) {
  std::string s =
      "\n### Firmware mode with the default motors (docs/envelope.md)\n\n"
      "Over the in-memory bus, allocation within the drive envelope, reference time governor on; each scenario's "
      "own gains. RMS |z − z_r(t)|: position of z against the reference in time over metrics.rms_window_s; path "
      "RMS: distance from z to the reference path over metrics.path_window_s.\n\n"
      "| scenario | controller | RMS \\|z − z_r(t)\\| [m] | path RMS [m] | reference time reached [s] | final lag [s] | "
      "time saturated [s] | peak torque [N m] | max \\|ω\\| [rad/s] | max wheel speed [rad/s] |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const NamedRun& r : firmware_runs) {
    const RunResult& x = r.result;
    const std::string rms =
        x.completed ? num(std::hypot(x.rms[0], x.rms[1])) : "stopped at " + num(x.t_end_s, 3) + " s";
    s += "| " + r.scenario + " | " + display(r.controller) + " | " + rms + " | " + num(x.path_rms_m) + " | " +
         num(x.s_end_s, 2) + " of " + num(x.t_end_s, 2) + " | " + num(x.lag_end_s, 2) + " | " +
         num(x.saturated_s, 2) + " | " + num(x.peak_torque_nm, 1) + " | " + num(x.max_abs_omega_radps, 2) + " | " +
         num(x.max_wheel_speed_radps, 2) + " |\n";
  }
  return s;
}

}  // namespace skid::sim
