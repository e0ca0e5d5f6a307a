// What the actuators did with a controller's previous output: the controller interface's knowledge of the
// envelope (docs/envelope.md). The control node fills it from the wheel allocation (control/wheel_allocation.hpp)
// and passes it to TrackingController::step(); paper mode (continuous control, no actuator) passes none.
#pragma once

#include <cstdint>

#include "math/rotation.hpp"

namespace skid::control {

/// Which directions of u = (F1, F2) the allocation could not follow, in the manner of ArduPilot's motor limit
/// flags (AP_MotorsUGV limit.throttle_upper / throttle_lower / steer_left / steer_right).
struct LimitFlags {
  bool F1_high = false;   ///< F1 could not be raised to the demand
  bool F1_low = false;    ///< F1 could not be lowered to the demand
  bool F2_left = false;   ///< the counter-clockwise (positive) yaw moment could not be raised to the demand
  bool F2_right = false;  ///< the clockwise (negative) yaw moment could not be raised to the demand

  bool any() const { return F1_high || F1_low || F2_left || F2_right; }
  bool F1() const { return F1_high || F1_low; }
  bool F2() const { return F2_left || F2_right; }
  /// Bit 0 F1_high, 1 F1_low, 2 F2_left, 3 F2_right (the CSV's limit_flags column).
  std::uint8_t bits() const {
    return static_cast<std::uint8_t>((F1_high ? 1u : 0u) | (F1_low ? 2u : 0u) | (F2_left ? 4u : 0u) |
                                     (F2_right ? 8u : 0u));
  }
};

/// The actuation a controller step is given.
template <class S>
struct Actuation {
  /// An envelope bounds the actuators (firmware mode with the motor limits enabled): the controllers' own limits
  /// apply (the IOL's outer-loop limits). False in paper mode and without motor limits: the laws as published.
  bool bounded = false;
  /// The fields below describe the previous step (false at the first step of a run and in paper mode).
  bool valid = false;
  math::Vec2<S> u_commanded = math::Vec2<S>::Zero();  ///< the previous step's u = (F1 [N], F2 [N m])
  math::Vec2<S> u_achieved = math::Vec2<S>::Zero();   ///< what the allocation gave of it
  LimitFlags limits;                                  ///< the directions it could not follow

  /// True when the previous step was cut in some direction.
  bool saturated() const { return valid && limits.any(); }

  template <class T>
  Actuation<T> cast() const {
    return {bounded, valid, u_commanded.template cast<T>(), u_achieved.template cast<T>(), limits};
  }
};

}  // namespace skid::control
