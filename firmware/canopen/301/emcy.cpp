#include "canopen/301/emcy.hpp"

#include "canopen/301/cob_id.hpp"
#include "canopen/frame_sink.hpp"

namespace skid::canopen {

hal::CanFrame encode_emcy(const EmcyMessage& msg) {
  hal::CanFrame f = hal::CanFrame::standard(cob_id(function_code::kEmcy, msg.node), 8);
  put_le(f.data, msg.error_code, 2);
  f.data[2] = msg.error_register;
  for (int i = 0; i < 5; ++i) f.data[3 + i] = msg.manufacturer[i];
  return f;
}

bool decode_emcy(const hal::CanFrame& frame, EmcyMessage& out) {
  if (frame.is_extended() || frame.is_remote() || frame.dlc != 8) return false;
  const std::uint32_t id = frame.identifier();
  if (function_of(id) != function_code::kEmcy || !is_valid_node_id(node_of(id))) return false;
  out.node = node_of(id);
  out.error_code = static_cast<std::uint16_t>(get_le(frame.data, 2));
  out.error_register = frame.data[2];
  for (int i = 0; i < 5; ++i) out.manufacturer[i] = frame.data[3 + i];
  return true;
}

bool decode_emcy_any(const hal::CanFrame& frame, EmcyMessage& out) {
  if (frame.is_extended() || frame.is_remote() || frame.dlc > 8) return false;
  const std::uint32_t id = frame.identifier();
  if (function_of(id) != function_code::kEmcy || !is_valid_node_id(node_of(id))) return false;
  out = EmcyMessage{};
  out.node = node_of(id);
  if (frame.dlc >= 2) out.error_code = static_cast<std::uint16_t>(get_le(frame.data, 2));
  if (frame.dlc >= 3) out.error_register = frame.data[2];
  for (int i = 0; i < 5 && 3 + i < frame.dlc; ++i) out.manufacturer[i] = frame.data[3 + i];
  return true;
}

bool EmcyConsumerBase::add_node(std::uint8_t node) {
  if (!is_valid_node_id(node)) return false;
  if (record(node) != nullptr) return true;
  if (count_ >= capacity_) return false;
  records_[count_] = EmcyRecord{};
  records_[count_].last.node = node;
  ++count_;
  return true;
}

void EmcyConsumerBase::reset() {
  for (std::size_t i = 0; i < count_; ++i) {
    const std::uint8_t node = records_[i].last.node;
    records_[i] = EmcyRecord{};
    records_[i].last.node = node;
  }
}

bool EmcyConsumerBase::on_frame(const hal::CanFrame& frame, std::uint64_t now_us) {
  EmcyMessage msg;
  if (!decode_emcy_any(frame, msg)) return false;
  for (std::size_t i = 0; i < count_; ++i) {
    if (records_[i].last.node != msg.node) continue;
    records_[i].last = msg;
    records_[i].time_us = now_us;
    records_[i].last_dlc = frame.dlc;
    ++records_[i].count;
    if (frame.dlc < 8) ++records_[i].short_count;
    return true;
  }
  return false;
}

const EmcyRecord* EmcyConsumerBase::record(std::uint8_t node) const {
  for (std::size_t i = 0; i < count_; ++i)
    if (records_[i].last.node == node) return &records_[i];
  return nullptr;
}

}  // namespace skid::canopen
