// The reference's path as a polyline, for the path-distance metric: the distance from the point z to the
// nearest point of the path z_r(t), t in [t0, t1], whatever the timing (docs/envelope.md). A run whose reference
// time lags behind the clock (the governor) follows the path, not the reference in time; this metric says how
// well.
//
// A query is answered from candidates: the segments within a radius of an earlier query's point, nearest to it
// first, which hold the nearest segment as long as the point stays near that centre (distance()); otherwise a
// tree of bounding boxes collects the candidates of a new centre. A candidate is measured only when its own
// bound, the tangent of its distance at the centre, says it may be nearer than the best so far: a point that
// moved along the path is no nearer to the segments beside its nearest. Either way the answer is the minimum over
// every segment.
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

  /// Distance from z to the nearest point of the polyline [m]: the minimum over every segment, exactly (the
  /// same value whatever the order of the queries).
  double distance(const Eigen::Vector2d& z) const;

  std::size_t points() const { return points_.size(); }

 private:
  static constexpr std::size_t kFan = 8;  ///< segments per box of level 0, boxes per box of the next level
  /// How much farther than the nearest segment the candidates of a new centre reach: kCandidateMarginSegments
  /// lengths of the nearest segment (at least kCandidateMarginMinM) plus kCandidateMarginFraction of the distance.
  /// A robot on the path moves about half a segment per 2 ms cycle (segments are 5 ms of the reference), so the
  /// candidates serve a few cycles; one far off the path moves little relative to its distance. Fewer
  /// instructions than 1, 4 or 7 segments, or a fixed 3 to 30 cm, on paper-poly, the yard loop, the circle
  /// with the governor and the figure-eight (callgrind).
  static constexpr double kCandidateMarginMinM = 0.001;
  static constexpr double kCandidateMarginSegments = 2;
  static constexpr double kCandidateMarginFraction = 0.1;
  /// Slack on every bound [m]: more than the rounding of distances of points within 1e6 m.
  static constexpr double kSlackM = 1e-6;
  /// A candidate's own lower bound at z is the tangent plane of its (convex) distance at the centre c:
  /// d(z) >= d(c) + g . (z - c), g the unit vector from the segment's nearest point to c. With M the largest
  /// coordinate magnitude of the path and of c (at least 1 m), the nearest point's rounding is under 1e-14 M, so
  /// where d(c) >= kGradientMinPerM M it turns g by less than 1e-6 rad, which moves the bound by less than
  /// kGradientSlack |z - c|. Elsewhere g is NaN: the bound compares false and the segment is measured.
  static constexpr double kGradientMinPerM = 1e-8;
  static constexpr double kGradientSlack = 1e-6;
  struct Candidate {
    double from_centre_m;  ///< the segment's distance to the centre
    double gx, gy;         ///< the gradient of the segment's distance at the centre (NaN where not kept)
    std::size_t segment;
  };
  struct Box {
    double x0, y0, x1, y1;
    void add(const Box& b);
    double distance_sq(const Eigen::Vector2d& z) const;  ///< 0 inside
  };
  void scan(std::size_t s0, std::size_t s1, const Eigen::Vector2d& z, double& best, std::size_t& best_segment) const;
  /// Appends to candidates_ every segment under node i of level + 1 within sqrt(r2) of c (level -1: the
  /// segments of leaf i; the top level's boxes are the children of node 0), skipping every box farther; each
  /// with its gradient where its distance is at least gradient_min_m (kGradientMinPerM M).
  void collect(int level, std::size_t i, const Eigen::Vector2d& c, double r2, double gradient_min_m) const;

  std::vector<Eigen::Vector2d> points_;
  double extent_m_ = 1;  ///< the largest coordinate magnitude of the path, at least 1 m
  /// levels_[0][i] bounds segments [i kFan, (i + 1) kFan], levels_[l][i] bounds boxes [i kFan, (i + 1) kFan] of
  /// level l - 1; the last level has at most kFan boxes.
  std::vector<std::vector<Box>> levels_;
  mutable std::size_t last_segment_ = 0;  ///< the previous answer's segment
  /// Every segment within candidate_radius_m_ of candidate_centre_, nearest first; empty before the first query.
  /// A query at z with e = |z - centre| and nearest candidate at d is answered from them when d + e <=
  /// radius: a segment nearer to z than d is nearer to the centre than d + e (triangle inequality).
  mutable std::vector<Candidate> candidates_;
  mutable Eigen::Vector2d candidate_centre_ = Eigen::Vector2d::Zero();
  mutable double candidate_radius_m_ = 0;
};

}  // namespace skid::sim
