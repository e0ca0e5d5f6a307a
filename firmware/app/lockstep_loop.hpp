// The lock-step event loop of the control node (docs/timing.md), one implementation for every host run:
// skid-fw over SocketCAN (the other side is skid-plant in another process) and skid-sim --mode firmware
// (an in-memory bus whose wait_receive() runs the emulated robot in the same thread).
//
//   while the node is active:
//     a stop was requested (stop_source) -> node.request_stop() (once);
//     tell the node the bus's error state (node.on_bus_state);
//     deliver every received frame (stamped with the simulated time); the robot side's period-complete
//       frame (app/lockstep_period.hpp) goes to node.end_of_period() instead: the period ends as on the robot;
//     awaiting a response -> bus.wait_receive(watchdog_us of WALL time); nothing -> error "peer silent";
//     else               -> clock.sleep_until_us(next deadline) (the lock-step clock jumps there), on_time().
// Simulated time therefore advances only when the node waits for nothing, so the wall-clock speed of
// either side cannot change a result.
#pragma once

#include <cstdint>

#include "app/bus_frame_sink.hpp"
#include "app/control_node.hpp"
#include "app/lockstep_period.hpp"
#include "app/stop_source.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"

namespace skid::app {

enum class LockstepOutcome : std::uint8_t {
  kFinished = 0,  ///< the node finished the run
  kNodeFailed,    ///< the node failed (node.supervisor().first_fault())
  kPeerSilent,    ///< awaiting a response, nothing arrived within the watchdog
  kStopped,       ///< stopped on request (request_stop), the stop completed without a fault
};

struct LockstepStats {
  std::uint64_t frames_received = 0;
  std::uint64_t waits = 0;  ///< wait_receive() calls
};

/// The outcome of a node that is no longer active.
inline LockstepOutcome outcome_of(const ControlNode& node) {
  switch (node.phase()) {
    case NodePhase::kFinished: return LockstepOutcome::kFinished;
    case NodePhase::kStopped: return LockstepOutcome::kStopped;
    default: return LockstepOutcome::kNodeFailed;
  }
}

/// Runs the node from start() to the end of the run on a simulated clock. The clock's sleep_until_us()
/// must return at once having set the time (hal::LockstepClock). stop_source (may be null) is polled every
/// iteration; a wait on the bus that a signal interrupts returns early, so a request is seen at once.
inline LockstepOutcome run_lockstep(ControlNode& node, hal::CanBus& bus, hal::Clock& clock, std::uint64_t watchdog_us,
                                    LockstepStats* stats = nullptr, const StopSource* stop_source = nullptr) {
  LockstepStats local;
  LockstepStats& st = stats != nullptr ? *stats : local;
  bool stop_passed = false;
  node.start(clock.now_us());
  while (node.active()) {
    if (!stop_passed && stop_source != nullptr && stop_source->stop_requested()) {
      stop_passed = true;
      node.request_stop(clock.now_us());
      if (!node.active()) break;
    }
    node.on_bus_state(bus.state(), clock.now_us());
    if (!node.active()) break;
    hal::CanFrame f;
    std::uint64_t ts = 0;
    bool any = false;
    while (node.active() && bus.receive(f, ts)) {
      ++st.frames_received;
      any = true;
      std::uint8_t counter = 0;
      if (decode_period_complete(f, counter)) {
        node.end_of_period(counter);
        continue;
      }
      node.on_frame(f, clock.now_us());
    }
    if (!node.active()) break;
    if (node.awaiting()) {
      if (any) continue;
      ++st.waits;
      if (!bus.wait_receive(watchdog_us)) {
        if (!stop_passed && stop_source != nullptr && stop_source->stop_requested()) continue;  // interrupted
        return LockstepOutcome::kPeerSilent;
      }
      continue;
    }
    clock.sleep_until_us(node.next_deadline_us());
    node.on_time(clock.now_us());
  }
  return outcome_of(node);
}

}  // namespace skid::app
