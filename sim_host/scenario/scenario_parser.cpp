#include "scenario/scenario_parser.hpp"

#include "config_file/robot_file.hpp"
#include "config_file/yaml_params.hpp"

namespace skid::sim {
namespace {

using config_file::YamlSource;

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

/// Every plant.vehicle key the files do not give is the robot's vehicle.* (and d0_m always is).
void plant_vehicle_defaults(Scenario& sc, const config_file::KeyLocations& where) {
  const model::VehicleParams<double> given = sc.plant.vehicle;
  sc.plant.vehicle = sc.robot.vehicle;
  for (const config::Param& p : kPlantVehicleTable)
    if (where.count(std::string("plant.vehicle.") + p.key) != 0) p.set(&sc.plant.vehicle, 0, p.get(&given, 0));
}

Scenario read_scenario(const YAML::Node& root, const std::string& file) {
  std::vector<YamlSource> sources{{root, file, ~0u}};
  if (root.IsMap() && root["robot"].IsDefined() && !root["robot"].IsNull()) {
    const YAML::Node include = root["robot"];
    if (!include.IsScalar())
      throw ScenarioError(file + ": robot: expected the name of a robot file (line " +
                          std::to_string(include.Mark().line + 1) + ")");
    const std::string& name = include.Scalar();
    const std::string path = !name.empty() && name[0] == '/' ? name : directory_of(file) + name;
    sources.push_back({config_file::load_yaml(path), path, 1u << kRobotScope});
  }
  Scenario sc;
  const config_file::KeyLocations where = config_file::read_params(Scenario::params(), &sc, sources);
  config_file::apply_robot_defaults(sc.robot, where);
  if (where.count("metrics.rms_window_s") == 0) sc.metrics.rms_window_s = {0.0, sc.robot.duration_s};
  plant_vehicle_defaults(sc, where);
  if (where.count("metrics.path_window_s") == 0) sc.metrics.path_window_s = sc.metrics.rms_window_s;
  config_file::raise_if_failed(sc.check(), Scenario::params(), &sc, where, file);
  config_file::check_trajectory_builds(sc.robot, where, file);
  return sc;
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& source) {
  return read_scenario(config_file::parse_yaml(yaml_text, source), source);
}

Scenario load_scenario(const std::string& path) { return read_scenario(config_file::load_yaml(path), path); }

}  // namespace skid::sim
