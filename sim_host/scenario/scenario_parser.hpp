// Reads a scenario file (YAML) through the parameter tables of the robot configuration and of the plant
// (scenario.hpp): unknown keys and out-of-range values are rejected with the file, the key's dotted path and
// the allowed range; nothing is returned before the whole file has been accepted. `robot: FILE` includes a
// robot file (relative to the scenario); a robot key given in both files is an error naming both places.
// The format is documented in docs/scenario-format.md, the robot part in docs/robot-config.md.
#pragma once

#include <string>

#include "config_file/config_file_error.hpp"
#include "scenario/scenario.hpp"

namespace skid::sim {

using ScenarioError = config_file::ConfigFileError;

/// Parses YAML text; source names the file in messages and locates an included robot file. Throws ScenarioError.
Scenario parse_scenario(const std::string& yaml_text, const std::string& source);

/// Reads and parses a file. Throws ScenarioError (also for a missing or unreadable file).
Scenario load_scenario(const std::string& path);

}  // namespace skid::sim
