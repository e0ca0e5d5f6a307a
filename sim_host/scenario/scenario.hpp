// Everything one simulated run needs, as read from a scenario file (scenario_parser.hpp): the robot's
// configuration (app::RobotConfig, the keys a robot file has: embedded in the scenario or included with
// `robot: FILE`) and the plant around it. Field names are the file's keys.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "app/robot_config.hpp"
#include "config/param_table.hpp"
#include "control/controller_model.hpp"
#include "model/vehicle_params.hpp"
#include "model/vehicle_state.hpp"
#include "plant/plant_integrator.hpp"
#include "plant/robot_plant.hpp"
#include "plant/terrain.hpp"
#include "scenario/fault_schedule.hpp"

namespace skid::sim {

enum class Mode { kPaper, kFirmware };

const char* to_string(Mode m);

/// The scope of the robot's keys within a scenario (config::Param::scope): an included robot file may give
/// these keys only, the scenario file all.
inline constexpr unsigned kRobotScope = 1;

/// The plant's truth where it may differ from the robot's nominal model, and how firmware mode integrates it.
struct PlantParams {
  double beta = 100.0;  ///< beta of the plant's friction (5)-(7) [s/m]
  /// Firmware mode's integrator over each control period (paper mode always uses RK4 at timing.substep_s).
  PlantIntegrator integrator = PlantIntegrator::kRk4;
  double rel_tol = AdaptiveTolerance{}.rel_tol;               ///< dopri5: relative tolerance
  std::array<double, 6> abs_tol = AdaptiveTolerance{}.abs_tol;  ///< dopri5: per component, in its unit
  /// The simulated vehicle's mass, inertia and geometry. Each key defaults to the robot's vehicle.* (the
  /// controllers' nominal model), so a scenario gives here only what the plant has differently; d0_m (where the
  /// controlled point z is) is the robot's.
  model::VehicleParams<double> vehicle{};

  static constexpr const config::ParamTable& params();
  config::ConfigError check() const { return config::check_params(*this); }

  AdaptiveTolerance tolerance() const { return {rel_tol, abs_tol}; }
};

namespace detail {
/// vehicle.*'s entry `key` (model/vehicle_params.hpp: its interval, unit and the reasons written there), with the
/// docs' default `default_text`: plant.vehicle.* takes each bound from the one place it is written.
consteval config::Param vehicle_entry(std::string_view key, const char* default_text) {
  for (const config::Param& p : model::kVehicleParams<double>)
    if (std::string_view(p.key) == key) return p.with_default_text(default_text);
  throw "no such entry of vehicle.*";  // a compile-time error: consteval
}
}  // namespace detail

/// plant.vehicle: the entries of model::VehicleParams the plant's dynamics use (not d0_m, where the controlled
/// point is), defaults written as the robot's.
inline constexpr config::Param kPlantVehicleParams[] = {
    detail::vehicle_entry("a_m", "vehicle.a_m"),
    detail::vehicle_entry("b_m", "vehicle.b_m"),
    detail::vehicle_entry("tau_m", "vehicle.tau_m"),
    detail::vehicle_entry("wheel_radius_m", "vehicle.wheel_radius_m"),
    detail::vehicle_entry("mass_kg", "vehicle.mass_kg"),
    detail::vehicle_entry("inertia_kgm2", "vehicle.inertia_kgm2"),
    detail::vehicle_entry("gravity_mps2", "vehicle.gravity_mps2"),
};
inline constexpr config::ParamTable kPlantVehicleTable{kPlantVehicleParams};

inline constexpr config::Param kPlantParams[] = {
    config::number<&PlantParams::beta>("beta", "s/m", "[1e-3, 1e6]", "beta of the plant's friction (5)-(7)"),
    config::choice<&PlantParams::integrator>(
        "integrator", kPlantIntegratorNames,
        "firmware mode's plant integration over each control period: RK4 at timing.substep_s, or adaptive "
        "Dormand-Prince 5(4) (docs/plant-integration.md); paper mode always uses RK4"),
    config::number<&PlantParams::rel_tol>("rel_tol", "", "[1e-12, 1e-2]", "dopri5: relative error tolerance")
        .only_with("integrator", PlantIntegrator::kDopri5),
    config::list<&PlantParams::abs_tol>("abs_tol", "m, m, rad, m/s, m/s, rad/s", "[1e-12, 1]",
                                        "dopri5: absolute error tolerance of X, Y, theta, vx, vy, omega", 6, 6)
        .only_with("integrator", PlantIntegrator::kDopri5),
    config::section<&PlantParams::vehicle>("vehicle", "the simulated vehicle where it differs from vehicle.*",
                                           kPlantVehicleTable),
};
inline constexpr config::ParamTable kPlantTable{kPlantParams};
constexpr const config::ParamTable& PlantParams::params() { return kPlantTable; }

struct PlantTiming {
  double substep_s = 1e-4;  ///< plant RK4 substep [s]; the control period is a whole number of them

  static constexpr const config::ParamTable& params();
  config::ConfigError check() const { return config::check_params(*this); }
};

inline constexpr config::Param kPlantTimingParams[] = {
    config::number<&PlantTiming::substep_s>("substep_s", "s", "[1e-6, 1e-2]",
                                            "plant RK4 step (paper mode; firmware mode with plant.integrator: rk4)")
        .with_rule("such that 1 / timing.rate_hz and output.log_period_s are whole multiples of it"),
};
inline constexpr config::ParamTable kPlantTimingTable{kPlantTimingParams};
constexpr const config::ParamTable& PlantTiming::params() { return kPlantTimingTable; }

struct Metrics {
  std::array<double, 2> rms_window_s{0.0, 20.0};  ///< [t0, t1] of the RMS errors [s]; default [0, duration_s]
  /// [t0, t1] of the RMS distance from z to the reference path [s]; default: rms_window_s
  std::array<double, 2> path_window_s{0.0, 20.0};

  static constexpr const config::ParamTable& params();
  config::ConfigError check() const { return config::check_params(*this); }
};

inline constexpr config::Param kMetricsParams[] = {
    config::list<&Metrics::rms_window_s>("rms_window_s", "s", "[0, 3600]", "[t0, t1] of the RMS errors", 2, 2)
        .with_default_text("[0, duration_s]")
        .with_rule("t0 < t1 <= duration_s"),
    config::list<&Metrics::path_window_s>("path_window_s", "s", "[0, 3600]",
                                          "[t0, t1] of the RMS distance from z to the reference path", 2, 2)
        .with_default_text("rms_window_s")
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
    config::number<&DivergenceBounds::max_speed_mps>("max_speed_mps", "m/s", "(0, 1e4]",
                                                     "a run stops (exit code 3) beyond this |vx| or |vy|"),
    config::number<&DivergenceBounds::max_yaw_rate_radps>("max_yaw_rate_radps", "rad/s", "(0, 1e4]",
                                                          "... beyond this |omega|"),
    config::number<&DivergenceBounds::max_position_error_m>("max_position_error_m", "m", "(0, 1e6]",
                                                            "... beyond this |z - z_r|"),
};
inline constexpr config::ParamTable kDivergenceTable{kDivergenceParams};
constexpr const config::ParamTable& DivergenceBounds::params() { return kDivergenceTable; }

/// The initial state's keys, entries of model::StateVector.
inline constexpr config::Param kInitialStateParams[] = {
    config::element<model::StateVector<double>, model::kX>("X_m", "m", "[-1e6, 1e6]", "X of the centre of mass G"),
    config::element<model::StateVector<double>, model::kY>("Y_m", "m", "[-1e6, 1e6]", "Y of G"),
    config::element<model::StateVector<double>, model::kTheta>("theta_rad", "rad", "[-1e3, 1e3]", "heading theta"),
    config::element<model::StateVector<double>, model::kVx>("vx_mps", "m/s", "[-100, 100]", "body velocity vx"),
    config::element<model::StateVector<double>, model::kVy>("vy_mps", "m/s", "[-100, 100]", "body velocity vy"),
    config::element<model::StateVector<double>, model::kOmega>("omega_radps", "rad/s", "[-100, 100]", "yaw rate omega"),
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
  FaultSchedule faults;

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
    config::section<&Scenario::plant>("plant", "the simulated vehicle: friction, integration, true mass and geometry"),
    config::section<&Scenario::timing>("timing", "the plant's integration step"),
    config::section<&Scenario::terrain>("terrain", "friction under the vehicle: mu(X, Y), f_r(X, Y)"),
    config::section<&Scenario::initial_state>("initial_state", "the plant's state at t = 0", kInitialStateTable)
        .as_required(),
    config::section<&Scenario::metrics>("metrics", "what the summary reports"),
    config::section<&Scenario::divergence>("divergence", "when a run is declared diverged"),
    config::section<&Scenario::drives>("drives", "the emulated drives' behaviour (firmware mode, skid-plant)"),
    config::section<&Scenario::faults>("faults",
                                       "faults the emulated robot injects (firmware mode, skid-plant; docs/faults.md)"),
};
inline constexpr config::ParamTable kScenarioTable{kScenarioParams};
constexpr const config::ParamTable& Scenario::params() { return kScenarioTable; }

/// Firmware mode's robot plant of the scenario: the substep, the motors, plant.integrator and its tolerance.
RobotPlantConfig robot_plant_config(const Scenario& sc);

}  // namespace skid::sim
