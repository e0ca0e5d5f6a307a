// The faults a scenario injects into firmware mode (skid-sim --mode firmware and skid-plant over vcan alike:
// the emulated robot applies them, sim_host/emu/fault_injector.hpp), as the scenario's `faults:` mapping:
// one list per kind, each entry a record of numbers, times in seconds of the run (t = k T from the first
// cycle, k counted by the emulated robot's SYNCs). A probability draws per frame from one generator seeded
// by `seed`, in the order the frames pass, so a run is the same in-process and over vcan.
//
//   drive_fault:         [[t_s, wheel, error_code]]          the drive of wheel 1..4 faults: EMCY error_code,
//                                                            statusword fault
//   heartbeat_kill:      [[t_s, node]]                       node stops sending its heartbeat from t_s on
//   localization_jump:   [[t_s, dx_m, dy_m]]                 the localization's X, Y jump by (dx, dy) from t_s on
//   localization_freeze: [[t0_s, t1_s]]                      the localization repeats its pose of t0 until t1
//   duplicate:           [[t0_s, t1_s, cob_id, probability]] a frame of the robot with that COB-ID goes out twice
//   corrupt:             [[t0_s, t1_s, cob_id, probability]] ... with its first data byte inverted
//   flood:               [[t0_s, t1_s, cob_id, frames]]      `frames` extra frames of that COB-ID after each SYNC
// (frames that the firmware's lock-step loop awaits are never withheld: see docs/faults.md.)
#pragma once

#include <array>
#include <cstdint>

#include "config/param_table.hpp"

namespace skid::sim {

inline constexpr int kMaxFaultEntries = 8;

struct FaultAt {  // drive_fault
  double t_s = 0, wheel = 1, error_code = 0x1000;
};
struct NodeAt {  // heartbeat_kill
  double t_s = 0, node = 1;
};
struct JumpAt {  // localization_jump
  double t_s = 0, dx_m = 0, dy_m = 0;
};
struct Window {  // localization_freeze
  double t0_s = 0, t1_s = 0;
};
struct FrameWindow {  // duplicate, corrupt, flood
  double t0_s = 0, t1_s = 0, cob_id = 0, value = 1;
};

struct FaultSchedule {
  std::uint32_t seed = 1;
  std::array<FaultAt, kMaxFaultEntries> drive_fault{};
  int drive_fault_count = 0;
  std::array<NodeAt, kMaxFaultEntries> heartbeat_kill{};
  int heartbeat_kill_count = 0;
  std::array<JumpAt, kMaxFaultEntries> localization_jump{};
  int localization_jump_count = 0;
  std::array<Window, kMaxFaultEntries> localization_freeze{};
  int localization_freeze_count = 0;
  std::array<FrameWindow, kMaxFaultEntries> duplicate{};
  int duplicate_count = 0;
  std::array<FrameWindow, kMaxFaultEntries> corrupt{};
  int corrupt_count = 0;
  std::array<FrameWindow, kMaxFaultEntries> flood{};
  int flood_count = 0;

  bool any() const {
    return drive_fault_count + heartbeat_kill_count + localization_jump_count + localization_freeze_count +
               duplicate_count + corrupt_count + flood_count >
           0;
  }
  static constexpr const config::ParamTable& params();
  /// The table's ranges, then: whole wheels, nodes, error codes, COB-IDs and frame counts; t0 <= t1.
  config::ConfigError check() const;
};

inline constexpr config::ParamColumn kDriveFaultColumns[] = {
    {"t_s", "s", config::interval("[0, 3600]")},
    {"wheel", "", config::interval("[1, 4]")},
    {"error_code", "", config::interval("[1, 65535]")},
};
inline constexpr config::ParamColumn kHeartbeatKillColumns[] = {
    {"t_s", "s", config::interval("[0, 3600]")},
    {"node", "", config::interval("[1, 127]")},
};
inline constexpr config::ParamColumn kJumpColumns[] = {
    {"t_s", "s", config::interval("[0, 3600]")},
    {"dx_m", "m", config::interval("[-1000, 1000]")},
    {"dy_m", "m", config::interval("[-1000, 1000]")},
};
inline constexpr config::ParamColumn kWindowColumns[] = {
    {"t0_s", "s", config::interval("[0, 3600]")},
    {"t1_s", "s", config::interval("[0, 3600]")},
};
inline constexpr config::ParamColumn kFrameWindowColumns[] = {
    {"t0_s", "s", config::interval("[0, 3600]")},
    {"t1_s", "s", config::interval("[0, 3600]")},
    {"cob_id", "", config::interval("[1, 2047]")},
    {"probability", "", config::interval("[0, 1]")},
};
inline constexpr config::ParamColumn kFloodColumns[] = {
    {"t0_s", "s", config::interval("[0, 3600]")},
    {"t1_s", "s", config::interval("[0, 3600]")},
    {"cob_id", "", config::interval("[1, 2047]")},
    {"frames", "", config::interval("[1, 64]")},
};

inline constexpr config::Param kFaultScheduleParams[] = {
    config::integer<&FaultSchedule::seed>("seed", "", "[1, 1000000000]", "seeds the per-frame draws"),
    config::records<&FaultSchedule::drive_fault, &FaultSchedule::drive_fault_count, &FaultAt::t_s, &FaultAt::wheel,
                    &FaultAt::error_code>("drive_fault", "a drive faults at t_s: EMCY error_code, statusword fault",
                                          kDriveFaultColumns, 0, kMaxFaultEntries)
        .with_rule("wheel and error_code whole numbers"),
    config::records<&FaultSchedule::heartbeat_kill, &FaultSchedule::heartbeat_kill_count, &NodeAt::t_s, &NodeAt::node>(
        "heartbeat_kill", "the node sends no heartbeat from t_s on", kHeartbeatKillColumns, 0, kMaxFaultEntries)
        .with_rule("node a whole number"),
    config::records<&FaultSchedule::localization_jump, &FaultSchedule::localization_jump_count, &JumpAt::t_s,
                    &JumpAt::dx_m, &JumpAt::dy_m>("localization_jump",
                                                  "the localization's X, Y are off by (dx, dy) from t_s on",
                                                  kJumpColumns, 0, kMaxFaultEntries),
    config::records<&FaultSchedule::localization_freeze, &FaultSchedule::localization_freeze_count, &Window::t0_s,
                    &Window::t1_s>("localization_freeze", "the localization repeats its state of t0 until t1",
                                   kWindowColumns, 0, kMaxFaultEntries)
        .with_rule("t0_s <= t1_s"),
    config::records<&FaultSchedule::duplicate, &FaultSchedule::duplicate_count, &FrameWindow::t0_s,
                    &FrameWindow::t1_s, &FrameWindow::cob_id, &FrameWindow::value>(
        "duplicate", "a frame of the robot with that COB-ID goes out twice, with the probability",
        kFrameWindowColumns, 0, kMaxFaultEntries)
        .with_rule("t0_s <= t1_s, cob_id a whole number"),
    config::records<&FaultSchedule::corrupt, &FaultSchedule::corrupt_count, &FrameWindow::t0_s, &FrameWindow::t1_s,
                    &FrameWindow::cob_id, &FrameWindow::value>(
        "corrupt", "a frame of the robot with that COB-ID has its first data byte inverted, with the probability",
        kFrameWindowColumns, 0, kMaxFaultEntries)
        .with_rule("t0_s <= t1_s, cob_id a whole number"),
    config::records<&FaultSchedule::flood, &FaultSchedule::flood_count, &FrameWindow::t0_s, &FrameWindow::t1_s,
                    &FrameWindow::cob_id, &FrameWindow::value>(
        "flood", "extra frames (8 bytes of 0xFF) of that COB-ID after each SYNC", kFloodColumns, 0, kMaxFaultEntries)
        .with_rule("t0_s <= t1_s, cob_id and frames whole numbers"),
};
inline constexpr config::ParamTable kFaultScheduleTable{kFaultScheduleParams};
constexpr const config::ParamTable& FaultSchedule::params() { return kFaultScheduleTable; }

}  // namespace skid::sim
