// Tagged configuration of the reference trajectory: the kind and the parameters of every kind, so that the
// host (scenario parser) and the firmware's start-up can describe any trajectory without heap memory.
#pragma once

#include <cstdint>

#include "config/config_error.hpp"
#include "trajectory/circle_trajectory.hpp"
#include "trajectory/polynomial_trajectory.hpp"
#include "trajectory/sine_trajectory.hpp"
#include "trajectory/spline_trajectory.hpp"

namespace skid::trajectory {

enum class TrajectoryKind : std::uint8_t { kCircle = 0, kPolynomial = 1, kSine = 2, kSpline = 3 };

constexpr const char* to_string(TrajectoryKind k) {
  switch (k) {
    case TrajectoryKind::kCircle:
      return "circle";
    case TrajectoryKind::kPolynomial:
      return "polynomial";
    case TrajectoryKind::kSine:
      return "sine";
    case TrajectoryKind::kSpline:
      return "spline";
  }
  return "?";
}

template <class S>
struct TrajectoryConfig {
  TrajectoryKind kind = TrajectoryKind::kCircle;
  CircleConfig<S> circle{};          ///< used when kind == kCircle (default: paper 4.1 with Wr = 1)
  PolynomialConfig<S> polynomial{};  ///< used when kind == kPolynomial (default: paper 4.2)
  SineConfig<S> sine{};              ///< used when kind == kSine (default: paper 4.3)
  SplineConfig<S> spline{};          ///< used when kind == kSpline (default: empty, must be filled)

  /// Checks the active kind's parameters only. The field is named relative to that sub-config
  /// ("rc_m", "waypoints[3].t_s"); prefix it with to_string(kind) when reporting. The spline's speed and
  /// turn-rate checks need the built spline and come from AnyTrajectory::init().
  ConfigError check() const {
    switch (kind) {
      case TrajectoryKind::kCircle:
        return circle.check();
      case TrajectoryKind::kPolynomial:
        return polynomial.check();
      case TrajectoryKind::kSine:
        return sine.check();
      case TrajectoryKind::kSpline:
        return spline.check();
    }
    return {"kind", "circle, polynomial, sine or spline"};
  }

  template <class T>
  TrajectoryConfig<T> cast() const {
    TrajectoryConfig<T> o;
    o.kind = kind;
    o.circle = circle.template cast<T>();
    o.polynomial = polynomial.template cast<T>();
    o.sine = sine.template cast<T>();
    o.spline = spline.template cast<T>();
    return o;
  }
};

}  // namespace skid::trajectory
