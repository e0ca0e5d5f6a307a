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
//   drop:                [[t0_s, t1_s, cob_id, probability]] a frame of the robot with that COB-ID is not sent
//   delay:               [[t0_s, t1_s, cob_id, cycles]]      ... is sent `cycles` SYNCs later, before that SYNC's
//                                                            answer (the frames of the SYNC at t, t0 <= t <= t1)
//   reorder:             [[t0_s, t1_s, cob_id, probability]] ... is sent after the robot's next frame
//   silence:             [[t0_s, t1_s, node]]                the node sends nothing (it still hears the bus)
//   localization_nan:    [[t0_s, t1_s]]                      the localization's X, Y are NaN: it sends "no fix"
// A SYNC whose answer lost a frame to drop, delay or silence, or carried "no fix", is followed by the lock-step
// period-complete frame (app/lockstep_period.hpp), so that the master's period ends as on the robot.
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
struct FrameWindow {  // duplicate, corrupt, flood, drop, delay, reorder
  double t0_s = 0, t1_s = 0, cob_id = 0, value = 1;
};
struct NodeWindow {  // silence
  double t0_s = 0, t1_s = 0, node = 1;
};
/// The most cycles a frame can be delayed by.
inline constexpr int kMaxDelayCycles = 16;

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
  std::array<FrameWindow, kMaxFaultEntries> drop{};
  int drop_count = 0;
  std::array<FrameWindow, kMaxFaultEntries> delay{};
  int delay_count = 0;
  std::array<FrameWindow, kMaxFaultEntries> reorder{};
  int reorder_count = 0;
  std::array<NodeWindow, kMaxFaultEntries> silence{};
  int silence_count = 0;
  std::array<Window, kMaxFaultEntries> localization_nan{};
  int localization_nan_count = 0;

  bool any() const {
    return drive_fault_count + heartbeat_kill_count + localization_jump_count + localization_freeze_count +
               duplicate_count + corrupt_count + flood_count + drop_count + delay_count + reorder_count +
               silence_count + localization_nan_count >
           0;
  }
  /// Whether an entry acts on the robot's own frames as they go out (heartbeat kill, silence, drop, delay, corrupt,
  /// duplicate, reorder): the fault injector passes every frame straight on without one.
  bool frame_faults() const {
    return heartbeat_kill_count + silence_count + drop_count + delay_count + corrupt_count + duplicate_count +
               reorder_count >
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
inline constexpr config::ParamColumn kDelayColumns[] = {
    {"t0_s", "s", config::interval("[0, 3600]")},
    {"t1_s", "s", config::interval("[0, 3600]")},
    {"cob_id", "", config::interval("[1, 2047]")},
    {"cycles", "", config::interval("[1, 16]")},
};
inline constexpr config::ParamColumn kNodeWindowColumns[] = {
    {"t0_s", "s", config::interval("[0, 3600]")},
    {"t1_s", "s", config::interval("[0, 3600]")},
    {"node", "", config::interval("[1, 127]")},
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
    config::records<&FaultSchedule::drop, &FaultSchedule::drop_count, &FrameWindow::t0_s, &FrameWindow::t1_s,
                    &FrameWindow::cob_id, &FrameWindow::value>(
        "drop", "a frame of the robot with that COB-ID is not sent, with the probability", kFrameWindowColumns, 0,
        kMaxFaultEntries)
        .with_rule("t0_s <= t1_s, cob_id a whole number"),
    config::records<&FaultSchedule::delay, &FaultSchedule::delay_count, &FrameWindow::t0_s, &FrameWindow::t1_s,
                    &FrameWindow::cob_id, &FrameWindow::value>(
        "delay", "a frame of the robot with that COB-ID is sent `cycles` SYNCs later", kDelayColumns, 0,
        kMaxFaultEntries)
        .with_rule("t0_s <= t1_s, cob_id and cycles whole numbers"),
    config::records<&FaultSchedule::reorder, &FaultSchedule::reorder_count, &FrameWindow::t0_s, &FrameWindow::t1_s,
                    &FrameWindow::cob_id, &FrameWindow::value>(
        "reorder", "a frame of the robot with that COB-ID is sent after its next frame, with the probability",
        kFrameWindowColumns, 0, kMaxFaultEntries)
        .with_rule("t0_s <= t1_s, cob_id a whole number"),
    config::records<&FaultSchedule::silence, &FaultSchedule::silence_count, &NodeWindow::t0_s, &NodeWindow::t1_s,
                    &NodeWindow::node>("silence", "the node sends no frame from t0 to t1", kNodeWindowColumns, 0,
                                       kMaxFaultEntries)
        .with_rule("t0_s <= t1_s, node a whole number"),
    config::records<&FaultSchedule::localization_nan, &FaultSchedule::localization_nan_count, &Window::t0_s,
                    &Window::t1_s>("localization_nan",
                                   "the localization's X, Y are NaN from t0 to t1: it sends \"no fix\"",
                                   kWindowColumns, 0, kMaxFaultEntries)
        .with_rule("t0_s <= t1_s"),
};
inline constexpr config::ParamTable kFaultScheduleTable{kFaultScheduleParams};
constexpr const config::ParamTable& FaultSchedule::params() { return kFaultScheduleTable; }

}  // namespace skid::sim
