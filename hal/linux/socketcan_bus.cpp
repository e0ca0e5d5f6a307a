#include "hal/linux/socketcan_bus.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <utility>

#include "hal/linux/can_error_frame.hpp"
#include "hal/linux/kernel_timestamp.hpp"

namespace skid::hal {

namespace {

std::string errno_text(int err) {
  return std::string(std::strerror(err));
}

std::int64_t clock_ns(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

}  // namespace

SocketCanOpenResult SocketCanBus::open(const std::string& interface, const std::vector<CanFilter>& filters,
                                       const Clock& clock, const SocketCanOptions& options) {
  SocketCanOpenResult result;
  const std::string where = "CAN interface '" + interface + "': ";
  auto fail = [&](const std::string& what, int err, int fd) {
    result.error = where + what + " (" + errno_text(err) + ")";
    if (fd >= 0) ::close(fd);
    return std::move(result);
  };

  if (interface.empty() || interface.size() >= IFNAMSIZ) {
    result.error = where + "bad interface name (1.." + std::to_string(IFNAMSIZ - 1) + " characters)";
    return result;
  }
  const unsigned ifindex = if_nametoindex(interface.c_str());
  if (ifindex == 0) {
    const int err = errno;
    return fail(err == ENODEV ? "not found (see ip link show; for vcan: tools/vcan-up)"
                              : "if_nametoindex failed",
                err, -1);
  }

  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    const int err = errno;
    return fail("socket(PF_CAN, SOCK_RAW, CAN_RAW) failed; kernel without can-raw?", err, -1);
  }

  if (!filters.empty()) {
    std::vector<can_filter> kf(filters.size());
    for (std::size_t i = 0; i < filters.size(); ++i) {
      kf[i].can_id = filters[i].id;
      kf[i].can_mask = filters[i].mask;
    }
    if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, kf.data(),
                   static_cast<socklen_t>(kf.size() * sizeof(can_filter))) != 0)
      return fail("setsockopt(CAN_RAW_FILTER) failed", errno, fd);
  }
  const can_err_mask_t err_mask = linux_can::subscribed_error_classes();
  if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof(err_mask)) != 0)
    return fail("setsockopt(CAN_RAW_ERR_FILTER) failed", errno, fd);
  const int on = 1;
  const int off = 0;
  if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_LOOPBACK, &on, sizeof(on)) != 0)
    return fail("setsockopt(CAN_RAW_LOOPBACK) failed", errno, fd);
  if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &off, sizeof(off)) != 0)
    return fail("setsockopt(CAN_RAW_RECV_OWN_MSGS) failed", errno, fd);
  if (options.timestamps == SocketCanOptions::Timestamps::kKernel &&
      setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof(on)) != 0)
    return fail("setsockopt(SO_TIMESTAMPNS) failed", errno, fd);
  if (setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof(on)) != 0)
    return fail("setsockopt(SO_RXQ_OVFL) failed", errno, fd);
  if (options.receive_buffer_bytes > 0 &&
      setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &options.receive_buffer_bytes, sizeof(int)) != 0)
    return fail("setsockopt(SO_RCVBUF) failed", errno, fd);

  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(ifindex);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0)
    return fail("bind failed", errno, fd);

  result.bus.reset(new SocketCanBus(fd, interface, clock, options));
  return result;
}

SocketCanBus::SocketCanBus(int fd, std::string interface, const Clock& clock, const SocketCanOptions& options)
    : fd_(fd), interface_(std::move(interface)), clock_(clock), options_(options) {}

SocketCanBus::~SocketCanBus() {
  if (fd_ >= 0) ::close(fd_);
}

CanSendResult SocketCanBus::send(const CanFrame& frame, std::uint64_t tx_deadline_us) {
  if (clock_.now_us() > tx_deadline_us) {
    ++stats_.tx_timed_out;
    return CanSendResult::kDeadlinePassed;
  }
  if (state_ == CanBusState::kBusOff) {
    ++stats_.tx_rejected;
    return CanSendResult::kBusOff;
  }
  if (frame.dlc > CAN_MAX_DLEN) {
    ++stats_.tx_rejected;
    return CanSendResult::kError;
  }
  can_frame kf{};
  kf.can_id = frame.id;
  kf.len = frame.dlc;
  std::memcpy(kf.data, frame.data, kf.len);
  const ssize_t n = ::send(fd_, &kf, sizeof(kf), MSG_DONTWAIT);
  if (n == static_cast<ssize_t>(sizeof(kf))) {
    ++stats_.tx_frames;
    return CanSendResult::kQueued;
  }
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS)) {
    ++stats_.tx_overflow;
    return CanSendResult::kWouldBlock;
  }
  ++stats_.tx_rejected;
  return CanSendResult::kError;
}

SocketCanBus::ReadResult SocketCanBus::read_one(CanFrame& frame, std::uint64_t& timestamp_us) {
  can_frame kf{};
  iovec iov{&kf, sizeof(kf)};
  alignas(cmsghdr) unsigned char control[CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(std::uint32_t))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof(control);

  const ssize_t n = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return ReadResult::kEmpty;
    ++stats_.rx_errors;
    return ReadResult::kFailed;
  }
  if (n != static_cast<ssize_t>(sizeof(kf)) || kf.len > CAN_MAX_DLEN) {
    ++stats_.rx_errors;  // not a classic CAN frame (CAN FD is not enabled on this socket)
    return ReadResult::kFailed;
  }

  bool have_stamp = false;
  timespec stamp{};
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SCM_TIMESTAMPNS) {
      std::memcpy(&stamp, CMSG_DATA(c), sizeof(stamp));
      have_stamp = true;
    } else if (c->cmsg_type == SO_RXQ_OVFL) {
      std::uint32_t dropped = 0;  // the socket's cumulative drop count
      std::memcpy(&dropped, CMSG_DATA(c), sizeof(dropped));
      stats_.rx_overflow = std::max<std::uint64_t>(stats_.rx_overflow, dropped);
    }
  }

  frame = CanFrame{};
  frame.id = kf.can_id;
  frame.dlc = kf.len;
  std::memcpy(frame.data, kf.data, kf.len);
  if (frame.is_error()) {
    linux_can::apply_error_frame(frame, state_, stats_);
    return ReadResult::kErrorFrame;
  }

  std::uint64_t t_us = 0;
  if (have_stamp && options_.timestamps == SocketCanOptions::Timestamps::kKernel) {
    const std::int64_t mono_ns = clock_ns(CLOCK_MONOTONIC);
    const std::int64_t real_ns = clock_ns(CLOCK_REALTIME);
    const std::int64_t stamp_ns = static_cast<std::int64_t>(stamp.tv_sec) * 1000000000 + stamp.tv_nsec;
    t_us = linux_can::kernel_stamp_to_monotonic_us(stamp_ns, real_ns, mono_ns);
  } else {
    t_us = clock_.now_us();
  }
  t_us = std::max(t_us, last_timestamp_us_);  // never backwards (see kernel_timestamp.hpp)
  last_timestamp_us_ = t_us;
  timestamp_us = t_us;
  return ReadResult::kData;
}

bool SocketCanBus::receive(CanFrame& frame, std::uint64_t& timestamp_us) {
  if (has_pending_) {
    has_pending_ = false;
    frame = pending_;
    timestamp_us = pending_timestamp_us_;
    ++stats_.rx_frames;
    return true;
  }
  for (;;) {
    switch (read_one(frame, timestamp_us)) {
      case ReadResult::kData: ++stats_.rx_frames; return true;
      case ReadResult::kErrorFrame: continue;
      case ReadResult::kFailed: return false;  // counted in rx_errors; the next call tries again
      case ReadResult::kEmpty: return false;
    }
  }
}

bool SocketCanBus::wait_receive(std::uint64_t timeout_us) {
  if (has_pending_) return true;
  const std::int64_t end_ns = clock_ns(CLOCK_MONOTONIC) + static_cast<std::int64_t>(timeout_us) * 1000;
  for (;;) {
    // Drain what is already queued: error frames are consumed, a data frame is kept for receive().
    for (;;) {
      const ReadResult r = read_one(pending_, pending_timestamp_us_);
      if (r == ReadResult::kData) {
        has_pending_ = true;
        return true;
      }
      if (r == ReadResult::kEmpty) break;
      if (r == ReadResult::kFailed) return false;  // counted in rx_errors
    }
    const std::int64_t left_ns = end_ns - clock_ns(CLOCK_MONOTONIC);
    if (left_ns <= 0) return false;
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(left_ns / 1000000000);
    ts.tv_nsec = static_cast<long>(left_ns % 1000000000);
    pollfd pfd{fd_, POLLIN, 0};
    const int rc = ::ppoll(&pfd, 1, &ts, nullptr);
    if (rc < 0 && errno == EINTR) return false;  // a signal: the caller looks at what it set before waiting on
    if (rc < 0) {
      ++stats_.rx_errors;
      return false;
    }
    if (rc > 0 && (pfd.revents & (POLLERR | POLLHUP | POLLNVAL)) != 0 && (pfd.revents & POLLIN) == 0) {
      ++stats_.rx_errors;  // e.g. the interface went away
      return false;
    }
  }
}

}  // namespace skid::hal
