// hal::CanBus on a Linux SocketCAN interface (can0 on the robot, vcan0 against the simulated plant).
//
// One CAN_RAW socket per bus object, non-blocking:
// - CAN_RAW_FILTER: only the configured (id, mask) filters reach the socket (empty list: all frames);
// - CAN_RAW_ERR_FILTER: bus-off, controller status (warning/passive/active, buffer overflows),
//   restarted, tx timeout, no ACK (can_error_frame.hpp); error frames update state() and
//   statistics() and are never returned by receive();
// - CAN_RAW_LOOPBACK on (other sockets of this machine, e.g. the plant on vcan0 or candump, see the
//   frames we send), CAN_RAW_RECV_OWN_MSGS off (we do not receive our own frames);
// - SO_TIMESTAMPNS: kernel receive timestamps, converted to the monotonic firmware clock
//   (kernel_timestamp.hpp); SO_RXQ_OVFL: the kernel's count of frames dropped because the socket's
//   receive queue was full, reported as statistics().rx_overflow (the kernel attaches the count to
//   the next frame it queues, so drops show once a later frame has been received).
// Not thread-safe: one thread uses a bus object.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hal/can_bus.hpp"
#include "hal/can_filter.hpp"
#include "hal/clock.hpp"

namespace skid::hal {

class SocketCanBus;

struct SocketCanOptions {
  enum class Timestamps : std::uint8_t {
    kKernel,  ///< kernel receive time converted to CLOCK_MONOTONIC: the clock must be a PosixClock
    kClock,   ///< clock.now_us() when receive() takes the frame (for the lock-step clock)
  };
  Timestamps timestamps = Timestamps::kKernel;
  int receive_buffer_bytes = 0;  ///< SO_RCVBUF; 0 keeps the kernel default (net.core.rmem_default)
};

struct SocketCanOpenResult {
  std::unique_ptr<SocketCanBus> bus;  ///< null on failure
  std::string error;                  ///< names the interface, the failing step and errno's text
  explicit operator bool() const { return bus != nullptr; }
};

class SocketCanBus final : public CanBus {
 public:
  /// Opens and binds a CAN_RAW socket on the interface. Never throws; on failure the result holds
  /// no bus and an error such as "CAN interface 'can1': not found (if_nametoindex: No such device)".
  /// The clock decides tx deadlines (and receive timestamps with Timestamps::kClock); it must outlive
  /// the bus.
  static SocketCanOpenResult open(const std::string& interface, const std::vector<CanFilter>& filters,
                                  const Clock& clock, const SocketCanOptions& options = {});

  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  /// now_us() > tx_deadline_us: dropped, kDeadlinePassed, tx_timed_out. Bus-off (as last reported by
  /// an error frame): kBusOff, tx_rejected. EAGAIN/ENOBUFS (queue full): kWouldBlock, tx_overflow.
  /// dlc > 8 and other errors: kError, tx_rejected.
  CanSendResult send(const CanFrame& frame, std::uint64_t tx_deadline_us) override;
  bool receive(CanFrame& frame, std::uint64_t& timestamp_us) override;
  /// ppoll() on the socket; error frames that arrive meanwhile are consumed and the wait goes on. A signal
  /// that interrupts the wait (EINTR) ends it early with false, so that a loop sees what its handler set.
  bool wait_receive(std::uint64_t timeout_us) override;
  CanBusState state() const override { return state_; }
  const CanStatistics& statistics() const override { return stats_; }

  const std::string& interface() const { return interface_; }
  int fd() const { return fd_; }

 private:
  enum class ReadResult : std::uint8_t { kData, kErrorFrame, kEmpty, kFailed };

  SocketCanBus(int fd, std::string interface, const Clock& clock, const SocketCanOptions& options);
  ReadResult read_one(CanFrame& frame, std::uint64_t& timestamp_us);

  int fd_ = -1;
  std::string interface_;
  const Clock& clock_;
  SocketCanOptions options_;
  CanBusState state_ = CanBusState::kErrorActive;
  CanStatistics stats_{};
  std::uint64_t last_timestamp_us_ = 0;
  bool has_pending_ = false;  ///< a data frame read by wait_receive(), handed out by receive()
  CanFrame pending_{};
  std::uint64_t pending_timestamp_us_ = 0;
};

}  // namespace skid::hal
