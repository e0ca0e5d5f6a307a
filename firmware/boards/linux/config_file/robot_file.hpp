// The robot file: app::RobotConfig as YAML (docs/robot-config.md), read and written through the parameter
// tables. skid-fw runs on it; a simulator scenario embeds the same keys or includes a robot file
// (sim_host/scenario).
#pragma once

#include <string>

#include "app/robot_config.hpp"
#include "config_file/yaml_params.hpp"

namespace skid::config_file {

/// Reads and checks a robot file. Throws ConfigFileError naming the file, the key and the allowed range. A robot
/// file runs on a real bus: its timing.rate_hz must also fit can.bitrate_bps (check_bus_capacity()).
app::RobotConfig load_robot_config(const std::string& path);
/// The same from YAML text; `file` names it in messages.
app::RobotConfig parse_robot_config(const std::string& yaml_text, const std::string& file);

/// What follows the reading of the robot's keys, alone or in a scenario: the defaults that depend on other keys
/// (a polynomial's heading_horizon_s: at least duration_s + 1 when not given).
void apply_robot_defaults(app::RobotConfig& robot, const KeyLocations& where);
/// Builds the trajectory once: the spline's speed and turn-rate checks need the built curve. Throws
/// ConfigFileError naming trajectory.<key>.
void check_trajectory_builds(const app::RobotConfig& robot, const KeyLocations& where, const std::string& file);

/// The highest control rate whose cyclic frames and heartbeats fit the bus at can.bitrate_bps (100 % load;
/// canopen::max_rate_hz) [Hz].
double bus_capacity_hz(const app::RobotConfig& robot);
/// Throws ConfigFileError naming timing.rate_hz when it exceeds bus_capacity_hz(). The simulator's in-memory
/// bus has no bit rate: a scenario beyond it runs, with a warning (skid-sim).
void check_bus_capacity(const app::RobotConfig& robot, const KeyLocations& where, const std::string& file);

/// The robot file of a configuration: every applicable key, numbers exact (reading it back gives the identical
/// struct). header: comment lines written first (without '#').
std::string robot_config_yaml(const app::RobotConfig& robot, const std::string& header);

/// The apps' --node-ids option "D1,D2,D3,D4,LOC": five node IDs 1..127 (drives of wheels 1..4, localization
/// node) into can; false (can unchanged) if malformed.
bool parse_node_ids(const std::string& text, app::CanConfig& can);

}  // namespace skid::config_file
