#include "canopen/301/sync.hpp"

namespace skid::canopen {

hal::CanFrame encode_sync(std::uint32_t cob_id, std::uint8_t counter) {
  hal::CanFrame f = hal::CanFrame::standard(cob_id, counter != 0 ? 1 : 0);
  f.data[0] = counter;
  return f;
}

bool decode_sync(const hal::CanFrame& frame, std::uint32_t cob_id, SyncMessage& out) {
  if (frame.is_extended() || frame.is_remote() || frame.identifier() != (cob_id & 0x7FFu) || frame.dlc > 1) return false;
  out.has_counter = frame.dlc == 1;
  out.counter = out.has_counter ? frame.data[0] : 0;
  return !(out.has_counter && out.counter == 0);
}

config::ConfigError SyncConfig::check() const {
  if (cob_id > 0x7FFu) return {"cob_id", "0x001..0x7FF (11-bit)"};
  if (period_us == 0) return {"period_us", "> 0"};
  if (!is_valid_sync_counter_overflow(counter_overflow)) return {"counter_overflow", kSyncCounterOverflowAllowed};
  return {};
}

void SyncProducer::start(std::uint64_t now_us) {
  running_ = true;
  next_us_ = now_us + config_.period_us;
  counter_ = 0;
}

bool SyncProducer::send_now(FrameSink& sink, std::uint64_t tx_deadline_us) {
  std::uint8_t c = 0;
  if (config_.counter_overflow != 0) {
    c = static_cast<std::uint8_t>(counter_ >= config_.counter_overflow ? 1 : counter_ + 1);
    counter_ = c;
  }
  ++sent_;
  return sink.send(encode_sync(config_.cob_id, c), tx_deadline_us);
}

int SyncProducer::process(std::uint64_t now_us, FrameSink& sink) {
  if (!running_ || now_us < next_us_) return 0;
  next_us_ += config_.period_us;
  while (next_us_ <= now_us) {
    next_us_ += config_.period_us;
    ++missed_;
  }
  send_now(sink, next_us_);
  return 1;
}

}  // namespace skid::canopen
