// The torque one wheel's motor and gear can deliver, seen at the wheel shaft: a torque-limited drive with a
// linear torque-speed envelope in the motoring quadrants (a DC motor with a current limit), docs/motor-model.md.
//   - the command is clamped to the peak torque (the drive's 0x6072);
//   - when motoring (torque and wheel speed of one sign) it is further limited to
//     stall_torque_nm (1 - |omega_wheel| / no_load_speed_radps), never below zero;
//   - braking (torque against the speed) is limited by the peak torque only.
// The one actuator model of the project: the simulated plant and the emulated drives (sim_host) apply limit(),
// the firmware's allocation (control/wheel_allocation.hpp) plans within torque_bounds() -- the same arithmetic,
// limit(c, w) == clamp(c, bounds(w).lo, bounds(w).hi) -- and the start-up writes 0x6072 =
// max_torque_permille() (docs/envelope.md).
//
// Defaults are plausible for an ATRV-2-class robot and are assumptions, not data of the real robot. Sizing:
// to skid-turn on the spot the drive must overcome the resistive moment (7) at full slip, about
// 2 mu a b m g / (a + b) = 452 N m for mu = 0.9, which with F2 = 2 tau (F_right - F_left) takes about 360 N
// per wheel, 72 N m at the wheel; a peak of 100 N m leaves margin for acceleration.
#pragma once

#include <cstdint>

#include "config/param_table.hpp"
#include "math/scalar_math.hpp"

namespace skid::model {

template <class S>
struct MotorEnvelope {
  bool enabled = true;                  ///< false: no limit but the wire's (the drives run at 0x6072 = 32767)
  S rated_torque_nm = S(30);            ///< CiA 402 0x6076: the unit of the torque objects (0.1 % of it)
  S peak_torque_nm = S(100);            ///< 0x6072, the drive's maximum torque; >= rated
  S stall_torque_nm = S(200);           ///< torque at zero speed of the linear envelope
  S no_load_speed_radps = S(15);        ///< wheel speed where the envelope reaches zero (3 m/s at the rim)

  /// The interval of torques one drive can deliver at a wheel speed [N m].
  struct Bounds {
    S lo_nm;  ///< most negative torque
    S hi_nm;  ///< most positive torque; lo_nm <= 0 <= hi_nm
  };

  /// The motoring limit of the torque-speed line at a wheel speed, max(0, stall (1 - |w| / w0)), capped at the
  /// peak torque [N m].
  S motoring_limit_nm(S wheel_speed_radps) const {
    const S line = stall_torque_nm * (S(1) - math::abs(wheel_speed_radps) / no_load_speed_radps);
    const S envelope = S(0) < line ? line : S(0);
    return envelope < peak_torque_nm ? envelope : peak_torque_nm;
  }

  /// What limit() lets through at a wheel speed: [-peak, peak] narrowed on the motoring side (torque of the
  /// speed's sign) to the torque-speed line. Only meaningful when enabled.
  Bounds bounds(S wheel_speed_radps) const {
    if (wheel_speed_radps > S(0)) return {-peak_torque_nm, motoring_limit_nm(wheel_speed_radps)};
    if (wheel_speed_radps < S(0)) return {-motoring_limit_nm(wheel_speed_radps), peak_torque_nm};
    return {-peak_torque_nm, peak_torque_nm};
  }

  /// Torque the drive delivers for a command at a wheel speed (the command itself when not enabled):
  /// the command clamped to bounds(wheel_speed_radps).
  S limit(S command_nm, S wheel_speed_radps) const {
    if (!enabled) return command_nm;
    return within(command_nm, bounds(wheel_speed_radps));
  }
  /// limit() with the bounds at the wheel's speed given (wheels that turn alike share them); enabled only.
  static S within(S command_nm, const Bounds& b) { return math::clamp(command_nm, b.lo_nm, b.hi_nm); }

  /// The value the start-up writes to 0x6072 (per mille of the rated torque 0x6076): peak / rated when enabled,
  /// else 32767 (the INTEGER16 range of 0x6071: no limit but the wire's).
  std::uint16_t max_torque_permille() const {
    if (!enabled) return std::uint16_t{32767};
    const S permille = S(1000) * peak_torque_nm / rated_torque_nm + S(0.5);
    return static_cast<std::uint16_t>(static_cast<int>(math::floor(permille)));
  }

  /// Wheel speed at which the motoring torque reaches zero, the motors' top speed [rad/s].
  S top_speed_radps() const { return no_load_speed_radps; }

  /// The file keys (motor.*), units and ranges.
  static constexpr const config::ParamTable& params();
  /// Every torque and speed > 0, rated <= peak <= 32.767 rated.
  config::ConfigError check() const;

  template <class T>
  MotorEnvelope<T> cast() const {
    return {enabled, T(rated_torque_nm), T(peak_torque_nm), T(stall_torque_nm), T(no_load_speed_radps)};
  }
};

template <class S>
inline constexpr config::Param kMotorEnvelopeParams[] = {
    config::boolean<&MotorEnvelope<S>::enabled>(
        "enabled", "apply the limits: 0x6072 = peak / rated on the drives and, in the simulator, the envelope"),
    config::number<&MotorEnvelope<S>::rated_torque_nm>("rated_torque_nm", "N m", "[1e-3, 1e5]",
                                                       "rated torque, 0x6076: the unit of 0x6071/0x6077 (0.1 % of it)"),
    config::number<&MotorEnvelope<S>::peak_torque_nm>("peak_torque_nm", "N m", "[1e-3, 1e6]",
                                                      "peak (current-limited) torque, 0x6072")
        .with_rule(">= rated_torque_nm and <= 32.767 rated_torque_nm (0x6072 is per mille of the rated torque)"),
    config::number<&MotorEnvelope<S>::stall_torque_nm>("stall_torque_nm", "N m", "[1e-3, 1e6]",
                                                       "torque at zero speed of the linear torque-speed envelope"),
    config::number<&MotorEnvelope<S>::no_load_speed_radps>("no_load_speed_radps", "rad/s", "[1e-2, 1e4]",
                                                           "wheel speed at which the envelope reaches zero torque"),
};

template <class S>
inline constexpr config::ParamTable kMotorEnvelopeTable{kMotorEnvelopeParams<S>};

template <class S>
constexpr const config::ParamTable& MotorEnvelope<S>::params() {
  return kMotorEnvelopeTable<S>;
}

template <class S>
config::ConfigError MotorEnvelope<S>::check() const {
  if (const config::ConfigError e = config::check_params(*this); !e.ok()) return e;
  if (!(peak_torque_nm >= rated_torque_nm) || !(peak_torque_nm <= S(32.767) * rated_torque_nm))
    return config::rule_violation(params(), "peak_torque_nm");
  return {};
}

}  // namespace skid::model
