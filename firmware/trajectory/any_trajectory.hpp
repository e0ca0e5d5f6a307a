// Holder of every concrete trajectory, so that one built from a TrajectoryConfig needs no heap memory.
// Size: dominated by the polynomial's and the spline's heading tables (about 1025 + 1009 entries of S)
// and the spline's 63 segments; roughly 26 kB for double, 13 kB for float.
#pragma once

#include "config/config_error.hpp"
#include "trajectory/circle_trajectory.hpp"
#include "trajectory/polynomial_trajectory.hpp"
#include "trajectory/reference_sample.hpp"
#include "trajectory/sine_trajectory.hpp"
#include "trajectory/spline_trajectory.hpp"
#include "trajectory/trajectory_config.hpp"

namespace skid::trajectory {

template <class S>
class AnyTrajectory {
 public:
  /// Builds the trajectory of config.type. On success it becomes the active one; on failure the previously
  /// active trajectory stays (initially the default circle of paper 4.1, Wr = 1) and the error names the
  /// key as the file's `trajectory` mapping writes it.
  ConfigError init(const TrajectoryConfig<S>& config) {
    ConfigError e{"type", "one of: circle, polynomial, sine, spline"};
    switch (config.type) {
      case TrajectoryKind::kCircle:
        e = circle_.init(config.circle);
        break;
      case TrajectoryKind::kPolynomial:
        e = polynomial_.init(config.polynomial);
        break;
      case TrajectoryKind::kSine:
        e = sine_.init(config.sine);
        break;
      case TrajectoryKind::kSpline:
        e = spline_.init(config.spline);
        break;
    }
    if (e.ok()) kind_ = config.type;
    return e;
  }

  TrajectoryKind kind() const { return kind_; }

  const Trajectory<S>& get() const {
    switch (kind_) {
      case TrajectoryKind::kPolynomial:
        return polynomial_;
      case TrajectoryKind::kSine:
        return sine_;
      case TrajectoryKind::kSpline:
        return spline_;
      case TrajectoryKind::kCircle:
        break;
    }
    return circle_;
  }

  ReferenceSample<S> sample(S t_s) const { return get().sample(t_s); }
  Eigen::Matrix<S, 3, 1> pose(S t_s) const { return get().pose(t_s); }

 private:
  TrajectoryKind kind_ = TrajectoryKind::kCircle;
  CircleTrajectory<S> circle_{};
  PolynomialTrajectory<S> polynomial_{};
  SineTrajectory<S> sine_{};
  SplineTrajectory<S> spline_{};
};

}  // namespace skid::trajectory
