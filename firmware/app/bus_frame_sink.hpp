// A FrameSink that puts every frame on a CAN bus with its transmit deadline: how the control node and the
// emulated robot send, on SocketCAN and on the in-memory bus alike.
#pragma once

#include <cstdint>

#include "canopen/frame_sink.hpp"
#include "hal/can_bus.hpp"

namespace skid::app {

/// Forwards frames and their deadlines to hal::CanBus::send(); counts what the bus refused.
class BusFrameSink final : public canopen::FrameSink {
 public:
  explicit BusFrameSink(hal::CanBus& bus) : bus_(bus) {}

  bool send(const hal::CanFrame& frame, std::uint64_t tx_deadline_us) override {
    ++offered_;
    const hal::CanSendResult r = bus_.send(frame, tx_deadline_us);
    if (r == hal::CanSendResult::kQueued) return true;
    ++refused_;
    if (r == hal::CanSendResult::kDeadlinePassed) ++timed_out_;
    return false;
  }

  std::uint64_t offered() const { return offered_; }      ///< frames passed to send()
  std::uint64_t refused() const { return refused_; }      ///< not queued, for any reason
  std::uint64_t timed_out() const { return timed_out_; }  ///< of refused(): the deadline had passed

 private:
  hal::CanBus& bus_;
  std::uint64_t offered_ = 0;
  std::uint64_t refused_ = 0;
  std::uint64_t timed_out_ = 0;
};

}  // namespace skid::app
