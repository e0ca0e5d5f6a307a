// Everything one simulated run needs, as read from a scenario file (scenario_parser.hpp): the robot's
// configuration (app::RobotConfig, the keys a robot file has: embedded in the scenario or included with
// `robot: FILE`) and the plant around it. Field names are the file's keys.
#pragma once

#include <array>
#include <string>

#include "app/robot_config.hpp"
#include "config/param_table.hpp"
#include "control/controller_model.hpp"
#include "model/vehicle_state.hpp"
#include "plant/terrain.hpp"

namespace skid::sim {

enum class Mode { kPaper, kFirmware };

const char* to_string(Mode m);

/// The scope of the robot's keys within a scenario (config::Param::scope): an included robot file may give
/// these keys only, the scenario file all.
inline constexpr unsigned kRobotScope = 1;

struct PlantParams {
  double beta = 100.0;  ///< beta of the plant's friction (5)-(7) [s/m]

  static constexpr const config::ParamTable& params();
  config::ConfigError check() const { return config::check_params(*this); }
};

inline constexpr config::Param kPlantParams[] = {
    config::number<&PlantParams::beta>("beta", "s/m", "> 0", "beta of the plant's friction (5)-(7)"),
};
inline constexpr config::ParamTable kPlantTable{kPlantParams};
constexpr const config::ParamTable& PlantParams::params() { return kPlantTable; }

struct PlantTiming {
  double substep_s = 1e-4;  ///< plant RK4 substep [s]; the control period is a whole number of them

  static constexpr const config::ParamTable& params();
  config::ConfigError check() const { return config::check_params(*this); }
};

inline constexpr config::Param kPlantTimingParams[] = {
    config::number<&PlantTiming::substep_s>("substep_s", "s", "[1e-6, 1e-2]", "plant RK4 step")
        .with_rule("such that 1 / timing.rate_hz and output.log_period_s are whole multiples of it"),
};
inline constexpr config::ParamTable kPlantTimingTable{kPlantTimingParams};
constexpr const config::ParamTable& PlantTiming::params() { return kPlantTimingTable; }

struct Metrics {
  std::array<double, 2> rms_window_s{0.0, 20.0};  ///< [t0, t1] of the RMS errors [s]; default [0, duration_s]

  static constexpr const config::ParamTable& params();
  config::ConfigError check() const { return config::check_params(*this); }
};

inline constexpr config::Param kMetricsParams[] = {
    config::list<&Metrics::rms_window_s>("rms_window_s", "s", ">= 0", "[t0, t1] of the RMS errors", 2, 2)
        .with_default_text("[0, duration_s]")
        .with_rule("t0 < t1 <= duration_s"),
};
inline constexpr config::ParamTable kMetricsTable{kMetricsParams};
constexpr const config::ParamTable& Metrics::params() { return kMetricsTable; }

/// The emulated CiA 402 drives (sim_host/emu), as far as they differ between drive models.
struct EmulatedDrives {
  /// 1: the drive of wheel i accepts dummy entries in its PDO mappings; 0: it refuses them (SDO abort
  /// 0x06040041), as drives without dummy mapping do, and the firmware gives it its own target RPDO.
  std::array<int, 4> dummy_mapping{1, 1, 1, 1};

  static constexpr const config::ParamTable& params();
  config::ConfigError check() const { return config::check_params(*this); }
};

inline constexpr config::Param kEmulatedDrivesParams[] = {
    config::list<&EmulatedDrives::dummy_mapping>(
        "dummy_mapping", "", "[0, 1]",
        "per wheel 1..4: 1 the emulated drive accepts dummy PDO mapping entries, 0 it refuses them", 4, 4),
};
inline constexpr config::ParamTable kEmulatedDrivesTable{kEmulatedDrivesParams};
constexpr const config::ParamTable& EmulatedDrives::params() { return kEmulatedDrivesTable; }

/// Bounds beyond which a run is declared diverged.
struct DivergenceBounds {
  double max_speed_mps = 100.0;           ///< |vx|, |vy|
  double max_yaw_rate_radps = 100.0;      ///< |omega|
  double max_position_error_m = 100.0;    ///< |z - z_r|

  static constexpr const config::ParamTable& params();
  config::ConfigError check() const { return config::check_params(*this); }
};

inline constexpr config::Param kDivergenceParams[] = {
    config::number<&DivergenceBounds::max_speed_mps>("max_speed_mps", "m/s", "> 0",
                                                     "a run stops (exit code 3) beyond this |vx| or |vy|"),
    config::number<&DivergenceBounds::max_yaw_rate_radps>("max_yaw_rate_radps", "rad/s", "> 0",
                                                          "... beyond this |omega|"),
    config::number<&DivergenceBounds::max_position_error_m>("max_position_error_m", "m", "> 0",
                                                            "... beyond this |z - z_r|"),
};
inline constexpr config::ParamTable kDivergenceTable{kDivergenceParams};
constexpr const config::ParamTable& DivergenceBounds::params() { return kDivergenceTable; }

/// The initial state's keys, entries of model::StateVector.
inline constexpr config::Param kInitialStateParams[] = {
    config::element<model::StateVector<double>, model::kX>("X_m", "m", "", "X of the centre of mass G"),
    config::element<model::StateVector<double>, model::kY>("Y_m", "m", "", "Y of G"),
    config::element<model::StateVector<double>, model::kTheta>("theta_rad", "rad", "", "heading theta"),
    config::element<model::StateVector<double>, model::kVx>("vx_mps", "m/s", "", "body velocity vx"),
    config::element<model::StateVector<double>, model::kVy>("vy_mps", "m/s", "", "body velocity vy"),
    config::element<model::StateVector<double>, model::kOmega>("omega_radps", "rad/s", "", "yaw rate omega"),
};
inline constexpr config::ParamTable kInitialStateTable{kInitialStateParams};

struct Scenario {
  app::RobotConfig robot;   ///< the robot part: name, duration_s, vehicle, ..., output (docs/robot-config.md)
  std::string robot_file;   ///< `robot:` the robot file whose keys this scenario includes, as written ("" none)
  std::string description;
  PlantParams plant;
  PlantTiming timing;
  TerrainMap terrain;
  model::StateVector<double> initial_state = model::StateVector<double>::Zero();
  Metrics metrics;
  DivergenceBounds divergence;
  EmulatedDrives drives;

  static constexpr const config::ParamTable& params();
  /// The robot's check, the plant's ranges, and the rules between them: the control period and the log period
  /// are whole multiples of the substep, the RMS window lies within the run.
  config::ConfigError check() const;

  control::ControllerModel<double> controller_model() const { return robot.controller_model(); }
};

inline constexpr config::Param kScenarioParams[] = {
    config::inline_section<&Scenario::robot>().with_scope(kRobotScope),
    config::text<&Scenario::robot_file>(
        "robot", "a robot file whose keys the scenario includes (relative to the scenario file)", false),
    config::text<&Scenario::description>("description", "free text", false),
    config::section<&Scenario::plant>("plant", "the simulated vehicle's friction"),
    config::section<&Scenario::timing>("timing", "the plant's integration step"),
    config::section<&Scenario::terrain>("terrain", "friction under the vehicle: mu(X, Y), f_r(X, Y)"),
    config::section<&Scenario::initial_state>("initial_state", "the plant's state at t = 0", kInitialStateTable)
        .as_required(),
    config::section<&Scenario::metrics>("metrics", "what the summary reports"),
    config::section<&Scenario::divergence>("divergence", "when a run is declared diverged"),
    config::section<&Scenario::drives>("drives", "the emulated drives' behaviour (firmware mode, skid-plant)"),
};
inline constexpr config::ParamTable kScenarioTable{kScenarioParams};
constexpr const config::ParamTable& Scenario::params() { return kScenarioTable; }

}  // namespace skid::sim
