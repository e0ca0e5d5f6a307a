// A gains file: a YAML fragment holding a `controllers:` mapping (the keys of a scenario's controllers section,
// docs/scenario-format.md) and optionally an `allocation:` mapping (the keys of its allocation section, which `skid-sim
// tune --allocation` sets with the gains), that replaces those keys of a scenario and leaves every other key as the
// scenario gives it. `skid-sim tune` writes one (docs/tuning.md); `skid-sim run SCENARIO --gains FILE` and
// `skid-sim check ... --gains FILE` read it. The keys are checked as in a scenario file (unknown keys, ranges, the
// controllers' rules), named by their path from the fragment's root (controllers.iol.K0, allocation.priority).
#pragma once

#include <string>

#include "control/controllers_config.hpp"
#include "control/wheel_allocation.hpp"
#include "scenario/scenario.hpp"
#include "scenario/scenario_parser.hpp"

namespace skid::sim {

/// Applies the fragment's keys over sc's controllers. Throws ScenarioError (nothing of sc changes then).
void apply_gains_text(Scenario& sc, const std::string& yaml_text, const std::string& source);
void apply_gains_file(Scenario& sc, const std::string& path);

/// The fragment that gives controllers.<kind> as in c (every key of that controller's table, numbers exact), after
/// the comment lines (each prefixed with "# "); with allocation, every key of the allocation section too.
std::string gains_fragment(const control::ControllersConfig<double>& c, control::ControllerKind kind,
                           const std::string& comment,
                           const control::AllocationConfig<double>* allocation = nullptr);

}  // namespace skid::sim
