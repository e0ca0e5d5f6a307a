#include "scenario/fault_schedule.hpp"

#include <cmath>

namespace skid::sim {

namespace {

bool whole(double v) { return std::floor(v) == v; }

}  // namespace

config::ConfigError FaultSchedule::check() const {
  if (const config::ConfigError e = config::check_params(*this); !e.ok()) return e;
  for (int i = 0; i < drive_fault_count; ++i)
    if (!whole(drive_fault[i].wheel) || !whole(drive_fault[i].error_code))
      return config::rule_violation(params(), "drive_fault", i);
  for (int i = 0; i < heartbeat_kill_count; ++i)
    if (!whole(heartbeat_kill[i].node)) return config::rule_violation(params(), "heartbeat_kill", i);
  for (int i = 0; i < localization_freeze_count; ++i)
    if (!(localization_freeze[i].t0_s <= localization_freeze[i].t1_s))
      return config::rule_violation(params(), "localization_freeze", i);
  for (int i = 0; i < localization_nan_count; ++i)
    if (!(localization_nan[i].t0_s <= localization_nan[i].t1_s))
      return config::rule_violation(params(), "localization_nan", i);
  for (int i = 0; i < silence_count; ++i)
    if (!(silence[i].t0_s <= silence[i].t1_s) || !whole(silence[i].node))
      return config::rule_violation(params(), "silence", i);
  const auto windows = [](const std::array<FrameWindow, kMaxFaultEntries>& w, int n, bool whole_value) {
    for (int i = 0; i < n; ++i)
      if (!(w[i].t0_s <= w[i].t1_s) || !whole(w[i].cob_id) || (whole_value && !whole(w[i].value))) return i;
    return -1;
  };
  if (const int i = windows(duplicate, duplicate_count, false); i >= 0)
    return config::rule_violation(params(), "duplicate", i);
  if (const int i = windows(corrupt, corrupt_count, false); i >= 0) return config::rule_violation(params(), "corrupt", i);
  if (const int i = windows(flood, flood_count, true); i >= 0) return config::rule_violation(params(), "flood", i);
  if (const int i = windows(drop, drop_count, false); i >= 0) return config::rule_violation(params(), "drop", i);
  if (const int i = windows(delay, delay_count, true); i >= 0) return config::rule_violation(params(), "delay", i);
  if (const int i = windows(reorder, reorder_count, false); i >= 0) return config::rule_violation(params(), "reorder", i);
  return {};
}

}  // namespace skid::sim
