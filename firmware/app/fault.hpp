// Faults of the firmware as numbers (after CANopenNode's error codes): what was detected (FaultCode), on
// which node, a detail number and an auxiliary one whose meaning each code states, the cycle and the time,
// and the reaction the reaction table assigns. The core holds no text for them: the to_string tables and the
// description of a record are made at the edge (firmware/boards/linux/fault/fault_text.hpp); tests assert on
// codes. docs/faults.md lists every code with its detection, reaction, time to safe state and test.
//
// Reactions, in increasing severity (a more severe fault escalates a stop in progress):
//   kWarn            counted, latched and reported; the run goes on;
//   kControlledStop  the master brings the robot to a stop itself (the deceleration step of the stop
//                    sequence), then quick stop to every drive, waits for the drives to report the stop, NMT stop;
//   kQuickStop       zero torque targets and quick stop at once, wait for the drives, NMT stop;
//   kDisableVoltage  zero torque targets and disable voltage (torque off, the drive coasts), wait, NMT stop.
#pragma once

#include <cstdint>

namespace skid::app {

enum class FaultCode : std::uint8_t {
  kNone = 0,
  // ---- start-up (the node's configuration, the start-up sequence: canopen::StartupErrorKind)
  kConfigInvalid,     ///< the control node's configuration failed its check (ControlNode::config_error())
  kBootUpTimeout,     ///< node: no boot-up after the NMT reset
  kSdoFailed,         ///< node; detail: SDO abort code (sent on a timeout, else received); aux: index << 8 | sub
  kObjectMissing,     ///< node; detail: abort code; aux: index << 8 | sub of a required object the node lacks
  kRatedTorqueZero,   ///< node: 0x6076 read as 0
  kMaxTorqueRange,    ///< node; detail: 0x6072 computed from the node's 0x6076, outside [1, 65535]
  kValueOutOfRange,   ///< node; detail: a configured value; aux: index << 8 | sub of the object it does not fit
  kScriptOverflow,    ///< node: its start-up script exceeds the capacity
  kEnableTimeout,     ///< node; detail: canopen::Cia402State the drive stayed in
  kObjectSkipped,     ///< node; detail: abort code; aux: index << 8 | sub of an optional object it lacks
  // ---- nodes while the drives are enabled
  kEmcy,              ///< node; detail: EMCY error code (not 0); aux: error register
  kShortEmcy,         ///< node; detail: its DLC (< 8): a malformed EMCY, counted and reported
  kHeartbeatTimeout,  ///< node: no heartbeat for longer than supervisor.heartbeat_timeout_ms
  kNodeRebooted,      ///< node: a boot-up (the node reset itself)
  kNodeStateChanged,  ///< node; detail: the canopen::NmtState its heartbeat reports (not operational)
  kDriveLeftOperationEnabled,  ///< node; detail: the statusword
  kLocalizationNoFix, ///< node: a pose frame with "no fix" (canopen::kPoseNoFix); the frame is not used
  // ---- the control cycle
  kFeedbackMissing,   ///< detail: the feedback_bit mask missing in the last cycle; aux: cycles in a row
  kSyncStarved,       ///< the loop was late by whole periods (SYNC skipped); aux: cycles in a row without feedback
  kSyncLate,          ///< detail: how late the SYNC went out [us] (beyond the loop's slack)
  kFrameRefused,      ///< a frame the bus did not queue (deadline passed, queue full, bus-off); detail: COB-ID
  kTargetsRefused,    ///< aux: cycles in a row whose torque targets the bus refused
  kBusOff,            ///< the CAN controller is bus-off
  kErrorPassive,      ///< the CAN controller entered error-passive
  kControllerNonFinite,      ///< detail: control::ControlStatus; u or an input not finite
  kControllerSingular,       ///< IOL: det(K G) of (27) below its threshold, u held at zero
  kControllerVelocityFloor,  ///< DFL: |vx| below its floor, the division regularised
  kTrackingErrorExceeded,    ///< detail: |z - p_r| [mm] (against the reference the controller was given); aux: cycles
  kSaturatedTooLong,         ///< detail: control::LimitFlags::bits() of the last cycle; aux: cycles in a row limited
  // ---- the stop
  kStopUnconfirmed,   ///< detail: drives (bit w = wheel w) that did not report the stop within the bound
  kCount
};
inline constexpr int kFaultCodeCount = static_cast<int>(FaultCode::kCount);
static_assert(kFaultCodeCount <= 64, "the latch is a 64-bit mask");

enum class Reaction : std::uint8_t { kWarn = 0, kControlledStop, kQuickStop, kDisableVoltage };

/// The reaction table: one reaction per code (docs/faults.md).
inline constexpr Reaction kReactionTable[] = {
    Reaction::kWarn,            // kNone (never reported)
    Reaction::kQuickStop,       // kConfigInvalid
    Reaction::kQuickStop,       // kBootUpTimeout
    Reaction::kQuickStop,       // kSdoFailed
    Reaction::kQuickStop,       // kObjectMissing
    Reaction::kQuickStop,       // kRatedTorqueZero
    Reaction::kQuickStop,       // kMaxTorqueRange
    Reaction::kQuickStop,       // kValueOutOfRange
    Reaction::kQuickStop,       // kScriptOverflow
    Reaction::kQuickStop,       // kEnableTimeout
    Reaction::kWarn,            // kObjectSkipped
    Reaction::kQuickStop,       // kEmcy
    Reaction::kWarn,            // kShortEmcy
    Reaction::kQuickStop,       // kHeartbeatTimeout
    Reaction::kQuickStop,       // kNodeRebooted
    Reaction::kQuickStop,       // kNodeStateChanged
    Reaction::kQuickStop,       // kDriveLeftOperationEnabled
    Reaction::kWarn,            // kLocalizationNoFix: the pose counts as missing (kFeedbackMissing in a row)
    Reaction::kQuickStop,       // kFeedbackMissing
    Reaction::kQuickStop,       // kSyncStarved
    Reaction::kWarn,            // kSyncLate
    Reaction::kWarn,            // kFrameRefused
    Reaction::kQuickStop,       // kTargetsRefused
    Reaction::kDisableVoltage,  // kBusOff: nothing goes out; the drives' own loss-of-master reaction acts
    Reaction::kWarn,            // kErrorPassive
    Reaction::kQuickStop,       // kControllerNonFinite
    Reaction::kWarn,            // kControllerSingular
    Reaction::kWarn,            // kControllerVelocityFloor
    Reaction::kControlledStop,  // kTrackingErrorExceeded: the bus and the drives work, the master brakes
    Reaction::kControlledStop,  // kSaturatedTooLong
    Reaction::kDisableVoltage,  // kStopUnconfirmed
};
static_assert(sizeof kReactionTable / sizeof kReactionTable[0] == kFaultCodeCount,
              "the reaction table has one entry per fault code");

constexpr Reaction reaction_of(FaultCode code) {
  const int i = static_cast<int>(code);
  return i >= 0 && i < kFaultCodeCount ? kReactionTable[i] : Reaction::kQuickStop;
}
constexpr bool stops(Reaction r) { return r != Reaction::kWarn; }
/// The more severe of two reactions.
constexpr Reaction more_severe(Reaction a, Reaction b) { return static_cast<int>(a) >= static_cast<int>(b) ? a : b; }

/// One reported fault or warning.
struct FaultRecord {
  FaultCode code = FaultCode::kNone;
  Reaction reaction = Reaction::kWarn;
  std::uint8_t node = 0;      ///< CANopen node ID, 0 for the master itself
  std::uint32_t detail = 0;   ///< per code (see FaultCode)
  std::uint32_t aux = 0;      ///< per code (see FaultCode)
  std::uint64_t cycle = 0;    ///< control cycle k when it happened (0 before the run started)
  bool running = false;       ///< the run had started (cycle is meaningful)
  std::uint64_t time_us = 0;  ///< firmware clock
};

/// The object of an SDO fault as FaultRecord::aux holds it.
constexpr std::uint32_t object_aux(std::uint16_t index, std::uint8_t sub) {
  return (static_cast<std::uint32_t>(index) << 8) | sub;
}

}  // namespace skid::app
