// CiA 301 emergency object: COB-ID 0x080 + node, DLC 8: emergency error code (UNSIGNED16, byte 0-1),
// error register 0x1001 (byte 2), manufacturer-specific error field (bytes 3-7). Error code 0x0000
// is "error reset / no error". The consumer keeps the last message of each watched node; a frame on an
// EMCY COB-ID shorter than 8 bytes is a malformed EMCY, not noise: the consumer takes the fields it carries
// (the error code needs 2 bytes) and counts it as short.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hal/can_frame.hpp"

namespace skid::canopen {

struct EmcyMessage {
  std::uint8_t node = 0;
  std::uint16_t error_code = 0;
  std::uint8_t error_register = 0;
  std::uint8_t manufacturer[5] = {0, 0, 0, 0, 0};
};

hal::CanFrame encode_emcy(const EmcyMessage& msg);
/// False unless id 0x081..0x0FF, DLC 8.
bool decode_emcy(const hal::CanFrame& frame, EmcyMessage& out);
/// Any data frame on 0x081..0x0FF, DLC 0..8: the fields the frame carries, the others 0 (error code only with
/// at least 2 bytes, the error register with 3). False for another identifier or a remote frame.
bool decode_emcy_any(const hal::CanFrame& frame, EmcyMessage& out);

struct EmcyRecord {
  EmcyMessage last;
  std::uint64_t time_us = 0;
  std::uint32_t count = 0;  ///< messages received since reset (short ones included)
  std::uint32_t short_count = 0;  ///< of count: frames shorter than 8 bytes
  std::uint8_t last_dlc = 8;      ///< length of the last message

  bool error_active() const { return count > 0 && last.error_code != 0; }
};

/// Capacity-erased base; use EmcyConsumer<N>.
class EmcyConsumerBase {
 public:
  bool add_node(std::uint8_t node);
  void reset();
  /// True when the frame is an EMCY of a watched node, of any length (then stored; see EmcyRecord).
  bool on_frame(const hal::CanFrame& frame, std::uint64_t now_us);
  const EmcyRecord* record(std::uint8_t node) const;

 protected:
  EmcyConsumerBase(EmcyRecord* storage, std::size_t capacity) : records_(storage), capacity_(capacity) {}
  ~EmcyConsumerBase() = default;

 private:
  EmcyRecord* records_;
  std::size_t capacity_;
  std::size_t count_ = 0;
};

template <std::size_t N>
class EmcyConsumer final : public EmcyConsumerBase {
 public:
  EmcyConsumer() : EmcyConsumerBase(storage_, N) {}
  EmcyConsumer(const EmcyConsumer&) = delete;
  EmcyConsumer& operator=(const EmcyConsumer&) = delete;

 private:
  EmcyRecord storage_[N] = {};
};

}  // namespace skid::canopen
