#include "emu/fault_injector.hpp"

#include "app/lockstep_period.hpp"
#include "canopen/301/cob_id.hpp"
#include "canopen/301/sync.hpp"

namespace skid::emu {

FaultInjector::FaultInjector(const sim::FaultSchedule& schedule, std::uint32_t period_us, std::uint32_t sync_cob_id,
                             canopen::FrameSink& out)
    : s_(schedule),
      period_s_(static_cast<double>(period_us) * 1e-6),
      sync_cob_id_(sync_cob_id),
      out_(out),
      rng_(schedule.seed) {}

bool FaultInjector::draw(double probability) {
  if (probability >= 1.0) return true;
  if (probability <= 0.0) return false;
  // 32 bits of the generator as a uniform number in [0, 1): the same on every platform.
  return static_cast<double>(rng_()) * (1.0 / 4294967296.0) < probability;
}

namespace {

bool in(double t, double t0, double t1) { return t >= t0 && t <= t1; }

/// Frames a node sends itself (EMCY, TPDOs, SDO answers, heartbeat: COB-ID 0x081..0x7FF with its node ID).
bool sent_by(std::uint32_t id, double node) {
  return id > 0x080u && canopen::node_of(id) == static_cast<std::uint32_t>(node);
}

}  // namespace

bool FaultInjector::withhold(const hal::CanFrame& frame, std::uint32_t id, double t) {
  for (int i = 0; i < s_.silence_count; ++i) {
    const sim::NodeWindow& w = s_.silence[static_cast<std::size_t>(i)];
    if (in(t, w.t0_s, w.t1_s) && sent_by(id, w.node)) {
      ++counts_.silenced;
      return true;
    }
  }
  for (int i = 0; i < s_.drop_count; ++i) {
    const sim::FrameWindow& w = s_.drop[static_cast<std::size_t>(i)];
    if (in(t, w.t0_s, w.t1_s) && id == static_cast<std::uint32_t>(w.cob_id) && draw(w.value)) {
      ++counts_.dropped;
      return true;
    }
  }
  for (int i = 0; i < s_.delay_count; ++i) {
    const sim::FrameWindow& w = s_.delay[static_cast<std::size_t>(i)];
    if (!in(t, w.t0_s, w.t1_s) || id != static_cast<std::uint32_t>(w.cob_id)) continue;
    if (delayed_count_ < kMaxDelayedFrames) {
      delayed_[delayed_count_++] = {frame, k_ + static_cast<std::uint64_t>(w.value)};
      ++counts_.delayed;
    } else {
      ++counts_.delay_overflow;
    }
    return true;
  }
  return false;
}

bool FaultInjector::emit(const hal::CanFrame& frame, std::uint64_t tx_deadline_us, bool twice) {
  const bool ok = out_.send(frame, tx_deadline_us);
  if (twice) {
    ++counts_.duplicated;
    out_.send(frame, tx_deadline_us);
  }
  if (holding_) {
    holding_ = false;
    out_.send(held_, hal::kNoTxDeadline);
  }
  return ok;
}

bool FaultInjector::send(const hal::CanFrame& frame, std::uint64_t tx_deadline_us) {
  if (!started_ || !s_.frame_faults()) return out_.send(frame, tx_deadline_us);
  const std::uint32_t id = frame.identifier();
  const double t = t_s();
  for (int i = 0; i < s_.heartbeat_kill_count; ++i) {
    const sim::NodeAt& h = s_.heartbeat_kill[static_cast<std::size_t>(i)];
    if (t >= h.t_s && id == canopen::cob_id(canopen::function_code::kHeartbeat, static_cast<std::uint8_t>(h.node))) {
      ++counts_.heartbeats_dropped;
      return true;  // the node is silent: nothing goes on the bus
    }
  }
  if (withhold(frame, id, t)) {
    withheld_ = true;
    return true;
  }
  hal::CanFrame f = frame;
  bool twice = false;
  for (int i = 0; i < s_.corrupt_count; ++i) {
    const sim::FrameWindow& w = s_.corrupt[static_cast<std::size_t>(i)];
    if (in(t, w.t0_s, w.t1_s) && id == static_cast<std::uint32_t>(w.cob_id) && f.dlc > 0 && draw(w.value)) {
      f.data[0] = static_cast<std::uint8_t>(~f.data[0]);
      ++counts_.corrupted;
    }
  }
  for (int i = 0; i < s_.duplicate_count; ++i) {
    const sim::FrameWindow& w = s_.duplicate[static_cast<std::size_t>(i)];
    if (in(t, w.t0_s, w.t1_s) && id == static_cast<std::uint32_t>(w.cob_id) && draw(w.value)) twice = true;
  }
  if (!holding_) {
    for (int i = 0; i < s_.reorder_count; ++i) {
      const sim::FrameWindow& w = s_.reorder[static_cast<std::size_t>(i)];
      if (in(t, w.t0_s, w.t1_s) && id == static_cast<std::uint32_t>(w.cob_id) && draw(w.value)) {
        held_ = f;
        holding_ = true;
        ++counts_.reordered;
        if (twice) {
          ++counts_.duplicated;
          out_.send(f, tx_deadline_us);
        }
        return true;  // queued: it follows the next frame (at the latest the end of the SYNC's answer)
      }
    }
  }
  return emit(f, tx_deadline_us, twice);
}

void FaultInjector::before_frame(const hal::CanFrame& frame, RobotEmulator& robot) {
  canopen::SyncMessage sync;
  if (!started_ || !canopen::decode_sync(frame, sync_cob_id_, sync)) return;
  k_ = robot.syncs() + 1 - sync0_;  // the cycle this SYNC begins
  const double t = t_s();
  withheld_ = false;
  // The delayed frames due go out first, in the order they were held back.
  int kept = 0;
  for (int i = 0; i < delayed_count_; ++i) {
    if (delayed_[i].due_k <= k_) {
      out_.send(delayed_[i].frame, hal::kNoTxDeadline);
    } else {
      delayed_[kept++] = delayed_[i];
    }
  }
  delayed_count_ = kept;
  for (int i = 0; i < s_.drive_fault_count; ++i) {
    const sim::FaultAt& d = s_.drive_fault[static_cast<std::size_t>(i)];
    if (fired_[i] || t < d.t_s) continue;
    fired_[i] = true;
    ++counts_.drive_faults;
    robot.drive(static_cast<int>(d.wheel) - 1).raise_fault(static_cast<std::uint16_t>(d.error_code), *this);
  }
  double dx = 0, dy = 0;
  for (int i = 0; i < s_.localization_jump_count; ++i) {
    const sim::JumpAt& j = s_.localization_jump[static_cast<std::size_t>(i)];
    if (t >= j.t_s) {
      dx += j.dx_m;
      dy += j.dy_m;
    }
  }
  if (dx != 0 || dy != 0) ++counts_.localization_jumps;
  bool frozen = false;
  for (int i = 0; i < s_.localization_freeze_count; ++i) {
    const sim::Window& w = s_.localization_freeze[static_cast<std::size_t>(i)];
    frozen = frozen || (t > w.t0_s && t <= w.t1_s);
  }
  if (frozen) ++counts_.localization_frozen_cycles;
  bool no_fix = false;
  for (int i = 0; i < s_.localization_nan_count; ++i) {
    const sim::Window& w = s_.localization_nan[static_cast<std::size_t>(i)];
    no_fix = no_fix || in(t, w.t0_s, w.t1_s);
  }
  if (no_fix) {
    ++counts_.localization_no_fix_cycles;
    withheld_ = true;
  }
  robot.set_localization_fault(dx, dy, frozen, no_fix);
}

void FaultInjector::after_frame(const hal::CanFrame& frame, RobotEmulator& robot) {
  canopen::SyncMessage sync;
  if (!canopen::decode_sync(frame, sync_cob_id_, sync)) return;
  if (!started_ && robot.started()) {
    started_ = true;
    sync0_ = robot.syncs();
    k_ = 0;
  }
  if (!started_) return;
  if (holding_) {  // a reordered frame that was the answer's last
    holding_ = false;
    out_.send(held_, hal::kNoTxDeadline);
  }
  const double t = t_s();
  for (int i = 0; i < s_.flood_count; ++i) {
    const sim::FrameWindow& w = s_.flood[static_cast<std::size_t>(i)];
    if (t < w.t0_s || t > w.t1_s) continue;
    hal::CanFrame f = hal::CanFrame::standard(static_cast<std::uint32_t>(w.cob_id), 8);
    for (int b = 0; b < 8; ++b) f.data[b] = 0xFF;
    for (int n = 0; n < static_cast<int>(w.value); ++n) {
      out_.send(f, hal::kNoTxDeadline);
      ++counts_.flood_frames;
    }
  }
  if (withheld_) {
    withheld_ = false;
    ++counts_.periods_completed;
    out_.send(app::encode_period_complete(sync.has_counter ? sync.counter : 0), hal::kNoTxDeadline);
  }
}

}  // namespace skid::emu
