#include "canopen/301/heartbeat_consumer.hpp"

#include "canopen/301/cob_id.hpp"

namespace skid::canopen {

const char* to_string(HeartbeatEventKind k) {
  switch (k) {
    case HeartbeatEventKind::kNone: return "none";
    case HeartbeatEventKind::kBootUp: return "boot-up";
    case HeartbeatEventKind::kStateChanged: return "state changed";
    case HeartbeatEventKind::kTimeout: return "heartbeat timeout";
    case HeartbeatEventKind::kResumed: return "heartbeat resumed";
  }
  return "?";
}

bool HeartbeatConsumerBase::add_node(std::uint8_t node, std::uint64_t timeout_us) {
  if (!is_valid_node_id(node)) return false;
  if (HeartbeatNodeStatus* s = find(node)) {
    s->timeout_us = timeout_us;
    return true;
  }
  if (count_ >= capacity_) return false;
  nodes_[count_] = HeartbeatNodeStatus{};
  nodes_[count_].node = node;
  nodes_[count_].timeout_us = timeout_us;
  ++count_;
  return true;
}

void HeartbeatConsumerBase::reset() {
  for (std::size_t i = 0; i < count_; ++i) {
    const HeartbeatNodeStatus keep = nodes_[i];
    nodes_[i] = HeartbeatNodeStatus{};
    nodes_[i].node = keep.node;
    nodes_[i].timeout_us = keep.timeout_us;
  }
}

HeartbeatNodeStatus* HeartbeatConsumerBase::find(std::uint8_t node) {
  for (std::size_t i = 0; i < count_; ++i)
    if (nodes_[i].node == node) return &nodes_[i];
  return nullptr;
}

const HeartbeatNodeStatus* HeartbeatConsumerBase::status(std::uint8_t node) const {
  for (std::size_t i = 0; i < count_; ++i)
    if (nodes_[i].node == node) return &nodes_[i];
  return nullptr;
}

bool HeartbeatConsumerBase::on_frame(const hal::CanFrame& frame, std::uint64_t now_us, HeartbeatEvent* event) {
  HeartbeatMessage msg;
  if (!decode_heartbeat(frame, msg)) return false;
  HeartbeatNodeStatus* s = find(msg.node);
  if (s == nullptr) return false;
  HeartbeatEvent ev;
  ev.node = msg.node;
  ev.previous = s->state;
  ev.state = msg.state;
  ev.time_us = now_us;
  if (msg.state == NmtState::kBootUp) {
    ev.kind = HeartbeatEventKind::kBootUp;
    s->boot_up_seen = true;
  } else if (s->timed_out) {
    ev.kind = HeartbeatEventKind::kResumed;
  } else if (!s->seen || s->state != msg.state) {
    ev.kind = HeartbeatEventKind::kStateChanged;
  }
  s->seen = true;
  s->timed_out = false;
  s->state = msg.state;
  s->last_us = now_us;
  if (event != nullptr) *event = ev;
  return true;
}

int HeartbeatConsumerBase::check_timeouts(std::uint64_t now_us, HeartbeatEvent* events, int max_events) {
  int n = 0;
  for (std::size_t i = 0; i < count_; ++i) {
    HeartbeatNodeStatus& s = nodes_[i];
    if (!s.seen || s.timed_out || s.timeout_us == 0 || now_us < s.last_us) continue;
    if (now_us - s.last_us <= s.timeout_us) continue;
    s.timed_out = true;
    if (n < max_events && events != nullptr) {
      HeartbeatEvent& ev = events[n++];
      ev = HeartbeatEvent{};
      ev.kind = HeartbeatEventKind::kTimeout;
      ev.node = s.node;
      ev.state = s.state;
      ev.previous = s.state;
      ev.time_us = now_us;
    }
  }
  return n;
}

NmtState HeartbeatConsumerBase::state(std::uint8_t node) const {
  const HeartbeatNodeStatus* s = status(node);
  return s != nullptr ? s->state : NmtState::kUnknown;
}

bool HeartbeatConsumerBase::timed_out(std::uint8_t node) const {
  const HeartbeatNodeStatus* s = status(node);
  return s != nullptr && s->timed_out;
}

bool HeartbeatConsumerBase::boot_up_seen(std::uint8_t node) const {
  const HeartbeatNodeStatus* s = status(node);
  return s != nullptr && s->boot_up_seen;
}

bool HeartbeatConsumerBase::all_booted() const {
  for (std::size_t i = 0; i < count_; ++i)
    if (!nodes_[i].boot_up_seen) return false;
  return count_ > 0;
}

}  // namespace skid::canopen
