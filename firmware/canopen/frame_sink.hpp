// How the CANopen layer emits frames. Every service takes a FrameSink& and calls send() for each frame
// it produces, in order, synchronously; nothing is queued inside the services. Each frame carries a
// transmit deadline: the absolute time on the clock the bus checks it against (the firmware clock) after
// which it is stale and must not go out (a torque target once the next SYNC is due), or
// hal::kNoTxDeadline; a service whose time base is not that clock passes hal::kNoTxDeadline. app::BusFrameSink forwards
// frame and deadline to hal::CanBus::send(); a test records them (FrameBuffer, or a sink of its own).
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/can_bus.hpp"
#include "hal/can_frame.hpp"

namespace skid::canopen {

class FrameSink {
 public:
  /// Offers a frame for transmission before tx_deadline_us (hal::kNoTxDeadline: no deadline). True
  /// when it was queued; false when it was refused (deadline passed, bus-off, queue full, ...): the
  /// frame is then not sent, and the caller decides whether that matters (it counts it).
  virtual bool send(const hal::CanFrame& frame, std::uint64_t tx_deadline_us) = 0;

 protected:
  ~FrameSink() = default;
};

/// Fixed-capacity sink that records frames in order (deadlines are not checked: it has no clock);
/// frames beyond the capacity are refused, counted in dropped() and not stored.
template <std::size_t N>
class FrameBuffer final : public FrameSink {
 public:
  bool send(const hal::CanFrame& frame, std::uint64_t /*tx_deadline_us*/) override {
    if (size_ < N) {
      frames_[size_++] = frame;
      return true;
    }
    ++dropped_;
    return false;
  }
  void clear() {
    size_ = 0;
    dropped_ = 0;
  }
  std::size_t size() const { return size_; }
  std::size_t dropped() const { return dropped_; }
  bool empty() const { return size_ == 0; }
  const hal::CanFrame& operator[](std::size_t i) const { return frames_[i]; }
  const hal::CanFrame* begin() const { return frames_; }
  const hal::CanFrame* end() const { return frames_ + size_; }

 private:
  hal::CanFrame frames_[N] = {};
  std::size_t size_ = 0;
  std::size_t dropped_ = 0;
};

/// Little-endian (CANopen byte order) helpers on a frame's data bytes.
inline std::uint32_t get_le(const std::uint8_t* p, int bytes) {
  std::uint32_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}
inline void put_le(std::uint8_t* p, std::uint32_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

}  // namespace skid::canopen
