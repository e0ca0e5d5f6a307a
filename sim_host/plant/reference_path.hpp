// The reference's path as a polyline, for the path-distance metric: the distance from the point z to the
// nearest point of the path z_r(t), t in [t0, t1], whatever the timing (docs/envelope.md). A run whose reference
// time lags behind the clock (the governor) follows the path, not the reference in time; this metric says how
// well.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "trajectory/any_trajectory.hpp"

namespace skid::sim {

class ReferencePath {
 public:
  /// Samples z_r over [t0_s, t1_s] every step_s (host start-up; the polyline's chord error is negligible for
  /// the default step: 2.5 mm of sagitta on a 10 m circle at 10 m/s).
  ReferencePath(const trajectory::AnyTrajectory<double>& traj, double t0_s, double t1_s, double step_s = 0.005);

  /// Distance from z to the nearest point of the polyline [m].
  double distance(const Eigen::Vector2d& z) const;

  std::size_t points() const { return points_.size(); }

 private:
  static constexpr std::size_t kChunk = 32;  ///< segments per bounding box
  static constexpr std::size_t kGroup = 8;   ///< boxes per bounding box of the second level
  struct Box {
    double x0, y0, x1, y1;
    void add(const Box& b);
    double distance_sq(const Eigen::Vector2d& z) const;  ///< 0 inside
  };
  std::vector<Eigen::Vector2d> points_;
  std::vector<Box> boxes_;   ///< of segments [i kChunk, (i + 1) kChunk]
  std::vector<Box> groups_;  ///< of boxes [i kGroup, (i + 1) kGroup]
  mutable std::size_t last_chunk_ = 0;
};

}  // namespace skid::sim
