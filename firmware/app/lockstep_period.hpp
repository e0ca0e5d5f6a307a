// The lock-step "period complete" frame (docs/timing.md, docs/faults.md): the emulated robot's statement that it
// has sent everything it will send in answer to a SYNC. On the robot's bus a period ends because time passes; in
// lock-step, time passes only when the master awaits nothing, so a frame the master awaits that never comes (a
// dropped, delayed or silenced frame, a pose without a fix) would stop simulated time. The robot side sends this
// frame after its answer to a SYNC in which it withheld or invalidated a frame; the lock-step loop hands it to
// ControlNode::end_of_period(), and the period then ends as it would on the robot: the master moves on to the
// next SYNC and counts the cycle as missing. Runs without such faults never carry it, so their bytes are those of
// the runs before it existed.
//
// Frame: COB-ID 0x6E0 (in CiA 301's range reserved for no device, 0x6E0..0x6FF, so no conforming node sends
// it), DLC 1: the counter of the SYNC it closes (0 for a SYNC without counter). A frame for an earlier SYNC
// (over SocketCAN it may follow the master's next SYNC) is ignored by the counter.
#pragma once

#include <cstdint>

#include "hal/can_frame.hpp"

namespace skid::app {

inline constexpr std::uint32_t kPeriodCompleteCobId = 0x6E0;

inline hal::CanFrame encode_period_complete(std::uint8_t sync_counter) {
  hal::CanFrame f = hal::CanFrame::standard(kPeriodCompleteCobId, 1);
  f.data[0] = sync_counter;
  return f;
}

/// False unless the frame is a period-complete frame (standard, data, DLC 1).
inline bool decode_period_complete(const hal::CanFrame& f, std::uint8_t& sync_counter) {
  if (f.is_extended() || f.is_remote() || f.identifier() != kPeriodCompleteCobId || f.dlc != 1) return false;
  sync_counter = f.data[0];
  return true;
}

}  // namespace skid::app
