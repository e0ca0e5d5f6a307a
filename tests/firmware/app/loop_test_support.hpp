// Deterministic stand-ins for the real-time loop's bus and clock, and a scripted robot behind the bus.
//
// FakeClock: simulated time that only the ScriptedBus moves (no wall clock anywhere).
// ScriptedBus (hal::CanBus):
//   - frames are scripted with an arrival time and a handling cost: receive() takes the oldest frame
//     that has arrived and advances the clock by its cost (the time the firmware spends on it);
//   - wait_receive(timeout): true at once if a frame has arrived; else the clock moves to the next
//     arrival within the timeout (true), or to now + timeout + the peer's oversleep (false): the
//     oversleep is how a test makes the loop wake up late;
//   - send(): refused with kDeadlinePassed when now > deadline and kBusOff in bus-off, else queued;
//     every call is recorded (frame, time, deadline, result) and a queued frame is shown to the peer;
//   - state(): scripted changes at given times.
// ScriptedRobot (the peer): four drives (nodes 1..4) and the localization node (16) as the control
// node expects them: boot-ups 100 us after NMT reset, every SDO request answered 50 us later (0x6076 =
// 30 N m), and on each SYNC the six feedback frames at +first_us, +first_us + step_us, ...: the drives'
// statusword is 0x0037 (operation enabled) until a controlword without the quick stop bit (quick stop
// 0x0002, disable voltage 0x0000) reaches the drive, then 0x0040 (switch on disabled: the stop has
// completed, CiA 402 quick stop option 2, reported at the next SYNC); per test: one SYNC's feedback delayed, silence from a SYNC on, extra frames after a
// SYNC (one slow frame, or a flood).
// Memory is reserved up front, so that a run allocates nothing (the allocation test uses them too).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "canopen/301/nmt.hpp"
#include "canopen/robot_bus_layout.hpp"
#include "control/tracking_controller.hpp"
#include "hal/can_bus.hpp"
#include "hal/clock.hpp"

namespace skid::test {

class FakeClock final : public hal::Clock {
 public:
  explicit FakeClock(std::uint64_t start_us = 1000) : now_(start_us) {}
  std::uint64_t now_us() const override { return now_; }
  void sleep_until_us(std::uint64_t t_us) override { advance_to(t_us); }
  void advance_to(std::uint64_t t_us) {
    if (t_us > now_) now_ = t_us;
  }

 private:
  std::uint64_t now_;
};

class ScriptedBus;

class BusPeer {
 public:
  /// A frame the firmware put on the bus (queued) at t_us.
  virtual void on_sent(const hal::CanFrame& frame, std::uint64_t t_us, ScriptedBus& bus) = 0;
  /// How far past its timeout a wait without a frame wakes up, when `syncs` SYNCs have been sent.
  virtual std::uint64_t oversleep_us(std::uint64_t /*syncs*/) { return 0; }

 protected:
  ~BusPeer() = default;
};

struct SentFrame {
  hal::CanFrame frame;
  std::uint64_t t_us = 0;
  std::uint64_t deadline_us = 0;
  hal::CanSendResult result = hal::CanSendResult::kQueued;
};

class ScriptedBus final : public hal::CanBus {
 public:
  explicit ScriptedBus(FakeClock& clock, std::size_t capacity = 1u << 14) : clock_(clock) {
    pending_.reserve(capacity);
    sent_.reserve(capacity);
    states_.reserve(16);
  }
  void set_peer(BusPeer* peer) { peer_ = peer; }

  /// The frame arrives at t_us (after frames scheduled earlier for the same time); receiving it costs cost_us.
  void arrive(std::uint64_t t_us, const hal::CanFrame& frame, std::uint64_t cost_us = 0) {
    const Pending p{t_us, cost_us, frame};
    const auto at = std::upper_bound(pending_.begin() + static_cast<std::ptrdiff_t>(head_), pending_.end(), p,
                                     [](const Pending& a, const Pending& b) { return a.t_us < b.t_us; });
    pending_.insert(at, p);
  }
  /// From t_us on, state() is s (changes are given in time order).
  void set_state_at(std::uint64_t t_us, hal::CanBusState s) { states_.push_back({t_us, s}); }

  hal::CanSendResult send(const hal::CanFrame& frame, std::uint64_t tx_deadline_us) override {
    const std::uint64_t now = clock_.now_us();
    hal::CanSendResult r = hal::CanSendResult::kQueued;
    if (now > tx_deadline_us) {
      r = hal::CanSendResult::kDeadlinePassed;
      ++stats_.tx_timed_out;
    } else if (state() == hal::CanBusState::kBusOff) {
      r = hal::CanSendResult::kBusOff;
      ++stats_.tx_rejected;
    } else {
      ++stats_.tx_frames;
    }
    sent_.push_back({frame, now, tx_deadline_us, r});
    if (r == hal::CanSendResult::kQueued && peer_ != nullptr) peer_->on_sent(frame, now, *this);
    if (r == hal::CanSendResult::kQueued && frame.identifier() == canopen::function_code::kSync) ++syncs_;
    return r;
  }

  bool receive(hal::CanFrame& frame, std::uint64_t& timestamp_us) override {
    if (!arrived()) return false;
    const Pending& p = pending_[head_++];
    frame = p.frame;
    timestamp_us = p.t_us;
    clock_.advance_to(clock_.now_us() + p.cost_us);
    ++stats_.rx_frames;
    return true;
  }

  bool wait_receive(std::uint64_t timeout_us) override {
    if (arrived()) return true;
    const std::uint64_t wake = clock_.now_us() + timeout_us;
    if (head_ < pending_.size() && pending_[head_].t_us <= wake) {
      clock_.advance_to(pending_[head_].t_us);
      return true;
    }
    clock_.advance_to(wake + (peer_ != nullptr ? peer_->oversleep_us(syncs_) : 0));
    return arrived();
  }

  hal::CanBusState state() const override {
    hal::CanBusState s = hal::CanBusState::kErrorActive;
    for (const StateChange& c : states_)
      if (c.t_us <= clock_.now_us()) s = c.state;
    return s;
  }
  const hal::CanStatistics& statistics() const override { return stats_; }

  const std::vector<SentFrame>& sent() const { return sent_; }
  std::size_t received() const { return head_; }
  std::size_t pending() const { return pending_.size() - head_; }
  std::uint64_t syncs() const { return syncs_; }

 private:
  struct Pending {
    std::uint64_t t_us;
    std::uint64_t cost_us;
    hal::CanFrame frame;
  };
  struct StateChange {
    std::uint64_t t_us;
    hal::CanBusState state;
  };
  bool arrived() const { return head_ < pending_.size() && pending_[head_].t_us <= clock_.now_us(); }

  FakeClock& clock_;
  BusPeer* peer_ = nullptr;
  std::vector<Pending> pending_;
  std::size_t head_ = 0;
  std::vector<SentFrame> sent_;
  std::vector<StateChange> states_;
  hal::CanStatistics stats_{};
  std::uint64_t syncs_ = 0;
};

class ScriptedRobot : public BusPeer {
 public:
  canopen::RobotBusLayout layout;
  std::uint64_t first_us = 100;  ///< first feedback frame after the SYNC
  std::uint64_t step_us = 20;    ///< between the six feedback frames
  std::uint64_t delayed_sync = 0;        ///< SYNC number (1-based) whose feedback comes delay_us later
  std::uint64_t delay_us = 0;
  std::uint64_t silent_from_sync = UINT64_MAX;  ///< no feedback from this SYNC on
  /// Extra frames after SYNC number `after_sync`: `count` frames from +offset_us, every interval_us,
  /// each costing cost_us to receive.
  struct Extra {
    std::uint64_t after_sync = 0;
    std::uint64_t offset_us = 0;
    std::uint64_t interval_us = 0;
    std::uint32_t count = 0;
    std::uint64_t cost_us = 0;
    hal::CanFrame frame = hal::CanFrame::standard(0x123, 8);
  } extra;

  std::vector<std::uint64_t> sync_us;  ///< when each SYNC was put on the bus
  bool stopped[canopen::kWheelCount] = {false, false, false, false};  ///< the drive took a stop command

  ScriptedRobot() { sync_us.reserve(1u << 12); }

  void on_sent(const hal::CanFrame& f, std::uint64_t t, ScriptedBus& bus) override {
    const std::uint32_t id = f.identifier();
    if (id == canopen::function_code::kNmt && f.data[0] == 0x82) {  // reset communication: boot-ups
      for (int w = 0; w < canopen::kWheelCount; ++w) bus.arrive(t + 100, canopen::encode_boot_up(layout.drive_node[w]));
      bus.arrive(t + 100, canopen::encode_boot_up(layout.localization_node));
    } else if (id > canopen::function_code::kSdoClientToServer && id < canopen::function_code::kHeartbeat) {
      bus.arrive(t + 50, sdo_reply(f));
    } else if (const int w = controlword_wheel(f); w >= 0) {
      if ((f.data[0] & 0x04) == 0) stopped[w] = true;  // quick stop bit 2 clear: quick stop or disable voltage
    } else if (id == layout.sync_cob_id) {
      sync_us.push_back(t);
      const std::uint64_t n = sync_us.size();
      if (n == extra.after_sync)
        for (std::uint32_t i = 0; i < extra.count; ++i)
          bus.arrive(t + extra.offset_us + i * extra.interval_us, extra.frame, extra.cost_us);
      if (n >= silent_from_sync) return;
      const std::uint64_t t0 = t + first_us + (n == delayed_sync ? delay_us : 0);
      const double rated[canopen::kWheelCount] = {30, 30, 30, 30};
      for (int wheel = 0; wheel < canopen::kWheelCount; ++wheel)
        bus.arrive(t0 + static_cast<std::uint64_t>(wheel) * step_us,
                   canopen::encode_drive_feedback(
                       layout, wheel, {stopped[wheel] ? std::uint16_t{0x0040} : std::uint16_t{0x0037}, 0.0, 0.0},
                       rated[wheel], nullptr));
      const canopen::LocalizationState s{};
      bus.arrive(t0 + 4 * step_us, canopen::encode_localization_pose(layout, s, nullptr));
      bus.arrive(t0 + 5 * step_us, canopen::encode_localization_twist(layout, s, nullptr));
    }
  }

  std::uint64_t sync_time(std::uint64_t n) const { return sync_us.at(n - 1); }  ///< SYNC n, 1-based

 private:
  int controlword_wheel(const hal::CanFrame& f) const {
    for (int w = 0; w < canopen::kWheelCount; ++w)
      if (f.identifier() == canopen::function_code::kRpdo1 + layout.drive_node[w] && f.dlc == 2) return w;
    return -1;
  }
  static hal::CanFrame sdo_reply(const hal::CanFrame& req) {
    hal::CanFrame r = hal::CanFrame::standard(
        canopen::function_code::kSdoServerToClient + canopen::node_of(req.identifier()), 8);
    const bool upload = req.data[0] == 0x40;
    r.data[0] = upload ? 0x43 : 0x60;
    r.data[1] = req.data[1];
    r.data[2] = req.data[2];
    r.data[3] = req.data[3];
    if (upload) canopen::put_le(&r.data[4], 30000, 4);  // 0x6076 = 30 N m, the only read
    return r;
  }
};

/// A controller with a fixed output and no state.
class FixedController final : public control::TrackingController<double> {
 public:
  Eigen::Vector2d u{0, 0};
  control::ControllerKind kind() const override { return control::ControllerKind::kIol; }
  int state_dim() const override { return 0; }
  control::ControlOutput<double> evaluate(const trajectory::ReferenceSample<double>&, const model::StateVector<double>&,
                                          const State&, State* xc_dot) const override {
    if (xc_dot != nullptr) xc_dot->setZero();
    control::ControlOutput<double> out;
    out.u = u;
    return out;
  }
};

}  // namespace skid::test
