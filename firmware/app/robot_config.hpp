// The robot's configuration: everything the firmware needs to run a mission on the robot, as one struct with
// one parameter table per part (the robot file, docs/robot-config.md; a simulator scenario embeds the same keys
// or includes a robot file, docs/scenario-format.md). No heap: names are fixed-size char arrays.
//
//   name, duration_s   the mission: output file names and the run's length
//   vehicle            geometry and inertia (model/vehicle_params.hpp)
//   estimates          the controllers' friction estimates
//   motor              the drives' torque envelope and whether it applies (model/motor_envelope.hpp)
//   controllers        which controller runs and the gains of all three (control/controllers_config.hpp)
//   allocation         how u is allocated to the wheels when it lies outside the envelope (control/wheel_allocation.hpp)
//   governor           the reference time governor of firmware mode (control/reference_governor.hpp)
//   trajectory         the reference (trajectory/trajectory_config.hpp)
//   timing             control rate, actuation delay
//   can                interface, bit rate, node IDs, heartbeat producer times (the nodes', the master's)
//   supervisor         limits of the supervision: missing feedback, deadlines, heartbeat and start-up timeouts,
//                      SDO retries, the drives' loss-of-master protection (0x1016, 0x6007), the stop's bound
//   output             the control log's row spacing
// A block is added by a struct with params() and check() and one section entry in kRobotParams.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "app/control_node.hpp"
#include "canopen/robot_bus_layout.hpp"
#include "config/param_table.hpp"
#include "control/controller_model.hpp"
#include "control/controllers_config.hpp"
#include "control/reference_governor.hpp"
#include "control/wheel_allocation.hpp"
#include "model/motor_envelope.hpp"
#include "model/vehicle_params.hpp"
#include "trajectory/trajectory_config.hpp"

namespace skid::app {

inline constexpr std::size_t kMissionNameCapacity = 48;    ///< 47 characters and the NUL
inline constexpr std::size_t kInterfaceNameCapacity = 16;  ///< IFNAMSIZ of Linux, NUL included
inline constexpr double kMinRunPeriods = 10;               ///< duration_s is at least this many control periods
inline constexpr double kMaxLogRows = 1e6;                 ///< duration_s / log_period_s at most
inline constexpr std::uint64_t kEnablePeriods = 5;        ///< supervisor.enable_timeout_ms at least this many periods

/// The bus layout's defaults: the one statement of the default node IDs.
inline constexpr canopen::RobotBusLayout kDefaultBusLayout{};

/// The largest rated torque a drive can report: 0x6076 is UNSIGNED32 in mN m.
inline constexpr double kMaxRatedTorqueNm = 4294967.295;
inline constexpr const char* kRatedTorqueWireRule = "at most 4294967.295 (0x6076 is UNSIGNED32 mN m)";

struct RobotTiming {
  double rate_hz = 500.0;           ///< control rate 1/T [Hz]; T a whole number of microseconds
  int actuation_delay_periods = 0;  ///< 0 or 1 (docs/timing.md)

  /// T in microseconds (1e6 / rate_hz, rounded).
  std::uint32_t period_us() const;

  static constexpr const config::ParamTable& params();
  config::ConfigError check() const;
};

struct CanConfig {
  char interface[kInterfaceNameCapacity] = "vcan0";  ///< SocketCAN interface (skid-fw --iface overrides it)
  std::uint32_t bitrate_bps = 1000000;               ///< the bus's bit rate (set with `ip link`; bus-load figures)
  std::array<std::uint8_t, canopen::kWheelCount> drive_node_ids = {
      kDefaultBusLayout.drive_node[0], kDefaultBusLayout.drive_node[1], kDefaultBusLayout.drive_node[2],
      kDefaultBusLayout.drive_node[3]};                                      ///< wheels 1..4 (eq. 3 numbering)
  std::uint8_t localization_node_id = kDefaultBusLayout.localization_node;  ///< the localization node
  std::uint16_t heartbeat_producer_ms = kDefaultBusLayout.heartbeat_producer_ms;  ///< 0x1017 of every node
  std::uint8_t master_node_id = kDefaultBusLayout.master_node;                 ///< the firmware's own node ID
  std::uint16_t master_heartbeat_ms = kDefaultBusLayout.master_heartbeat_ms;   ///< the firmware's heartbeat period

  static constexpr const config::ParamTable& params();
  /// The table's ranges; node IDs pairwise different; a CiA 301 bit rate.
  config::ConfigError check() const;
};

struct SupervisorConfig {
  std::uint32_t max_missing_cycles = 3;   ///< control cycles in a row without complete feedback before failing
  double feedback_deadline_periods = 0.5;  ///< feedback completing later after the SYNC counts as late [T]
  std::uint16_t heartbeat_timeout_ms = kDefaultBusLayout.heartbeat_timeout_ms;  ///< the master's consumer timeout
  std::uint32_t boot_up_timeout_ms = 2000;  ///< start-up: every node's boot-up after the NMT reset
  std::uint32_t sdo_timeout_ms = 100;       ///< start-up: each SDO answer
  std::uint32_t sdo_retries = 2;            ///< start-up: an SDO request that timed out is sent again
  std::uint32_t enable_timeout_ms = 1000;   ///< start-up: the CiA 402 enable sequence of the drives
  /// The drives' consumer time of the master's heartbeat (0x1016 sub 1 of every drive)
  std::uint16_t master_heartbeat_timeout_ms = kDefaultBusLayout.master_heartbeat_timeout_ms;
  int abort_connection_option = canopen::abort_connection::kQuickStop;  ///< 0x6007 of every drive
  std::uint32_t stop_timeout_ms = 500;      ///< the stop: wait this long at most for the drives to report it
  double stop_decel_mps2 = 1.0;             ///< a controlled stop's longitudinal deceleration limit
  double stop_yaw_decel_radps2 = 2.0;       ///< a controlled stop's yaw deceleration limit
  double standstill_mps = 0.02;             ///< a controlled stop brakes until |vx| is below ...
  double standstill_radps = 0.05;           ///< ... and |omega| below
  std::uint32_t stop_decel_timeout_ms = 3000;  ///< a controlled stop brakes at most this long
  double max_tracking_error_m = 2.0;        ///< |z - p_r| beyond this ...
  double max_tracking_error_s = 0.0;        ///< ... for this long is a fault (0: not supervised)
  double max_saturation_s = 0.0;            ///< the allocation limiting u this long is a fault (0: not supervised)

  static constexpr const config::ParamTable& params();
  config::ConfigError check() const { return config::check_params(*this); }
};

struct OutputConfig {
  double log_period_s = 0.01;  ///< row spacing of the CSV logs [s]

  static constexpr const config::ParamTable& params();
  config::ConfigError check() const { return config::check_params(*this); }
};

struct RobotConfig {
  char name[kMissionNameCapacity] = "robot";  ///< names the run in output file names
  double duration_s = 20.0;                   ///< length of the run [s]
  model::VehicleParams<double> vehicle{};
  model::FrictionCoefficients<double> estimates{};  ///< mu_hat, fr_hat, beta_hat of every controller
  model::MotorEnvelope<double> motor{};
  control::ControllersConfig<double> controllers{};
  control::AllocationConfig<double> allocation{};
  control::GovernorConfig<double> governor{};
  trajectory::TrajectoryConfig<double> trajectory{};
  RobotTiming timing{};
  CanConfig can{};
  SupervisorConfig supervisor{};
  OutputConfig output{};

  static constexpr const config::ParamTable& params();
  /// Every block's check, then the rules between blocks: a polynomial's heading horizon covers the run, the
  /// heartbeat timeouts exceed their producer times, the feedback deadline is at least 1 us, and every value
  /// the start-up writes fits its object's type on the wire (the target RPDO deadline, 0x6076 of the
  /// emulated drives).
  config::ConfigError check() const;

  control::ControllerModel<double> controller_model() const { return {vehicle, estimates}; }
};

// ---- what the control node makes of it -------------------------------------------------------------------

/// The bus: node IDs, heartbeat times, actuation delay; COB-IDs and PDO schedule are the layout's defaults.
canopen::RobotBusLayout bus_layout(const RobotConfig& robot);
/// The control node: T, K = duration / T cycles, the intended peak torque (0x6072 = peak / rated per mille, with
/// the rated torque each drive reports in 0x6076) when the motor limits are enabled, else none (0x6072 = 32767,
/// the INTEGER16 range of 0x6071: no limit but the wire's), the supervision limits, the drives' loss-of-master
/// objects and the target RPDO's deadline (target_deadline_ms()), the envelope and priority of the allocation,
/// the governor (with the envelope its cap needs: motors, mu_hat; off without motor limits, where it has
/// nothing to do).
ControlNodeConfig control_node_config(const RobotConfig& robot);
/// The deadline of the drives' target RPDO (its event timer): (max_missing_cycles + 2) T rounded up to whole
/// ms: longer than the master's own tolerance of missing feedback (it sends no targets for a cycle without
/// feedback, and stops after max_missing_cycles of them), so that the drives stop on their own only when the
/// master does not.
std::uint64_t target_deadline_ms(const RobotConfig& robot);
/// CSV rows every n-th cycle: log_period / T, at least 1.
std::uint64_t log_every_cycles(const RobotConfig& robot);

// ---- tables -----------------------------------------------------------------------------------------------

inline constexpr config::Param kRobotTimingParams[] = {
    config::number<&RobotTiming::rate_hz>("rate_hz", "Hz", "[1, 1e5]", "control rate 1/T (SYNC period T)")
        .with_rule("such that 1e6 / rate_hz is a whole number of microseconds"),
    config::integer<&RobotTiming::actuation_delay_periods>(
        "actuation_delay_periods", "", "[0, 1]", "0: torques act within the period; 1: at the next SYNC"),
};
inline constexpr config::ParamTable kRobotTimingTable{kRobotTimingParams};
constexpr const config::ParamTable& RobotTiming::params() { return kRobotTimingTable; }

inline constexpr config::Param kCanParams[] = {
    config::text<&CanConfig::interface>("interface", "SocketCAN interface (skid-fw --iface overrides it)", true),
    config::integer<&CanConfig::bitrate_bps>("bitrate_bps", "bit/s", "[10000, 1000000]",
                                             "bit rate of the bus (set on the interface; used for bus-load figures)")
        .with_rule("a CiA 301 bit rate: 10, 20, 50, 125, 250, 500, 800 or 1000 kbit/s"),
    config::list<&CanConfig::drive_node_ids>("drive_node_ids", "", "[1, 127]",
                                             "node IDs of the drives of wheels 1..4 (skid-fw --node-ids overrides them)",
                                             4, 4)
        .with_rule("pairwise different and different from localization_node_id"),
    config::integer<&CanConfig::localization_node_id>("localization_node_id", "", "[1, 127]",
                                                      "node ID of the localization node"),
    config::integer<&CanConfig::heartbeat_producer_ms>("heartbeat_producer_ms", "ms", "[1, 65535]",
                                                       "heartbeat period of every node (0x1017)"),
    config::integer<&CanConfig::master_node_id>("master_node_id", "", "[1, 127]",
                                                "the firmware's node ID: its heartbeat is 0x700 + this, the drives watch it")
        .with_rule("different from drive_node_ids and localization_node_id"),
    config::integer<&CanConfig::master_heartbeat_ms>("master_heartbeat_ms", "ms", "[1, 65535]",
                                                     "heartbeat period of the firmware (its 0x1017)"),
};
inline constexpr config::ParamTable kCanTable{kCanParams};
constexpr const config::ParamTable& CanConfig::params() { return kCanTable; }

inline constexpr config::Param kSupervisorParams[] = {
    config::integer<&SupervisorConfig::max_missing_cycles>(
        "max_missing_cycles", "", "[1, 1000000]",
        "control cycles in a row without complete feedback before the run fails (skid-fw --max-missing)")
        .with_rule("such that (max_missing_cycles + 2) / timing.rate_hz is at most 65535 ms (the drives' target "
                   "deadline, UNSIGNED16)"),
    config::number<&SupervisorConfig::feedback_deadline_periods>(
        "feedback_deadline_periods", "T", "(0, 1]", "feedback completing later than this after its SYNC is late")
        .with_rule("such that the deadline is at least 1 us"),
    config::integer<&SupervisorConfig::heartbeat_timeout_ms>(
        "heartbeat_timeout_ms", "ms", "[1, 65535]",
        "a node silent for longer fails the run (skid-fw --heartbeat-timeout-ms)")
        .with_rule("> can.heartbeat_producer_ms and >= one control period (1000 / timing.rate_hz ms): the node "
                   "looks at the bus once a cycle, so a shorter timeout fails at the first cycle"),
    config::integer<&SupervisorConfig::boot_up_timeout_ms>("boot_up_timeout_ms", "ms", "[1, 600000]",
                                                           "start-up: every node's boot-up after the NMT reset"),
    config::integer<&SupervisorConfig::sdo_timeout_ms>("sdo_timeout_ms", "ms", "[1, 60000]",
                                                       "start-up: each SDO answer"),
    config::integer<&SupervisorConfig::sdo_retries>("sdo_retries", "", "[0, 10]",
                                                    "start-up: times an SDO request that timed out is sent again"),
    config::integer<&SupervisorConfig::enable_timeout_ms>("enable_timeout_ms", "ms", "[1, 600000]",
                                                          "start-up: the CiA 402 enable sequence of the drives")
        .with_rule(">= 5 control periods (5000 / timing.rate_hz ms): the sequence takes 4 SYNC periods "
                   "(statusword, shutdown, switch on, enable operation, each answered at the next SYNC), one more "
                   "for a real bus's jitter"),
    config::integer<&SupervisorConfig::master_heartbeat_timeout_ms>(
        "master_heartbeat_timeout_ms", "ms", "[1, 65535]",
        "a drive that hears no heartbeat of the firmware for longer stops on its own (its 0x1016)")
        .with_rule("> can.master_heartbeat_ms"),
    config::integer<&SupervisorConfig::abort_connection_option>(
        "abort_connection_option", "", "[1, 3]",
        "what a drive does when it loses the firmware (its 0x6007): 1 fault, 2 disable voltage, 3 quick stop"),
    config::integer<&SupervisorConfig::stop_timeout_ms>(
        "stop_timeout_ms", "ms", "[1, 60000]",
        "a stop waits at most this long for the drives to report it before the NMT stop"),
    config::number<&SupervisorConfig::stop_decel_mps2>(
        "stop_decel_mps2", "m/s^2", "[0.01, 100]",
        "a controlled stop brakes the robot with at most this deceleration (the terrain's resistance comes on top)"),
    config::number<&SupervisorConfig::stop_yaw_decel_radps2>(
        "stop_yaw_decel_radps2", "rad/s^2", "[0.01, 1000]",
        "a controlled stop brakes the yaw rate with at most this deceleration"),
    config::number<&SupervisorConfig::standstill_mps>("standstill_mps", "m/s", "[1e-3, 10]",
                                                      "a controlled stop brakes until |vx| is below this ..."),
    config::number<&SupervisorConfig::standstill_radps>("standstill_radps", "rad/s", "[1e-3, 10]",
                                                        "... and |omega| below this, then quick stop"),
    config::integer<&SupervisorConfig::stop_decel_timeout_ms>(
        "stop_decel_timeout_ms", "ms", "[1, 600000]",
        "a controlled stop brakes at most this long, then quick stop (the drives' own ramp)"),
    config::number<&SupervisorConfig::max_tracking_error_m>(
        "max_tracking_error_m", "m", "[1e-3, 1000]",
        "the distance from z to the reference the controller is given (p_r(s) with the governor) beyond this ..."),
    config::number<&SupervisorConfig::max_tracking_error_s>(
        "max_tracking_error_s", "s", "[0, 3600]",
        "... for longer than this stops the robot (controlled stop); 0: not supervised"),
    config::number<&SupervisorConfig::max_saturation_s>(
        "max_saturation_s", "s", "[0, 3600]",
        "the torque allocation limiting u for longer than this stops the robot (controlled stop); 0: not supervised"),
};
inline constexpr config::ParamTable kSupervisorTable{kSupervisorParams};
constexpr const config::ParamTable& SupervisorConfig::params() { return kSupervisorTable; }

inline constexpr config::Param kOutputParams[] = {
    config::number<&OutputConfig::log_period_s>("log_period_s", "s", "[1e-6, 10]",
                                                "row spacing of the CSV logs (skid-fw's control log, the simulator's)")
        .with_rule("such that duration_s / log_period_s <= 1e6 rows (each CSV file below about 400 MB)"),
};
inline constexpr config::ParamTable kOutputTable{kOutputParams};
constexpr const config::ParamTable& OutputConfig::params() { return kOutputTable; }

inline constexpr config::Param kRobotParams[] = {
    config::text<&RobotConfig::name>("name", "names the run in output file names", true).as_required(),
    config::number<&RobotConfig::duration_s>("duration_s", "s", "(0, 3600]", "length of the run")
        .as_required()
        .with_rule("at least 10 control periods (10 / timing.rate_hz): a shorter run measures nothing"),
    config::section<&RobotConfig::vehicle>("vehicle", "geometry and inertia (section 2.1; defaults: the ATRV-2)"),
    config::section<&RobotConfig::estimates>("estimates", "the controllers' friction estimates mu_hat, fr_hat, beta_hat"),
    config::section<&RobotConfig::motor>("motor", "the drives' torque envelope (docs/motor-model.md)"),
    config::section<&RobotConfig::controllers>("controllers", "the controller that runs and the gains of all three"),
    config::section<&RobotConfig::allocation>("allocation",
                                              "u to the wheel torques within the envelope (docs/envelope.md)"),
    config::section<&RobotConfig::governor>("governor",
                                            "the reference time governor of firmware mode (docs/envelope.md)"),
    config::section<&RobotConfig::trajectory>("trajectory", "the reference (docs/trajectories.md)").as_required(),
    config::section<&RobotConfig::timing>("timing", "control rate and actuation delay (docs/timing.md)"),
    config::section<&RobotConfig::can>("can", "the CAN bus and its nodes (docs/can-protocol.md)"),
    config::section<&RobotConfig::supervisor>("supervisor", "limits of the firmware's supervision"),
    config::section<&RobotConfig::output>("output", "logs"),
};
inline constexpr config::ParamTable kRobotTable{kRobotParams};
constexpr const config::ParamTable& RobotConfig::params() { return kRobotTable; }

}  // namespace skid::app
