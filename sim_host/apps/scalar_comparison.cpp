#include "apps/scalar_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/controller_factory.hpp"

namespace skid::sim {

namespace {

/// The commanded (F1, F2) of every logged sample.
class InputRecorder final : public RunObserver {
 public:
  void on_sample(const RunSample& s) override { u_.push_back(s.control.u); }
  const std::vector<Input>& u() const { return u_; }

 private:
  std::vector<Input> u_;
};

double position_rms(const RunResult& r) { return std::hypot(r.rms[0], r.rms[1]); }

}  // namespace

ScalarComparison compare_scalars(const Scenario& sc, control::ControllerKind kind, Mode mode) {
  ScalarComparison c{sc.robot.name, kind, mode, {}};
  InputRecorder rec[3];
  for (int i = 0; i < 3; ++i) {
    auto ctrl = make_controller(sc, kind, static_cast<control::ScalarKind>(i));
    ScalarRun& sr = c.by_scalar[i];
    sr.result = run_scenario(sc, mode, *ctrl, &rec[i]);
    sr.position_rms_m = position_rms(sr.result);
    sr.saturated_steps = sr.result.status_counts[static_cast<int>(control::ControlStatus::kSaturated)];
  }
  const auto& ud = rec[0].u();
  for (int i = 1; i < 3; ++i) {
    const auto& ui = rec[i].u();
    const std::size_t n = std::min(ud.size(), ui.size());
    for (std::size_t k = 0; k < n; ++k) {
      c.by_scalar[i].worst_dF1_n = std::max(c.by_scalar[i].worst_dF1_n, std::abs(ui[k](0) - ud[k](0)));
      c.by_scalar[i].worst_dF2_nm = std::max(c.by_scalar[i].worst_dF2_nm, std::abs(ui[k](1) - ud[k](1)));
    }
  }
  return c;
}

bool fixed_point_within_tolerance(const ScalarComparison& c) {
  const ScalarRun& d = c.by_scalar[static_cast<int>(control::ScalarKind::kDouble)];
  const ScalarRun& q = c.by_scalar[static_cast<int>(control::ScalarKind::kFixed)];
  if (q.result.completed != d.result.completed || q.saturated_steps != 0) return false;
  return std::abs(q.position_rms_m - d.position_rms_m) <= 0.05 * d.position_rms_m + 0.005;
}

std::string scalar_report_markdown(const std::vector<ScalarComparison>& rows) {
  std::string md =
      "| scenario | controller | mode | RMS double [m] | RMS float [m] | RMS fixed [m] | saturated steps float / fixed "
      "| worst dF1 float / fixed [N] | worst dF2 float / fixed [N m] | fixed within 5 % + 5 mm |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  char line[512];
  auto rms = [](const ScalarRun& r) {
    char b[48];
    if (r.result.completed) std::snprintf(b, sizeof b, "%.4f", r.position_rms_m);
    else std::snprintf(b, sizeof b, "stopped at %.2f s", r.result.t_end_s);
    return std::string(b);
  };
  for (const auto& c : rows) {
    const ScalarRun& f = c.by_scalar[static_cast<int>(control::ScalarKind::kFloat)];
    const ScalarRun& q = c.by_scalar[static_cast<int>(control::ScalarKind::kFixed)];
    std::snprintf(line, sizeof line, "| %s | %s | %s | %s | %s | %s | %llu / %llu | %.3g / %.3g | %.3g / %.3g | %s |\n",
                  c.scenario.c_str(), control::to_string(c.controller), to_string(c.mode),
                  rms(c.by_scalar[0]).c_str(), rms(f).c_str(), rms(q).c_str(),
                  static_cast<unsigned long long>(f.saturated_steps),
                  static_cast<unsigned long long>(q.saturated_steps), f.worst_dF1_n, q.worst_dF1_n, f.worst_dF2_nm,
                  q.worst_dF2_nm, fixed_point_within_tolerance(c) ? "yes" : "no");
    md += line;
  }
  return md;
}

}  // namespace skid::sim
