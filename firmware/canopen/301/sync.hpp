// CiA 301 SYNC: producer (objects 0x1005 COB-ID, 0x1006 communication cycle period, 0x1019
// synchronous counter overflow value) and the frame codec. With an overflow value of 2..240 the SYNC
// carries one byte, a counter that runs 1, 2, ..., overflow, 1, ...; with 0 it is empty.
#pragma once

#include <cstdint>

#include "canopen/301/cob_id.hpp"
#include "canopen/frame_sink.hpp"
#include "config/config_error.hpp"
#include "hal/can_frame.hpp"

namespace skid::canopen {

struct SyncMessage {
  bool has_counter = false;
  std::uint8_t counter = 0;  ///< 1..overflow when has_counter
};

/// DLC 1 with the counter when counter != 0, else DLC 0.
hal::CanFrame encode_sync(std::uint32_t cob_id, std::uint8_t counter);
/// False unless the identifier is cob_id and DLC is 0 or 1 (counter 0 on the wire is rejected).
bool decode_sync(const hal::CanFrame& frame, std::uint32_t cob_id, SyncMessage& out);

/// The synchronous counter overflow value 0x1019 (CiA 301): 0 (SYNC without counter) or 2..240.
constexpr bool is_valid_sync_counter_overflow(std::uint32_t v) { return v == 0 || (v >= 2 && v <= 240); }
inline constexpr const char* kSyncCounterOverflowAllowed = "0 or 2..240";

struct SyncConfig {
  std::uint32_t cob_id = function_code::kSync;  ///< 0x1005 (11-bit)
  std::uint32_t period_us = 2000;               ///< 0x1006
  std::uint8_t counter_overflow = 0;            ///< 0x1019: 0 (no counter) or 2..240

  config::ConfigError check() const;
};

class SyncProducer {
 public:
  void configure(const SyncConfig& config) { config_ = config; }
  const SyncConfig& config() const { return config_; }

  /// Arms the producer: the first SYNC is due one period after now_us; the counter restarts at 1.
  void start(std::uint64_t now_us);
  void stop() { running_ = false; }
  bool running() const { return running_; }

  /// Sends the SYNC when due (now_us >= next_due_us()); at most one frame per call. Periods that
  /// were missed completely are skipped and counted in missed(); the schedule stays on the grid
  /// start + k * period. The SYNC's transmit deadline is the next grid time after now_us (it must not
  /// collide with the next SYNC). Returns the number of frames offered to the sink (0 or 1); the counter
  /// advances whether or not the sink queued it.
  int process(std::uint64_t now_us, FrameSink& sink);

  /// Sends one SYNC now, regardless of the schedule (a master that drives its cycle itself).
  /// Returns whether the sink queued it.
  bool send_now(FrameSink& sink, std::uint64_t tx_deadline_us);

  std::uint64_t next_due_us() const { return next_us_; }
  std::uint8_t last_counter() const { return counter_; }  ///< counter of the last SYNC sent (0 before)
  std::uint64_t sent() const { return sent_; }
  std::uint64_t missed() const { return missed_; }

 private:
  SyncConfig config_;
  bool running_ = false;
  std::uint64_t next_us_ = 0;
  std::uint8_t counter_ = 0;
  std::uint64_t sent_ = 0;
  std::uint64_t missed_ = 0;
};

}  // namespace skid::canopen
