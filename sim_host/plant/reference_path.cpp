#include "plant/reference_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skid::sim {
namespace {

double segment_distance_sq(const Eigen::Vector2d& z, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  double f = len2 > 0 ? (z - a).dot(ab) / len2 : 0.0;
  f = std::clamp(f, 0.0, 1.0);
  return (a + f * ab - z).squaredNorm();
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
    points_.push_back(traj.sample(t).p.head<2>());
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

void ReferencePath::descend(int level, std::size_t i, const Eigen::Vector2d& z, double& best,
                            std::size_t& best_segment) const {
  if (level < 0) {
    scan(i * kFan, std::min(points_.size() - 1, (i + 1) * kFan), z, best, best_segment);
    return;
  }
  const std::vector<Box>& boxes = levels_[static_cast<std::size_t>(level)];
  for (std::size_t c = i * kFan; c < std::min(boxes.size(), (i + 1) * kFan); ++c)
    if (boxes[c].distance_sq(z) < best) descend(level - 1, c, z, best, best_segment);
}

double ReferencePath::distance(const Eigen::Vector2d& z) const {
  if (points_.size() < 2) return points_.empty() ? 0.0 : (points_[0] - z).norm();
  // The previous answer's neighbourhood first: a tight bound, so that the boxes prune nearly everything. A box no
  // nearer than the best segment so far cannot hold a nearer one, so the minimum over the segments scanned is the
  // minimum over all of them, whatever the order.
  const std::size_t segments = points_.size() - 1;
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_segment = last_segment_;
  const std::size_t lo = last_segment_ >= kFan / 2 ? last_segment_ - kFan / 2 : 0;
  scan(lo, std::min(segments, last_segment_ + kFan / 2 + 1), z, best, best_segment);
  descend(static_cast<int>(levels_.size()) - 1, 0, z, best, best_segment);  // the roots: at most kFan boxes
  last_segment_ = best_segment;
  return std::sqrt(best);
}

}  // namespace skid::sim
