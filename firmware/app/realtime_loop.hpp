// The real-time event loop of the control node (docs/timing.md), beside the lock-step loop
// (lockstep_loop.hpp): the robot's loop, and skid-fw --mode realtime over vcan. Portable: it uses only
// hal::CanBus and hal::Clock, no OS call and no heap, so a board with another bus and clock runs it as is.
//
//   node.start(now)
//   while the node is active:
//     a stop was requested (stop_source) -> node.request_stop() (once);
//     tell the node the bus's error state (node.on_bus_state);
//     due = node.next_deadline_us()            (the next SYNC once SYNC runs; a start-up poll before)
//     now >= due        -> node.on_time(now)  (sends the SYNC; timeouts); before a start-up poll (no SYNC
//                          yet) the frames already received are handed over first, at most
//                          max_frames_per_wakeup, so that a reply that came during a stall counts
//     else              -> bus.wait_receive(due - now), then hand at most max_frames_per_wakeup frames
//                          to node.on_frame(frame, clock.now_us()), reading the clock after each receive:
//                          a frame taken when the deadline has come is held, on_time() runs first, and
//                          the frame is handed over after it. When the budget is used up and more frames
//                          are queued, one is held the same way and the loop goes round (bus state,
//                          deadline) before it goes on.
// The loop therefore never drains the receive queue past a SYNC deadline: however many frames arrive,
// the SYNC goes out at its time (late by at most one receive), and a flood shows as SYNCs sent with a
// backlog waiting and as exhausted budgets, and at the node as late or missing feedback. Frames are
// stamped with the time the node handles them, not the kernel's receive time: lateness is judged on when
// the node could act. After a host stall longer than T, the SYNC goes first and the frames that came
// during the stall count for it (the previous cycle's feedback is missing); a stall longer than a
// heartbeat timeout ends the run, since the timeout is checked before the heartbeats are handed over.
//
// Statistics (RealtimeStats) are kept without allocation: the SYNC jitter (send time minus its grid
// time), the cycle latency (SYNC sent -> targets sent) as fixed-bin histograms, overruns (latency > T),
// deadline misses (a SYNC later than deadline_slack_us, reported to the node: a warning of its supervisor).
// Late and missing feedback are the node's counters (ControlNode::counters()), refused transmissions too
// (NodeCounters::tx_refused); SYNC periods the loop was too late for count as cycles without feedback there.
#pragma once

#include <cstdint>

#include "app/control_node.hpp"
#include "app/duration_histogram.hpp"
#include "app/stop_source.hpp"
#include "config/config_error.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"

namespace skid::app {

struct RealtimeLoopConfig {
  /// A SYNC sent later than this after its grid time counts as a deadline miss.
  std::uint32_t deadline_slack_us = 200;
  /// Frames handed to the node per wake-up before the loop looks at its deadline and the bus state again.
  std::uint32_t max_frames_per_wakeup = 16;
  /// Bin width of the jitter and latency histograms; 0: ceil(8 T / DurationHistogram::kBins), so that
  /// they span 8 periods.
  std::uint32_t histogram_bin_us = 0;

  config::ConfigError check() const;
  /// The bin width used for control period T.
  std::uint32_t bin_us(std::uint32_t period_us) const;
};

struct RealtimeStats {
  DurationHistogram sync_jitter;     ///< SYNC sent minus its grid time [us]
  DurationHistogram cycle_latency;   ///< targets sent minus their SYNC sent [us], one per control cycle
  std::uint64_t overruns = 0;        ///< cycles whose latency exceeded T
  std::uint64_t deadline_misses = 0; ///< SYNCs sent more than deadline_slack_us after their grid time
  std::uint64_t waits = 0;           ///< bus.wait_receive() calls
  std::uint64_t frames = 0;          ///< frames handed to the node
  /// SYNCs sent while a received frame waited to be handed over (a burst or a flood held back by the
  /// deadline).
  std::uint64_t syncs_with_backlog = 0;
  /// Wake-ups that handed over max_frames_per_wakeup frames with more frames queued.
  std::uint64_t budget_exhausted = 0;

  void reset(std::uint32_t bin_us);
};

enum class RealtimeOutcome : std::uint8_t {
  kFinished = 0,  ///< the node finished the run
  kNodeFailed,    ///< the node failed (node.supervisor().first_fault())
  kStopped,       ///< stopped on request, the stop completed without a fault
};

/// Runs the node from start() to the end of the run (or its failure) on the clock. stats may be null; it
/// is reset at the start. The config must pass check(). stop_source (may be null) is polled every
/// iteration (a wait that a signal interrupts returns early).
RealtimeOutcome run_realtime(ControlNode& node, hal::CanBus& bus, hal::Clock& clock, const RealtimeLoopConfig& config,
                             RealtimeStats* stats = nullptr, const StopSource* stop_source = nullptr);

}  // namespace skid::app
