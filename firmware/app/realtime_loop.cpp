#include "app/realtime_loop.hpp"

namespace skid::app {

config::ConfigError RealtimeLoopConfig::check() const {
  if (max_frames_per_wakeup == 0) return {"max_frames_per_wakeup", ">= 1"};
  return {};
}

std::uint32_t RealtimeLoopConfig::bin_us(std::uint32_t period_us) const {
  if (histogram_bin_us != 0) return histogram_bin_us;
  const std::uint64_t span = 8ull * period_us;
  const std::uint64_t bin = (span + DurationHistogram::kBins - 1) / DurationHistogram::kBins;
  return bin == 0 ? 1 : static_cast<std::uint32_t>(bin);
}

void RealtimeStats::reset(std::uint32_t bin_us) {
  sync_jitter.reset(bin_us);
  cycle_latency.reset(bin_us);
  overruns = deadline_misses = waits = frames = syncs_with_backlog = budget_exhausted = 0;
}

namespace {

constexpr std::uint64_t kNoDeadline = UINT64_MAX;

class Loop {
 public:
  Loop(ControlNode& node, hal::CanBus& bus, hal::Clock& clock, const RealtimeLoopConfig& config, RealtimeStats& stats,
       const StopSource* stop_source)
      : node_(node), bus_(bus), clock_(clock), config_(config), stats_(stats), stop_source_(stop_source),
        period_us_(node.config().period_us) {}

  RealtimeOutcome run() {
    stats_.reset(config_.bin_us(period_us_));
    node_.start(clock_.now_us());
    while (node_.active()) {
      if (!stop_passed_ && stop_source_ != nullptr && stop_source_->stop_requested()) {
        stop_passed_ = true;
        node_.request_stop(clock_.now_us());
        if (!node_.active()) break;
      }
      node_.on_bus_state(bus_.state(), clock_.now_us());
      if (!node_.active()) break;
      const std::uint64_t due = node_.next_deadline_us();
      const std::uint64_t now = clock_.now_us();
      if (now >= due) {
        // Start-up polls (no SYNC yet) only check timeouts: the frames already received go first (at most
        // the budget), so that a reply that came during a host stall counts before its timeout is checked.
        if (!node_.sync().running()) hand_over_frames(kNoDeadline);
        if (!node_.active()) break;
        on_deadline(due, clock_.now_us());
        continue;
      }
      if (!holding_) {
        ++stats_.waits;
        if (!bus_.wait_receive(due - now)) continue;  // the deadline came (or a spurious wake-up)
      }
      hand_over_frames(due);
    }
    switch (node_.phase()) {
      case NodePhase::kFinished: return RealtimeOutcome::kFinished;
      case NodePhase::kStopped: return RealtimeOutcome::kStopped;
      default: return RealtimeOutcome::kNodeFailed;
    }
  }

 private:
  void on_deadline(std::uint64_t due, std::uint64_t now) {
    const std::uint64_t syncs = node_.counters().syncs_sent;
    node_.on_time(now);
    if (node_.counters().syncs_sent == syncs) return;  // a start-up poll, or the node stopped
    const std::uint64_t late_us = node_.last_sync_us() - due;  // a SYNC is sent at its grid time or after
    stats_.sync_jitter.add(late_us);
    if (late_us > config_.deadline_slack_us) {
      ++stats_.deadline_misses;
      node_.report_sync_late(late_us, clock_.now_us());
    }
    if (holding_) ++stats_.syncs_with_backlog;
  }

  // Up to max_frames_per_wakeup frames, never past the deadline: the clock is read after each receive,
  // and a frame received when the deadline has come is held for after it. A used-up budget with more
  // frames queued also leaves one frame held, so that the next deadline knows a backlog is waiting.
  void hand_over_frames(std::uint64_t due) {
    for (std::uint32_t handed = 0; node_.active(); ++handed) {
      if (!holding_) {
        std::uint64_t receive_us = 0;
        if (!bus_.receive(held_, receive_us)) return;
        holding_ = true;
      }
      if (handed == config_.max_frames_per_wakeup) {
        ++stats_.budget_exhausted;
        return;
      }
      const std::uint64_t now = clock_.now_us();
      if (now >= due) return;
      holding_ = false;
      deliver(held_, now);
    }
  }

  void deliver(const hal::CanFrame& f, std::uint64_t now) {
    const std::uint64_t targets = node_.counters().targets_sent;
    node_.on_frame(f, now);
    ++stats_.frames;
    if (node_.counters().targets_sent == targets) return;
    const std::uint64_t latency_us = node_.last_targets_us() - node_.last_sync_us();
    stats_.cycle_latency.add(latency_us);
    if (latency_us > period_us_) ++stats_.overruns;
  }

  ControlNode& node_;
  hal::CanBus& bus_;
  hal::Clock& clock_;
  const RealtimeLoopConfig& config_;
  RealtimeStats& stats_;
  const StopSource* stop_source_;
  bool stop_passed_ = false;
  const std::uint32_t period_us_;
  hal::CanFrame held_{};
  bool holding_ = false;
};

}  // namespace

RealtimeOutcome run_realtime(ControlNode& node, hal::CanBus& bus, hal::Clock& clock, const RealtimeLoopConfig& config,
                             RealtimeStats* stats, const StopSource* stop_source) {
  if (stats != nullptr) return Loop(node, bus, clock, config, *stats, stop_source).run();
  RealtimeStats local;
  return Loop(node, bus, clock, config, local, stop_source).run();
}

}  // namespace skid::app
