#include "scenario/scenario.hpp"

#include <cmath>

namespace skid::sim {
namespace {

/// n is a whole number >= 1, to a relative 1e-9.
bool whole_count(double n) { return !(std::fabs(n - std::round(n)) > 1e-9 * n) && std::round(n) >= 1; }

}  // namespace

const char* to_string(Mode m) { return m == Mode::kPaper ? "paper" : "firmware"; }

RobotPlantConfig robot_plant_config(const Scenario& sc) {
  return {sc.timing.substep_s, sc.robot.motor, sc.plant.integrator, sc.plant.tolerance()};
}

config::ConfigError Scenario::check() const {
  // The period's fit to the substep first: it implies the robot's rule of a whole number of microseconds for
  // the usual substeps, and names what a scenario must change.
  const config::ConfigError rate_range = config::check_params(app::RobotTiming::params(), &robot.timing);
  const config::ConfigError substep_range = timing.check();
  const config::ConfigError substeps{"rate_hz",
                                     "such that the control period 1/rate_hz is a whole multiple (>= 1) of "
                                     "timing.substep_s"};
  if (rate_range.ok() && substep_range.ok() && !whole_count(1.0 / (robot.timing.rate_hz * timing.substep_s)))
    return substeps.in_section("timing");
  if (const config::ConfigError e = config::check_params(*this); !e.ok()) return e;
  if (!whole_count(robot.output.log_period_s / timing.substep_s))
    return config::ConfigError{"log_period_s", "a whole multiple of timing.substep_s"}.in_section("output");
  const auto& w = metrics.rms_window_s;
  if (!(w[0] < w[1]) || !(w[1] <= robot.duration_s))
    return config::rule_violation(Metrics::params(), "rms_window_s").in_section("metrics");
  const auto& pw = metrics.path_window_s;
  if (!(pw[0] < pw[1]) || !(pw[1] <= robot.duration_s))
    return config::rule_violation(Metrics::params(), "path_window_s").in_section("metrics");
  return {};
}

}  // namespace skid::sim
