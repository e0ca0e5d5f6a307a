// Test helpers over parameter tables (config/param_table.hpp): comparing two configurations value by value,
// and the values just outside / just inside an entry's allowed interval.
#pragma once

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "config/param_table.hpp"
#include "config_file/param_text.hpp"

namespace skid::test {

/// The path of the first leaf whose values differ between a and b (bit for bit; texts by content), or "".
/// all = false: only the entries that apply (those a file holds).
inline std::string first_difference(const config::ParamTable& table, void* a, void* b, bool all = true) {
  const auto la = config_file::param_leaves(table, a, all);
  const auto lb = config_file::param_leaves(table, b, all);
  if (la.size() != lb.size()) return "(different tables)";
  for (std::size_t k = 0; k < la.size(); ++k) {
    const config::Param& p = *la[k].param;
    if (la[k].path != lb[k].path) return la[k].path + " / " + lb[k].path;
    if (p.type == config::ParamType::kText) {
      if (std::strcmp(p.get_text(la[k].owner), p.get_text(lb[k].owner)) != 0) return la[k].path;
      continue;
    }
    const int n = config::value_count(p, la[k].owner);
    if (n != config::value_count(p, lb[k].owner)) return la[k].path + " (count)";
    if (p.given != nullptr && p.given(la[k].owner) != p.given(lb[k].owner)) return la[k].path + " (given)";
    for (int i = 0; i < n; ++i) {
      const double x = p.get(la[k].owner, i), y = p.get(lb[k].owner, i);
      if (std::memcmp(&x, &y, sizeof x) != 0) return la[k].path + "[" + std::to_string(i) + "]";
    }
  }
  return "";
}

/// Values just outside r: an open bound itself, the next representable value beyond a closed one (integers:
/// one beyond). Empty for an unbounded interval.
inline std::vector<double> just_outside(const config::Interval& r, bool integral) {
  std::vector<double> v;
  const double inf = std::numeric_limits<double>::infinity();
  if (r.has_lo) v.push_back(r.lo_open ? r.lo : integral ? r.lo - 1.0 : std::nextafter(r.lo, -inf));
  if (r.has_hi) v.push_back(r.hi_open ? r.hi : integral ? r.hi + 1.0 : std::nextafter(r.hi, inf));
  return v;
}

/// Values just inside r at its bounds (the closed bound itself, the next value inside an open one).
inline std::vector<double> just_inside(const config::Interval& r, bool integral) {
  std::vector<double> v;
  const double inf = std::numeric_limits<double>::infinity();
  if (r.has_lo) v.push_back(!r.lo_open ? r.lo : integral ? r.lo + 1.0 : std::nextafter(r.lo, inf));
  if (r.has_hi) v.push_back(!r.hi_open ? r.hi : integral ? r.hi - 1.0 : std::nextafter(r.hi, -inf));
  return v;
}

/// The interval of value i of an entry (a record list's column interval, else the entry's).
inline const config::Interval& interval_of(const config::Param& p, int i) {
  return p.column_info != nullptr ? p.column_info[i % p.columns].range : p.range;
}

}  // namespace skid::test
