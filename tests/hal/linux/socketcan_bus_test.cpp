// SocketCanBus against a live virtual CAN interface ($SKID_VCAN_IFACE, default vcan0), run by CTest
// inside tools/with-vcan. Several sockets on one interface see each other's frames (CAN_RAW_LOOPBACK),
// never their own. Ordering is used instead of timing: the kernel delivers one frame to all its
// receivers at once, so once an unfiltered listener has frame k, every other socket has had frames 1..k.
#include <linux/can.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "hal/can_filter.hpp"
#include "hal/linux/posix_clock.hpp"
#include "hal/linux/socketcan_bus.hpp"

#include <CppUTest/TestHarness.h>

using skid::hal::CanBusState;
using skid::hal::CanFilter;
using skid::hal::CanFrame;
using skid::hal::CanSendResult;
using skid::hal::PosixClock;
using skid::hal::SocketCanBus;
using skid::hal::SocketCanOptions;

namespace {

constexpr std::uint64_t kNoDeadline = skid::hal::kNoTxDeadline;
constexpr std::uint64_t kWaitUs = 2'000'000;  // generous: only a lost frame ever waits this long

std::string test_iface() {
  const char* e = std::getenv("SKID_VCAN_IFACE");
  return (e != nullptr && *e != '\0') ? e : "vcan0";
}

std::unique_ptr<SocketCanBus> open_bus(const PosixClock& clock, const std::vector<CanFilter>& filters = {},
                                       const SocketCanOptions& options = {}) {
  auto r = SocketCanBus::open(test_iface(), filters, clock, options);
  if (!r) FAIL(("cannot open the test interface (run inside tools/with-vcan): " + r.error).c_str());
  return std::move(r.bus);
}

CanFrame make_frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  CanFrame f;
  f.id = id;
  f.dlc = static_cast<std::uint8_t>(bytes.size());
  std::uint8_t i = 0;
  for (std::uint8_t b : bytes) f.data[i++] = b;
  return f;
}

CanFrame receive_one(SocketCanBus& bus, std::uint64_t* timestamp_us = nullptr) {
  CHECK_TRUE_TEXT(bus.wait_receive(kWaitUs), "expected frame did not arrive");
  CanFrame f;
  std::uint64_t t = 0;
  CHECK_TRUE(bus.receive(f, t));
  if (timestamp_us != nullptr) *timestamp_us = t;
  return f;
}

// A plain CAN_RAW socket, for injecting what SocketCanBus would never send (error frames).
class RawSocket {
 public:
  RawSocket() {
    fd_ = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    CHECK_TRUE(fd_ >= 0);
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = static_cast<int>(if_nametoindex(test_iface().c_str()));
    CHECK_TRUE(bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0);
  }
  ~RawSocket() { close(fd_); }
  bool write_frame(std::uint32_t can_id, const std::uint8_t (&data)[8], std::uint8_t len) {
    can_frame f{};
    f.can_id = can_id;
    f.len = len;
    std::memcpy(f.data, data, 8);
    return write(fd_, &f, sizeof(f)) == static_cast<ssize_t>(sizeof(f));
  }

 private:
  int fd_ = -1;
};

}  // namespace

TEST_GROUP(SocketCanBus) {
  PosixClock clock;
};

TEST(SocketCanBus, RoundTripKeepsExactBytesAndFlags) {
  auto a = open_bus(clock);
  auto b = open_bus(clock);
  const CanFrame frames[] = {
      make_frame(0x123, {0xDE, 0xAD, 0xBE, 0xEF, 0x00, 0x01, 0x7F, 0x80}),
      make_frame(0x000, {}),                                                       // NMT-like, empty
      make_frame(0x1ABCDEF0 | CanFrame::kExtendedFlag, {0x55, 0xAA, 0x01}),        // extended id
      make_frame(0x701 | CanFrame::kRemoteFlag, {}),                               // remote request
  };
  for (const CanFrame& f : frames) CHECK(a->send(f, kNoDeadline) == CanSendResult::kQueued);
  for (const CanFrame& f : frames) {
    const CanFrame got = receive_one(*b);
    UNSIGNED_LONGS_EQUAL(f.id, got.id);
    UNSIGNED_LONGS_EQUAL(f.dlc, got.dlc);
    MEMCMP_EQUAL(f.data, got.data, f.dlc);
  }
  // the sender does not receive its own frames (CAN_RAW_RECV_OWN_MSGS off)
  CanFrame own;
  std::uint64_t t = 0;
  CHECK_FALSE(a->receive(own, t));
  CHECK_FALSE(a->wait_receive(0));
  UNSIGNED_LONGLONGS_EQUAL(4, a->statistics().tx_frames);
  UNSIGNED_LONGLONGS_EQUAL(4, b->statistics().rx_frames);
  UNSIGNED_LONGLONGS_EQUAL(0, b->statistics().rx_errors);
  CHECK(b->state() == CanBusState::kErrorActive);
  STRCMP_EQUAL(test_iface().c_str(), a->interface().c_str());
}

TEST(SocketCanBus, ReceiveFiltersDropUnconfiguredIds) {
  auto master = open_bus(clock);
  auto drive = open_bus(clock, {CanFilter::standard(0x181), CanFilter::standard_masked(0x200, 0x7F0)});
  auto listener = open_bus(clock);  // unfiltered: tells when everything has been delivered
  const std::uint32_t ids[] = {0x180, 0x181, 0x1FF, 0x205, 0x181 | CanFrame::kExtendedFlag,
                               0x181 | CanFrame::kRemoteFlag, 0x210, 0x20F};
  for (std::uint32_t id : ids) CHECK(master->send(make_frame(id, {1, 2}), kNoDeadline) == CanSendResult::kQueued);
  for (std::uint32_t id : ids) UNSIGNED_LONGS_EQUAL(id, receive_one(*listener).id);

  UNSIGNED_LONGS_EQUAL(0x181, receive_one(*drive).id);
  UNSIGNED_LONGS_EQUAL(0x205, receive_one(*drive).id);
  UNSIGNED_LONGS_EQUAL(0x20F, receive_one(*drive).id);
  CanFrame f;
  std::uint64_t t = 0;
  CHECK_FALSE(drive->receive(f, t));
  UNSIGNED_LONGLONGS_EQUAL(3, drive->statistics().rx_frames);
}

TEST(SocketCanBus, TimestampsAreMonotonicAndOnTheFirmwareClock) {
  auto a = open_bus(clock);
  auto b = open_bus(clock);
  const std::uint64_t before = clock.now_us();
  for (std::uint8_t i = 0; i < 20; ++i) a->send(make_frame(0x100 + i, {i}), kNoDeadline);
  std::uint64_t last = 0;
  std::vector<std::uint64_t> stamps;
  for (std::uint8_t i = 0; i < 20; ++i) {
    std::uint64_t t = 0;
    UNSIGNED_LONGS_EQUAL(0x100u + i, receive_one(*b, &t).id);
    CHECK(t >= last);
    last = t;
    stamps.push_back(t);
  }
  const std::uint64_t after = clock.now_us();
  // plausibility only: stamped after we started sending (allowing 1 s for the clock conversion) and
  // never later than we read them
  CHECK(stamps.front() + 1'000'000 >= before);
  CHECK(stamps.back() <= after);
}

TEST(SocketCanBus, ClockTimestampsUseTheGivenClock) {
  auto a = open_bus(clock);
  SocketCanOptions o;
  o.timestamps = SocketCanOptions::Timestamps::kClock;
  auto b = open_bus(clock, {}, o);
  const std::uint64_t before = clock.now_us();
  a->send(make_frame(0x42, {1}), kNoDeadline);
  std::uint64_t t = 0;
  receive_one(*b, &t);
  CHECK(t >= before);
  CHECK(t <= clock.now_us());
}

TEST(SocketCanBus, PassedDeadlineDropsAndCounts) {
  auto a = open_bus(clock);
  auto b = open_bus(clock);
  const std::uint64_t now = clock.now_us();
  CHECK(a->send(make_frame(0x111, {0xAA}), now - 1) == CanSendResult::kDeadlinePassed);
  CHECK(a->send(make_frame(0x222, {0xBB}), now + 10'000'000) == CanSendResult::kQueued);
  UNSIGNED_LONGS_EQUAL(0x222, receive_one(*b).id);  // the dropped frame never reached the bus
  CanFrame f;
  std::uint64_t t = 0;
  CHECK_FALSE(b->receive(f, t));
  UNSIGNED_LONGLONGS_EQUAL(1, a->statistics().tx_timed_out);
  UNSIGNED_LONGLONGS_EQUAL(1, a->statistics().tx_frames);
}

TEST(SocketCanBus, OverlongFrameIsRejected) {
  auto a = open_bus(clock);
  CanFrame f = make_frame(0x1, {});
  f.dlc = 9;
  CHECK(a->send(f, kNoDeadline) == CanSendResult::kError);
  UNSIGNED_LONGLONGS_EQUAL(1, a->statistics().tx_rejected);
}

TEST(SocketCanBus, ErrorFramesUpdateStateAndAreNotReturned) {
  auto b = open_bus(clock);
  RawSocket raw;
  const std::uint8_t none[8] = {};
  const std::uint8_t tx_passive[8] = {0, 0x20, 0, 0, 0, 0, 0, 0};
  // error frame, then a data marker: once the marker is received the error frame has been processed
  CHECK_TRUE(raw.write_frame(CAN_ERR_FLAG | 0x040 /* bus-off */, none, 8));
  CHECK_TRUE(raw.write_frame(0x301, none, 1));
  UNSIGNED_LONGS_EQUAL(0x301, receive_one(*b).id);
  CHECK(b->state() == CanBusState::kBusOff);
  UNSIGNED_LONGLONGS_EQUAL(1, b->statistics().bus_off_count);
  UNSIGNED_LONGLONGS_EQUAL(1, b->statistics().error_frames);
  UNSIGNED_LONGLONGS_EQUAL(1, b->statistics().rx_frames);
  CHECK(b->send(make_frame(0x1, {}), kNoDeadline) == CanSendResult::kBusOff);

  CHECK_TRUE(raw.write_frame(CAN_ERR_FLAG | 0x100 /* restarted */, none, 8));
  CHECK_TRUE(raw.write_frame(CAN_ERR_FLAG | 0x004 /* controller */, tx_passive, 8));
  CHECK_TRUE(raw.write_frame(0x302, none, 1));
  UNSIGNED_LONGS_EQUAL(0x302, receive_one(*b).id);
  CHECK(b->state() == CanBusState::kErrorPassive);
  UNSIGNED_LONGLONGS_EQUAL(3, b->statistics().error_frames);
  CHECK(b->send(make_frame(0x1, {}), kNoDeadline) == CanSendResult::kQueued);

  // error frames alone do not make wait_receive report a frame
  CHECK_TRUE(raw.write_frame(CAN_ERR_FLAG | 0x004, tx_passive, 8));
  CHECK_FALSE(b->wait_receive(200'000));
  UNSIGNED_LONGLONGS_EQUAL(4, b->statistics().error_frames);
}

TEST(SocketCanBus, FullReceiveQueueIsCountedAsOverflow) {
  auto a = open_bus(clock);
  SocketCanOptions small;
  small.receive_buffer_bytes = 1;  // the kernel raises it to its minimum: a handful of frames
  auto b = open_bus(clock, {}, small);
  auto listener = open_bus(clock);
  constexpr int kFrames = 100;
  int sent = 0;
  for (int i = 0; i < kFrames; ++i)
    if (a->send(make_frame(0x400, {static_cast<std::uint8_t>(i)}), kNoDeadline) == CanSendResult::kQueued) ++sent;
  LONGS_EQUAL(kFrames, sent);
  for (int i = 0; i < kFrames; ++i) receive_one(*listener);  // all delivered (or dropped) by now
  CanFrame f;
  std::uint64_t t = 0;
  while (b->receive(f, t)) {
  }
  // The kernel reports the drop count with the next frame queued: send one more.
  a->send(make_frame(0x401, {}), kNoDeadline);
  UNSIGNED_LONGS_EQUAL(0x401, receive_one(*b).id);
  CHECK(b->statistics().rx_overflow > 0);
  UNSIGNED_LONGLONGS_EQUAL(kFrames + 1, b->statistics().rx_frames + b->statistics().rx_overflow);
}

TEST(SocketCanBus, WaitReceiveTimesOutWhenNothingComes) {
  auto b = open_bus(clock);
  CHECK_FALSE(b->wait_receive(0));
  const std::uint64_t before = clock.now_us();
  CHECK_FALSE(b->wait_receive(20'000));
  CHECK(clock.now_us() >= before + 20'000);  // it did wait (at least) the timeout
}

TEST(SocketCanBus, WaitReceiveKeepsTheFrameForReceive) {
  auto a = open_bus(clock);
  auto b = open_bus(clock);
  a->send(make_frame(0x55, {9, 8, 7}), kNoDeadline);
  CHECK_TRUE(b->wait_receive(kWaitUs));
  CHECK_TRUE(b->wait_receive(0));  // still there
  CanFrame f;
  std::uint64_t t = 0;
  CHECK_TRUE(b->receive(f, t));
  UNSIGNED_LONGS_EQUAL(0x55, f.id);
  UNSIGNED_LONGS_EQUAL(3, f.dlc);
  CHECK_FALSE(b->receive(f, t));
}

TEST(SocketCanBus, OpeningAMissingInterfaceGivesAClearError) {
  auto r = SocketCanBus::open("nosuchcan7", {}, clock);
  CHECK_FALSE(static_cast<bool>(r));
  CHECK_TRUE(r.bus == nullptr);
  CHECK_TRUE_TEXT(r.error.find("nosuchcan7") != std::string::npos, r.error.c_str());
  CHECK_TRUE_TEXT(r.error.find(std::strerror(ENODEV)) != std::string::npos, r.error.c_str());
  auto bad = SocketCanBus::open("a_name_much_too_long_for_linux", {}, clock);
  CHECK_FALSE(static_cast<bool>(bad));
  CHECK_TRUE(bad.error.find("a_name_much_too_long_for_linux") != std::string::npos);
}
