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
  for (std::size_t s = 0; s + 1 < points_.size(); s += kChunk) {
    const std::size_t e = std::min(points_.size() - 1, s + kChunk);
    Box b{points_[s].x(), points_[s].y(), points_[s].x(), points_[s].y()};
    for (std::size_t i = s; i <= e; ++i) {
      b.x0 = std::min(b.x0, points_[i].x());
      b.y0 = std::min(b.y0, points_[i].y());
      b.x1 = std::max(b.x1, points_[i].x());
      b.y1 = std::max(b.y1, points_[i].y());
    }
    boxes_.push_back(b);
  }
  for (std::size_t g = 0; g < boxes_.size(); g += kGroup) {
    Box b = boxes_[g];
    for (std::size_t c = g + 1; c < std::min(boxes_.size(), g + kGroup); ++c) b.add(boxes_[c]);
    groups_.push_back(b);
  }
}

double ReferencePath::distance(const Eigen::Vector2d& z) const {
  if (points_.size() < 2) return points_.empty() ? 0.0 : (points_[0] - z).norm();
  double best = std::numeric_limits<double>::infinity();
  auto scan = [&](std::size_t c) {
    const std::size_t s = c * kChunk, e = std::min(points_.size() - 1, s + kChunk);
    for (std::size_t i = s; i < e; ++i) best = std::min(best, segment_distance_sq(z, points_[i], points_[i + 1]));
  };
  scan(last_chunk_);  // the previous answer's chunk first: a good bound for the rest
  std::size_t best_chunk = last_chunk_;
  // a box (or a group of boxes) no nearer than the best so far cannot hold a nearer segment: the minimum over
  // the segments scanned is the minimum over all of them
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    if (groups_[g].distance_sq(z) >= best) continue;
    for (std::size_t c = g * kGroup; c < std::min(boxes_.size(), (g + 1) * kGroup); ++c) {
      if (c == last_chunk_ || boxes_[c].distance_sq(z) >= best) continue;
      const double before = best;
      scan(c);
      if (best < before) best_chunk = c;
    }
  }
  last_chunk_ = best_chunk;
  return std::sqrt(best);
}

}  // namespace skid::sim
