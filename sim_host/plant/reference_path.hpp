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
  static constexpr std::size_t kFan = 8;  ///< segments per box of level 0, boxes per box of the next level
  struct Box {
    double x0, y0, x1, y1;
    void add(const Box& b);
    double distance_sq(const Eigen::Vector2d& z) const;  ///< 0 inside
  };
  /// The nearest segment under node i of level + 1 (level -1: the segments of leaf i; the top level's boxes are
  /// the children of node 0), skipping every box no nearer than the best so far.
  void descend(int level, std::size_t i, const Eigen::Vector2d& z, double& best, std::size_t& best_segment) const;
  void scan(std::size_t s0, std::size_t s1, const Eigen::Vector2d& z, double& best, std::size_t& best_segment) const;

  std::vector<Eigen::Vector2d> points_;
  /// levels_[0][i] bounds segments [i kFan, (i + 1) kFan], levels_[l][i] bounds boxes [i kFan, (i + 1) kFan] of
  /// level l - 1; the last level has at most kFan boxes.
  std::vector<std::vector<Box>> levels_;
  mutable std::size_t last_segment_ = 0;  ///< the previous answer's segment
};

}  // namespace skid::sim
