// Tagged configuration of the reference trajectory: the kind and the parameters of every kind, so that the
// host (scenario parser) and the firmware's start-up can describe any trajectory without heap memory.
#pragma once

#include <cstdint>

#include "config/config_error.hpp"
#include "config/param_table.hpp"
#include "trajectory/circle_trajectory.hpp"
#include "trajectory/polynomial_trajectory.hpp"
#include "trajectory/sine_trajectory.hpp"
#include "trajectory/spline_trajectory.hpp"

namespace skid::trajectory {

enum class TrajectoryKind : std::uint8_t { kCircle = 0, kPolynomial = 1, kSine = 2, kSpline = 3 };

inline constexpr const char* kTrajectoryKindNames[] = {"circle", "polynomial", "sine", "spline"};

constexpr const char* to_string(TrajectoryKind k) {
  const auto i = static_cast<unsigned>(k);
  return i < 4 ? kTrajectoryKindNames[i] : "?";
}

template <class S>
struct TrajectoryConfig {
  TrajectoryKind type = TrajectoryKind::kCircle;
  CircleConfig<S> circle{};          ///< used when type == kCircle (default: paper 4.1 with Wr = 1)
  PolynomialConfig<S> polynomial{};  ///< used when type == kPolynomial (default: paper 4.2)
  SineConfig<S> sine{};              ///< used when type == kSine (default: paper 4.3)
  SplineConfig<S> spline{};          ///< used when type == kSpline (default: empty, must be filled)

  /// The file's `trajectory` mapping: `type` and the keys of that type's config, in the same mapping.
  static constexpr const config::ParamTable& params();

  /// Checks the active type's parameters only; the error names the key as the file writes it inside
  /// `trajectory` ("radius_m", "waypoints[3].t_s"). The spline's speed and turn-rate checks need the built
  /// spline and come from AnyTrajectory::init().
  ConfigError check() const { return config::check_params(*this); }

  template <class T>
  TrajectoryConfig<T> cast() const {
    TrajectoryConfig<T> o;
    o.type = type;
    o.circle = circle.template cast<T>();
    o.polynomial = polynomial.template cast<T>();
    o.sine = sine.template cast<T>();
    o.spline = spline.template cast<T>();
    return o;
  }
};

template <class S>
inline constexpr config::Param kTrajectoryParams[] = {
    config::choice<&TrajectoryConfig<S>::type>("type", kTrajectoryKindNames, "the reference (docs/trajectories.md)")
        .as_required(),
    config::inline_section<&TrajectoryConfig<S>::circle>().only_with("type", TrajectoryKind::kCircle),
    config::inline_section<&TrajectoryConfig<S>::polynomial>().only_with("type", TrajectoryKind::kPolynomial),
    config::inline_section<&TrajectoryConfig<S>::sine>().only_with("type", TrajectoryKind::kSine),
    config::inline_section<&TrajectoryConfig<S>::spline>().only_with("type", TrajectoryKind::kSpline),
};

template <class S>
inline constexpr config::ParamTable kTrajectoryTable{kTrajectoryParams<S>};

template <class S>
constexpr const config::ParamTable& TrajectoryConfig<S>::params() {
  return kTrajectoryTable<S>;
}

}  // namespace skid::trajectory
