// CiA 301 heartbeat consumer (the master's side of object 0x1016): watches up to N nodes, each with
// its own timeout. Monitoring of a node starts with the first heartbeat (or boot-up) received from
// it, as in CiA 301; a node is timed out when more than timeout_us passed since its last heartbeat.
// A timeout is reported once; the next heartbeat from the node reports kResumed.
#pragma once

#include <cstddef>
#include <cstdint>

#include "canopen/301/nmt.hpp"
#include "hal/can_frame.hpp"

namespace skid::canopen {

enum class HeartbeatEventKind : std::uint8_t {
  kNone = 0,
  kBootUp,        ///< boot-up frame (state 0x00) received
  kStateChanged,  ///< first heartbeat, or the state differs from the previous heartbeat
  kTimeout,       ///< no heartbeat for longer than the node's timeout
  kResumed,       ///< heartbeat again after a timeout
};

const char* to_string(HeartbeatEventKind k);

struct HeartbeatEvent {
  HeartbeatEventKind kind = HeartbeatEventKind::kNone;
  std::uint8_t node = 0;
  NmtState state = NmtState::kUnknown;     ///< state now (for kTimeout: the last state seen)
  NmtState previous = NmtState::kUnknown;  ///< state before this event
  std::uint64_t time_us = 0;
};

struct HeartbeatNodeStatus {
  std::uint8_t node = 0;
  std::uint64_t timeout_us = 0;  ///< 0: monitored for state only, never times out
  NmtState state = NmtState::kUnknown;
  std::uint64_t last_us = 0;
  bool seen = false;          ///< a heartbeat or boot-up was received (monitoring active)
  bool boot_up_seen = false;  ///< a boot-up was received since add_node() or reset()
  bool timed_out = false;
};

/// Capacity-erased base; use HeartbeatConsumer<N>.
class HeartbeatConsumerBase {
 public:
  /// Adds a node (or updates its timeout); false when full or node invalid.
  bool add_node(std::uint8_t node, std::uint64_t timeout_us);
  void clear_nodes() { count_ = 0; }
  /// Forgets what was seen of every node (states unknown, monitoring inactive).
  void reset();

  /// Feeds a received frame. Returns true when it is a heartbeat/boot-up of a monitored node; *event
  /// (may be null) then holds what changed (kind kNone if nothing did).
  bool on_frame(const hal::CanFrame& frame, std::uint64_t now_us, HeartbeatEvent* event);

  /// Detects timeouts at now_us; writes up to max_events events, returns how many.
  int check_timeouts(std::uint64_t now_us, HeartbeatEvent* events, int max_events);

  const HeartbeatNodeStatus* status(std::uint8_t node) const;
  NmtState state(std::uint8_t node) const;
  bool timed_out(std::uint8_t node) const;
  bool boot_up_seen(std::uint8_t node) const;
  /// True when every node has sent a boot-up since add_node() or reset().
  bool all_booted() const;
  std::size_t size() const { return count_; }
  const HeartbeatNodeStatus& at(std::size_t i) const { return nodes_[i]; }

 protected:
  HeartbeatConsumerBase(HeartbeatNodeStatus* storage, std::size_t capacity) : nodes_(storage), capacity_(capacity) {}
  ~HeartbeatConsumerBase() = default;

 private:
  HeartbeatNodeStatus* find(std::uint8_t node);
  HeartbeatNodeStatus* nodes_;
  std::size_t capacity_;
  std::size_t count_ = 0;
};

template <std::size_t N>
class HeartbeatConsumer final : public HeartbeatConsumerBase {
 public:
  HeartbeatConsumer() : HeartbeatConsumerBase(storage_, N) {}
  HeartbeatConsumer(const HeartbeatConsumer&) = delete;
  HeartbeatConsumer& operator=(const HeartbeatConsumer&) = delete;

 private:
  HeartbeatNodeStatus storage_[N] = {};
};

}  // namespace skid::canopen
