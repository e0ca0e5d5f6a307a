#include "app/robot_config.hpp"

#include <cmath>

namespace skid::app {

std::uint32_t RobotTiming::period_us() const { return static_cast<std::uint32_t>(std::llround(1e6 / rate_hz)); }

config::ConfigError RobotTiming::check() const {
  if (const config::ConfigError e = config::check_params(*this); !e.ok()) return e;
  const double period = 1e6 / rate_hz;
  if (std::fabs(period - std::round(period)) > 1e-6) return config::rule_violation(params(), "rate_hz");
  return {};
}

config::ConfigError CanConfig::check() const {
  if (const config::ConfigError e = config::check_params(*this); !e.ok()) return e;
  static constexpr std::uint32_t kCiaBitrates[] = {10000, 20000, 50000, 125000, 250000, 500000, 800000, 1000000};
  bool standard = false;
  for (const std::uint32_t b : kCiaBitrates) standard = standard || b == bitrate_bps;
  if (!standard) return config::rule_violation(params(), "bitrate_bps");
  for (std::size_t i = 0; i < drive_node_ids.size(); ++i) {
    bool clash = drive_node_ids[i] == localization_node_id;
    for (std::size_t j = 0; j < i; ++j) clash = clash || drive_node_ids[j] == drive_node_ids[i];
    if (clash) return config::rule_violation(params(), "drive_node_ids", static_cast<int>(i));
  }
  bool master_clash = master_node_id == localization_node_id;
  for (const std::uint8_t d : drive_node_ids) master_clash = master_clash || d == master_node_id;
  if (master_clash) return config::rule_violation(params(), "master_node_id");
  return {};
}

config::ConfigError RobotConfig::check() const {
  if (const config::ConfigError e = config::check_params(*this); !e.ok()) return e;
  if (!(duration_s * timing.rate_hz >= kMinRunPeriods)) return config::rule_violation(params(), "duration_s");
  if (!(duration_s / output.log_period_s <= kMaxLogRows))
    return config::rule_violation(OutputConfig::params(), "log_period_s").in_section("output");
  if (trajectory.type == trajectory::TrajectoryKind::kPolynomial &&
      !(trajectory.polynomial.heading_horizon_s >= duration_s))
    return config::rule_violation(trajectory::PolynomialConfig<double>::params(), "heading_horizon_s")
        .in_section("trajectory");
  if (!(supervisor.heartbeat_timeout_ms > can.heartbeat_producer_ms) ||
      !(std::uint64_t{supervisor.heartbeat_timeout_ms} * 1000u >= timing.period_us()))
    return config::rule_violation(SupervisorConfig::params(), "heartbeat_timeout_ms").in_section("supervisor");
  if (!(std::uint64_t{supervisor.enable_timeout_ms} * 1000u >= kEnablePeriods * timing.period_us()))
    return config::rule_violation(SupervisorConfig::params(), "enable_timeout_ms").in_section("supervisor");
  if (!(supervisor.master_heartbeat_timeout_ms > can.master_heartbeat_ms))
    return config::rule_violation(SupervisorConfig::params(), "master_heartbeat_timeout_ms").in_section("supervisor");
  if (target_deadline_ms(*this) > 0xFFFFu)  // the drives' target RPDO event timer, UNSIGNED16 ms
    return config::rule_violation(SupervisorConfig::params(), "max_missing_cycles").in_section("supervisor");
  if (!(motor.rated_torque_nm <= kMaxRatedTorqueNm))  // 0x6076 of the drives, UNSIGNED32 mN m
    return config::ConfigError{"rated_torque_nm", kRatedTorqueWireRule}.in_section("motor");
  if (!(std::floor(static_cast<double>(timing.period_us()) * supervisor.feedback_deadline_periods) >= 1.0))
    return config::rule_violation(SupervisorConfig::params(), "feedback_deadline_periods").in_section("supervisor");
  return {};
}

std::uint64_t target_deadline_ms(const RobotConfig& robot) {
  const std::uint64_t us = (std::uint64_t{robot.supervisor.max_missing_cycles} + 2u) * robot.timing.period_us();
  return (us + 999u) / 1000u;
}

canopen::RobotBusLayout bus_layout(const RobotConfig& robot) {
  canopen::RobotBusLayout l;
  for (int w = 0; w < canopen::kWheelCount; ++w) l.drive_node[w] = robot.can.drive_node_ids[static_cast<std::size_t>(w)];
  l.localization_node = robot.can.localization_node_id;
  l.actuation_delay_periods = static_cast<std::uint8_t>(robot.timing.actuation_delay_periods);
  l.heartbeat_producer_ms = robot.can.heartbeat_producer_ms;
  l.heartbeat_timeout_ms = robot.supervisor.heartbeat_timeout_ms;
  l.master_node = robot.can.master_node_id;
  l.master_heartbeat_ms = robot.can.master_heartbeat_ms;
  l.master_heartbeat_timeout_ms = robot.supervisor.master_heartbeat_timeout_ms;
  return l;
}

namespace {

/// A duration as whole control periods, rounded up; 0 stays 0 (off), anything else at least 1.
std::uint32_t cycles_of(double duration_s, std::uint32_t period_us) {
  if (!(duration_s > 0.0)) return 0;
  const double n = std::ceil(duration_s / (static_cast<double>(period_us) * 1e-6) - 1e-9);
  return n < 1.0 ? 1u : (n > 4294967295.0 ? 0xFFFFFFFFu : static_cast<std::uint32_t>(n));
}

}  // namespace

ControlNodeConfig control_node_config(const RobotConfig& robot) {
  ControlNodeConfig c;
  c.startup.layout = bus_layout(robot);
  c.startup.boot_up_timeout_us = std::uint64_t{robot.supervisor.boot_up_timeout_ms} * 1000u;
  c.startup.sdo_timeout_us = std::uint64_t{robot.supervisor.sdo_timeout_ms} * 1000u;
  c.startup.enable_timeout_us = std::uint64_t{robot.supervisor.enable_timeout_ms} * 1000u;
  c.startup.sdo_retries = static_cast<std::uint8_t>(robot.supervisor.sdo_retries);
  c.startup.peak_torque_nm = robot.motor.enabled ? robot.motor.peak_torque_nm : 0.0;
  c.startup.period_us = robot.timing.period_us();
  c.startup.abort_connection_option = static_cast<std::int16_t>(robot.supervisor.abort_connection_option);
  const std::uint64_t deadline_ms = target_deadline_ms(robot);
  c.startup.target_deadline_ms = static_cast<std::uint16_t>(deadline_ms > 0xFFFFu ? 0xFFFFu : deadline_ms);
  c.stop_timeout_us = std::uint64_t{robot.supervisor.stop_timeout_ms} * 1000u;
  c.braking.decel_mps2 = robot.supervisor.stop_decel_mps2;
  c.braking.yaw_decel_radps2 = robot.supervisor.stop_yaw_decel_radps2;
  c.braking.standstill_mps = robot.supervisor.standstill_mps;
  c.braking.standstill_radps = robot.supervisor.standstill_radps;
  c.decel_timeout_us = std::uint64_t{robot.supervisor.stop_decel_timeout_ms} * 1000u;
  c.period_us = robot.timing.period_us();
  c.cycles = static_cast<std::uint64_t>(std::llround(robot.duration_s / (static_cast<double>(c.period_us) * 1e-6)));
  c.feedback_deadline_us = static_cast<std::uint32_t>(
      std::floor(static_cast<double>(c.period_us) * robot.supervisor.feedback_deadline_periods));
  c.max_missing_cycles = robot.supervisor.max_missing_cycles;
  c.max_tracking_error_m = robot.supervisor.max_tracking_error_m;
  c.tracking_error_cycles = cycles_of(robot.supervisor.max_tracking_error_s, c.period_us);
  c.saturation_cycles = cycles_of(robot.supervisor.max_saturation_s, c.period_us);
  c.motor = robot.motor;
  c.allocation = robot.allocation;
  c.governor = robot.governor;
  // Without motor limits every reference is within reach: the governor has nothing to do, s = t.
  c.governor.enabled = robot.governor.enabled && robot.motor.enabled;
  c.governor_envelope =
      control::GovernorEnvelope<double>::of(robot.vehicle, robot.motor, robot.estimates.mu);
  return c;
}

std::uint64_t log_every_cycles(const RobotConfig& robot) {
  const double period_s = static_cast<double>(robot.timing.period_us()) * 1e-6;
  const long long n = std::llround(robot.output.log_period_s / period_s);
  return static_cast<std::uint64_t>(n < 1 ? 1 : n);
}

}  // namespace skid::app
