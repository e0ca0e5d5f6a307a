#include "plant/reference_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skid::sim {
namespace {

/// The point of segment [a, b] nearest to z.
Eigen::Vector2d segment_foot(const Eigen::Vector2d& z, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  double f = len2 > 0 ? (z - a).dot(ab) / len2 : 0.0;
  f = std::clamp(f, 0.0, 1.0);
  return a + f * ab;
}

double segment_distance_sq(const Eigen::Vector2d& z, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (segment_foot(z, a, b) - z).squaredNorm();
}

}  // namespace

void ReferencePath::Box::add(const Box& b) {
  x0 = std::min(x0, b.x0);
  y0 = std::min(y0, b.y0);
  x1 = std::max(x1, b.x1);
  y1 = std::max(y1, b.y1);
}

double ReferencePath::Box::distance_sq(const Eigen::Vector2d& z) const {
  const double dx = std::max({x0 - z.x(), 0.0, z.x() - x1});
  const double dy = std::max({y0 - z.y(), 0.0, z.y() - y1});
  return dx * dx + dy * dy;
}

ReferencePath::ReferencePath(const trajectory::AnyTrajectory<double>& traj, double t0_s, double t1_s, double step_s) {
  const long long n = std::max<long long>(1, std::llround((t1_s - t0_s) / step_s));
  points_.reserve(static_cast<std::size_t>(n + 1));
  for (long long i = 0; i <= n; ++i) {
    const double t = t0_s + (t1_s - t0_s) * static_cast<double>(i) / static_cast<double>(n);
    points_.push_back(traj.pose(t).head<2>());
    extent_m_ = std::max(extent_m_, points_.back().cwiseAbs().maxCoeff());
  }
  std::vector<Box> level;
  for (std::size_t s = 0; s + 1 < points_.size(); s += kFan) {
    const std::size_t e = std::min(points_.size() - 1, s + kFan);
    Box b{points_[s].x(), points_[s].y(), points_[s].x(), points_[s].y()};
    for (std::size_t i = s; i <= e; ++i) b.add(Box{points_[i].x(), points_[i].y(), points_[i].x(), points_[i].y()});
    level.push_back(b);
  }
  levels_.push_back(level);
  while (levels_.back().size() > kFan) {
    const std::vector<Box>& below = levels_.back();
    std::vector<Box> up;
    for (std::size_t g = 0; g < below.size(); g += kFan) {
      Box b = below[g];
      for (std::size_t c = g + 1; c < std::min(below.size(), g + kFan); ++c) b.add(below[c]);
      up.push_back(b);
    }
    levels_.push_back(std::move(up));
  }
  candidates_.reserve(points_.size() - 1);
}

void ReferencePath::scan(std::size_t s0, std::size_t s1, const Eigen::Vector2d& z, double& best,
                         std::size_t& best_segment) const {
  for (std::size_t i = s0; i < s1; ++i) {
    const double d = segment_distance_sq(z, points_[i], points_[i + 1]);
    if (d < best) {
      best = d;
      best_segment = i;
    }
  }
}

void ReferencePath::collect(int level, std::size_t i, const Eigen::Vector2d& c, double r2,
                            double gradient_min_m) const {
  if (level < 0) {
    for (std::size_t s = i * kFan; s < std::min(points_.size() - 1, (i + 1) * kFan); ++s) {
      const Eigen::Vector2d away = c - segment_foot(c, points_[s], points_[s + 1]);
      const double d2 = away.squaredNorm();
      if (!(d2 <= r2)) continue;
      const double d_m = std::sqrt(d2);
      // The gradient of the segment's distance at c, where its direction is sure (see Candidate).
      const Eigen::Vector2d g = d_m >= gradient_min_m ? Eigen::Vector2d(away / d_m)
                                                  : Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
      candidates_.push_back(Candidate{d_m, g.x(), g.y(), s});
    }
    return;
  }
  const std::vector<Box>& boxes = levels_[static_cast<std::size_t>(level)];
  for (std::size_t b = i * kFan; b < std::min(boxes.size(), (i + 1) * kFan); ++b)
    if (boxes[b].distance_sq(c) <= r2) collect(level - 1, b, c, r2, gradient_min_m);
}

double ReferencePath::distance(const Eigen::Vector2d& z) const {
  if (points_.size() < 2) return points_.empty() ? 0.0 : (points_[0] - z).norm();
  double upper_sq = std::numeric_limits<double>::infinity();  // a bound on the nearest segment's squared distance
  if (!candidates_.empty()) {
    // Nearest candidates first; once a candidate's lower bound |c - s| - |z - c| reaches the best distance so
    // far, no later one can be nearer. Both bounds are compared as thresholds on |c - s| that move with the best.
    const Eigen::Vector2d moved = z - candidate_centre_;
    const double e_m = moved.norm();
    const double tangent_slack_m = kSlackM + kGradientSlack * e_m;
    double best = std::numeric_limits<double>::infinity();
    double break_at_m = best, skip_at_m = best;
    std::size_t best_segment = last_segment_;
    for (const Candidate& c : candidates_) {
      if (c.from_centre_m >= break_at_m) break;
      // This segment's own bound, its distance's tangent at the centre (the distance to a segment is convex):
      // a point that moved along the path is no nearer to a segment beside it.
      if (c.from_centre_m + c.gx * moved.x() + c.gy * moved.y() >= skip_at_m) continue;
      const double d2 = segment_distance_sq(z, points_[c.segment], points_[c.segment + 1]);
      if (d2 < best) {
        best = d2;
        best_segment = c.segment;
        const double best_m = std::sqrt(best);
        break_at_m = best_m + e_m + kSlackM;
        skip_at_m = best_m + tangent_slack_m;
      }
    }
    last_segment_ = best_segment;
    const double nearest_m = std::sqrt(best);
    if (nearest_m + e_m + kSlackM <= candidate_radius_m_) return nearest_m;
    upper_sq = best;
  }
  // A new centre at z. The nearest segment is no farther than any segment's distance, the previous answer's
  // neighbourhood's or (above) the candidates': every segment within that bound plus the margin is collected,
  // and the nearest is among them.
  const std::size_t segments = points_.size() - 1;
  const std::size_t lo = last_segment_ >= kFan / 2 ? last_segment_ - kFan / 2 : 0;
  scan(lo, std::min(segments, last_segment_ + kFan / 2 + 1), z, upper_sq, last_segment_);
  const double upper_m = std::sqrt(upper_sq);
  candidate_centre_ = z;
  const double segment_m = (points_[last_segment_ + 1] - points_[last_segment_]).norm();
  candidate_radius_m_ = upper_m + std::max(kCandidateMarginMinM, kCandidateMarginSegments * segment_m) +
                        kCandidateMarginFraction * upper_m;
  candidates_.clear();  // capacity: every segment (constructor), so collect() does not allocate
  const double reach_m = candidate_radius_m_ + kSlackM;
  collect(static_cast<int>(levels_.size()) - 1, 0, z, reach_m * reach_m,
          kGradientMinPerM * std::max(extent_m_, z.cwiseAbs().maxCoeff()));
  if (candidates_.empty()) return std::sqrt(upper_sq);  // z not finite: no distance compares
  std::sort(candidates_.begin(), candidates_.end(),
            [](const Candidate& a, const Candidate& b) { return a.from_centre_m < b.from_centre_m; });
  last_segment_ = candidates_.front().segment;
  return candidates_.front().from_centre_m;  // sqrt is monotonic: the square root of the least squared distance
}

}  // namespace skid::sim
