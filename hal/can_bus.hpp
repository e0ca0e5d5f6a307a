// The CAN bus seam between the firmware and a board. Implementations: SocketCAN (hal/linux), an
// in-memory bus (sim_host/bus). The interface is deliberately narrow: send with a deadline, a
// non-blocking receive, a wait with timeout, the controller's error state and counters.
// Times are microseconds of the clock the firmware runs on (hal/clock.hpp).
#pragma once

#include <cstdint>

#include "hal/can_frame.hpp"

namespace skid::hal {

/// The transmit deadline that never passes: the frame is sent whenever the bus can take it.
inline constexpr std::uint64_t kNoTxDeadline = UINT64_MAX;

/// Error state of the CAN controller (ISO 11898-1 fault confinement).
enum class CanBusState : std::uint8_t { kErrorActive = 0, kErrorWarning, kErrorPassive, kBusOff };

const char* to_string(CanBusState s);

enum class CanSendResult : std::uint8_t {
  kQueued = 0,    ///< accepted for transmission
  kWouldBlock,    ///< transmit queue full; try again later
  kDeadlinePassed,///< tx_deadline_us already passed: the frame is dropped, not sent late
  kBusOff,        ///< the controller is bus-off
  kError,         ///< any other failure (see statistics)
};

struct CanStatistics {
  std::uint64_t tx_frames = 0;
  std::uint64_t tx_rejected = 0;     ///< send() refused by the driver
  std::uint64_t tx_overflow = 0;     ///< transmit queue full
  std::uint64_t tx_timed_out = 0;    ///< dropped because the deadline passed
  std::uint64_t rx_frames = 0;       ///< data frames returned by receive()
  std::uint64_t rx_overflow = 0;     ///< frames lost in a full receive queue (socket or controller)
  std::uint64_t rx_errors = 0;       ///< receive failures
  std::uint64_t error_frames = 0;    ///< error frames reported by the controller
  std::uint64_t bus_off_count = 0;   ///< transitions into bus-off
};

class CanBus {
 public:
  virtual ~CanBus() = default;

  /// Queues a frame; a frame whose tx_deadline_us (clock time) has passed, now_us() > tx_deadline_us,
  /// is dropped and counted in tx_timed_out. Never blocks. Pass kNoTxDeadline for "no deadline". A
  /// board whose controller keeps a transmit queue may also abort a queued frame at its deadline.
  virtual CanSendResult send(const CanFrame& frame, std::uint64_t tx_deadline_us) = 0;

  /// Takes the next received data frame if there is one; never blocks. timestamp_us is the receive
  /// time on the firmware clock (the kernel's receive timestamp where available). Error frames are
  /// consumed internally and update state() and statistics(); they are not returned.
  virtual bool receive(CanFrame& frame, std::uint64_t& timestamp_us) = 0;

  /// Blocks until a frame can be received or timeout_us of wall time has passed; returns true if a
  /// data frame is ready (error frames do not count). timeout_us == 0 polls. A simulated bus cannot
  /// block: it lets the simulation run the other nodes and returns (sim_host/bus).
  virtual bool wait_receive(std::uint64_t timeout_us) = 0;

  virtual CanBusState state() const = 0;
  virtual const CanStatistics& statistics() const = 0;
};

}  // namespace skid::hal
