// CiA 301 heartbeat producer (object 0x1017, producer heartbeat time in ms; 0 = off). Device side of
// the emulated nodes; the master may use it too.
#pragma once

#include <cstdint>

#include "canopen/301/nmt.hpp"
#include "canopen/frame_sink.hpp"

namespace skid::canopen {

class HeartbeatProducer {
 public:
  /// period_ms as in 0x1017; 0 disables. The first heartbeat is due one period after start().
  void configure(std::uint8_t node, std::uint16_t period_ms) {
    node_ = node;
    period_us_ = static_cast<std::uint64_t>(period_ms) * 1000u;
  }
  void start(std::uint64_t now_us) { next_us_ = now_us + period_us_; }

  /// Sends the heartbeat (with the current NMT state) when due; returns the number of frames offered
  /// (0 or 1). Missed periods are not made up: the next one is due a whole period later. No transmit
  /// deadline: now_us is the producer's own time base, which need not be the bus's clock (the emulated
  /// nodes count SYNCs), so a deadline computed from it could pass on the bus at once.
  int process(std::uint64_t now_us, NmtState state, FrameSink& sink) {
    if (period_us_ == 0 || now_us < next_us_) return 0;
    sink.send(encode_heartbeat(node_, state), hal::kNoTxDeadline);
    while (next_us_ <= now_us) next_us_ += period_us_;
    return 1;
  }

  std::uint64_t next_due_us() const { return next_us_; }

 private:
  std::uint8_t node_ = 0;
  std::uint64_t period_us_ = 0;
  std::uint64_t next_us_ = 0;
};

}  // namespace skid::canopen
