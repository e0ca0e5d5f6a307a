// The stretches of a sampled check: runs of consecutive samples where a condition holds (the envelope check and
// the gain checks report their warnings as such runs, one list per reason).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace skid::sim {

/// The maximal runs [first, last] of consecutive indices of points where holds(point) is true, in order.
template <class P, class Pred>
std::vector<std::pair<std::size_t, std::size_t>> runs_where(const std::vector<P>& points, Pred holds) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  bool open = false;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (holds(points[i])) {
      if (!open) runs.emplace_back(i, i);
      open = true;
      runs.back().second = i;
    } else {
      open = false;
    }
  }
  return runs;
}

}  // namespace skid::sim
