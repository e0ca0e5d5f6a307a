#include "config_file/robot_file.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>

#include "canopen/robot_bus_layout.hpp"
#include "config_file/param_text.hpp"
#include "trajectory/any_trajectory.hpp"

namespace skid::config_file {

void apply_robot_defaults(app::RobotConfig& robot, const KeyLocations& where) {
  // The heading table must cover the run (docs/trajectories.md).
  auto& poly = robot.trajectory.polynomial;
  if (robot.trajectory.type == trajectory::TrajectoryKind::kPolynomial && where.count("trajectory.heading_horizon_s") == 0)
    poly.heading_horizon_s = std::max(poly.heading_horizon_s, robot.duration_s + 1.0);
}

void check_trajectory_builds(const app::RobotConfig& robot, const KeyLocations& where, const std::string& file) {
  auto probe = std::make_unique<trajectory::AnyTrajectory<double>>();  // about 26 kB: not on the stack
  const config::ConfigError e = probe->init(robot.trajectory);
  app::RobotConfig copy = robot;
  raise_if_failed(e.in_section("trajectory"), app::RobotConfig::params(), &copy, where, file);
}

double bus_capacity_hz(const app::RobotConfig& robot) {
  return canopen::max_rate_hz(app::bus_layout(robot), static_cast<double>(robot.can.bitrate_bps), 1.0);
}

void check_bus_capacity(const app::RobotConfig& robot, const KeyLocations& where, const std::string& file) {
  const double max_hz = bus_capacity_hz(robot);
  if (robot.timing.rate_hz <= max_hz) return;
  const KeyLocation* loc = locate(where, "timing.rate_hz");
  char limit[64];
  std::snprintf(limit, sizeof limit, "%.1f", max_hz);
  throw ConfigFileError((loc != nullptr ? loc->file : file) + ": timing.rate_hz: must be <= " + limit +
                        " Hz, the most the bus carries at can.bitrate_bps = " + std::to_string(robot.can.bitrate_bps) +
                        " bit/s (every cycle's frames and the heartbeats, docs/can-protocol.md); got " +
                        format_number(robot.timing.rate_hz) +
                        (loc != nullptr && loc->line > 0 ? " (line " + std::to_string(loc->line) + ")" : ""));
}

namespace {

app::RobotConfig read_robot(const YAML::Node& root, const std::string& file) {
  app::RobotConfig robot;
  const KeyLocations where = read_params(app::RobotConfig::params(), &robot, {{root, file}});
  apply_robot_defaults(robot, where);
  raise_if_failed(robot.check(), app::RobotConfig::params(), &robot, where, file);
  check_trajectory_builds(robot, where, file);
  check_bus_capacity(robot, where, file);
  return robot;
}

}  // namespace

app::RobotConfig parse_robot_config(const std::string& yaml_text, const std::string& file) {
  return read_robot(parse_yaml(yaml_text, file), file);
}

app::RobotConfig load_robot_config(const std::string& path) { return read_robot(load_yaml(path), path); }

std::string robot_config_yaml(const app::RobotConfig& robot, const std::string& header) {
  std::string out;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) out += "# " + line + "\n";
  return out + write_yaml(app::RobotConfig::params(), &robot);
}

bool parse_node_ids(const std::string& s, app::CanConfig& can) {
  std::uint8_t ids[5] = {};
  int n = 0;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t comma = s.find(',', pos);
    const std::string item = s.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 0);
    if (n == 5 || item.empty() || *end != '\0' || v < 1 || v > 127) return false;
    ids[n++] = static_cast<std::uint8_t>(v);
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  if (n != 5) return false;
  for (int w = 0; w < 4; ++w) can.drive_node_ids[static_cast<std::size_t>(w)] = ids[w];
  can.localization_node_id = ids[4];
  return true;
}

}  // namespace skid::config_file
