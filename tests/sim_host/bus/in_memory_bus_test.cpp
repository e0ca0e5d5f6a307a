// In-memory CAN bus: delivery to every other endpoint in order, filters, ring-buffer overflow, deadlines,
// bus-off injection, the wait and tx hooks.
#include <cstdint>
#include <vector>

#include "hal/can_filter.hpp"
#include "hal/lockstep/lockstep_clock.hpp"
#include "sim_host/bus/in_memory_bus.hpp"

#include <CppUTest/TestHarness.h>

using skid::hal::CanBusState;
using skid::hal::CanFilter;
using skid::hal::CanFrame;
using skid::hal::CanSendResult;
using skid::hal::LockstepClock;
using skid::sim::InMemoryBus;
using skid::sim::InMemoryEndpoint;

namespace {

CanFrame frame(std::uint32_t id, std::uint8_t len, std::uint8_t first_byte) {
  CanFrame f = CanFrame::standard(id, len);
  for (std::uint8_t i = 0; i < len; ++i) f.data[i] = static_cast<std::uint8_t>(first_byte + i);
  return f;
}

constexpr std::uint64_t kNoDeadline = skid::hal::kNoTxDeadline;

}  // namespace

TEST_GROUP(InMemoryBus) {
  LockstepClock clock{1000};
  InMemoryBus bus{clock};
};

TEST(InMemoryBus, FrameGoesToEveryOtherEndpointWithTheSendTime) {
  InMemoryEndpoint& a = bus.attach();
  InMemoryEndpoint& b = bus.attach();
  InMemoryEndpoint& c = bus.attach();
  const CanFrame sent = frame(0x181, 8, 0x10);
  clock.set_time_us(2500);
  CHECK(a.send(sent, kNoDeadline) == CanSendResult::kQueued);

  CanFrame got;
  std::uint64_t t_us = 0;
  CHECK_FALSE(a.receive(got, t_us));  // not to the sender
  for (InMemoryEndpoint* ep : {&b, &c}) {
    CHECK_TRUE(ep->receive(got, t_us));
    CHECK(got == sent);
    for (int i = 0; i < 8; ++i) UNSIGNED_LONGS_EQUAL(0x10 + i, got.data[i]);
    UNSIGNED_LONGLONGS_EQUAL(2500, t_us);
    CHECK_FALSE(ep->receive(got, t_us));
    UNSIGNED_LONGLONGS_EQUAL(1, ep->statistics().rx_frames);
  }
  UNSIGNED_LONGLONGS_EQUAL(1, a.statistics().tx_frames);
  UNSIGNED_LONGLONGS_EQUAL(1, bus.frames_transmitted());
}

TEST(InMemoryBus, FramesFromSeveralSendersArriveInSendOrder) {
  InMemoryEndpoint& a = bus.attach();
  InMemoryEndpoint& b = bus.attach();
  InMemoryEndpoint& listener = bus.attach();
  const std::uint32_t order[] = {0x101, 0x201, 0x102, 0x202, 0x103};
  for (std::uint32_t id : order) {
    InMemoryEndpoint& from = (id & 0x100) && !(id & 0x200) ? a : b;
    CHECK(from.send(frame(id, 1, 0), kNoDeadline) == CanSendResult::kQueued);
    clock.advance_us(10);
  }
  CanFrame got;
  std::uint64_t t_us = 0;
  std::uint64_t expected_t = 1000;
  for (std::uint32_t id : order) {
    CHECK_TRUE(listener.receive(got, t_us));
    UNSIGNED_LONGS_EQUAL(id, got.id);
    UNSIGNED_LONGLONGS_EQUAL(expected_t, t_us);
    expected_t += 10;
  }
  CHECK_FALSE(listener.receive(got, t_us));
  // a received b's frames and vice versa
  UNSIGNED_LONGS_EQUAL(2, a.queued());
  UNSIGNED_LONGS_EQUAL(3, b.queued());
}

TEST(InMemoryBus, FiltersDropUnconfiguredIds) {
  InMemoryEndpoint& master = bus.attach();
  InMemoryEndpoint& drive = bus.attach(16, {CanFilter::standard(0x201), CanFilter::standard(0x000)});
  for (std::uint32_t id : {0x200u, 0x201u, 0x202u, 0x000u, 0x281u}) master.send(frame(id, 2, 1), kNoDeadline);
  CanFrame ext = frame(0x201, 2, 1);
  ext.id = 0x201 | CanFrame::kExtendedFlag;  // same number, extended: not the standard filter's frame
  master.send(ext, kNoDeadline);
  CanFrame rtr = frame(0x201, 0, 0);
  rtr.id |= CanFrame::kRemoteFlag;
  master.send(rtr, kNoDeadline);

  CanFrame got;
  std::uint64_t t_us = 0;
  CHECK_TRUE(drive.receive(got, t_us));
  UNSIGNED_LONGS_EQUAL(0x201, got.id);
  CHECK_TRUE(drive.receive(got, t_us));
  UNSIGNED_LONGS_EQUAL(0x000, got.id);
  CHECK_FALSE(drive.receive(got, t_us));
  UNSIGNED_LONGLONGS_EQUAL(0, drive.statistics().rx_overflow);
}

TEST(InMemoryBus, MaskedFilterAcceptsARange) {
  InMemoryEndpoint& master = bus.attach();
  InMemoryEndpoint& tpdo1_listener = bus.attach(16);
  tpdo1_listener.set_filters({CanFilter::standard_masked(0x180, 0x780)});
  for (std::uint32_t id : {0x17Fu, 0x180u, 0x1FFu, 0x200u, 0x981u}) master.send(frame(id & 0x7FF, 0, 0), kNoDeadline);
  CanFrame got;
  std::uint64_t t_us = 0;
  CHECK_TRUE(tpdo1_listener.receive(got, t_us));
  UNSIGNED_LONGS_EQUAL(0x180, got.id);
  CHECK_TRUE(tpdo1_listener.receive(got, t_us));
  UNSIGNED_LONGS_EQUAL(0x1FF, got.id);
  CHECK_TRUE(tpdo1_listener.receive(got, t_us));  // 0x981 & 0x7FF = 0x181
  UNSIGNED_LONGS_EQUAL(0x181, got.id);
  CHECK_FALSE(tpdo1_listener.receive(got, t_us));
}

TEST(InMemoryBus, FullQueueDropsTheNewestAndCountsIt) {
  InMemoryEndpoint& a = bus.attach();
  InMemoryEndpoint& b = bus.attach(3);
  for (std::uint32_t id = 1; id <= 5; ++id) a.send(frame(id, 0, 0), kNoDeadline);
  UNSIGNED_LONGLONGS_EQUAL(2, b.statistics().rx_overflow);
  CanFrame got;
  std::uint64_t t_us = 0;
  for (std::uint32_t id = 1; id <= 3; ++id) {
    CHECK_TRUE(b.receive(got, t_us));
    UNSIGNED_LONGS_EQUAL(id, got.id);
  }
  CHECK_FALSE(b.receive(got, t_us));
  // The ring wraps: more frames than the capacity in total, never more than it at once.
  for (std::uint32_t round = 0; round < 4; ++round) {
    a.send(frame(0x10 + round, 0, 0), kNoDeadline);
    a.send(frame(0x20 + round, 0, 0), kNoDeadline);
    CHECK_TRUE(b.receive(got, t_us));
    UNSIGNED_LONGS_EQUAL(0x10 + round, got.id);
    CHECK_TRUE(b.receive(got, t_us));
    UNSIGNED_LONGS_EQUAL(0x20 + round, got.id);
  }
  UNSIGNED_LONGLONGS_EQUAL(2, b.statistics().rx_overflow);
  UNSIGNED_LONGLONGS_EQUAL(11, b.statistics().rx_frames);
}

TEST(InMemoryBus, ZeroCapacityEndpointCountsEverythingAsOverflow) {
  InMemoryEndpoint& a = bus.attach();
  InMemoryEndpoint& deaf = bus.attach(0);
  a.send(frame(1, 0, 0), kNoDeadline);
  CanFrame got;
  std::uint64_t t_us = 0;
  CHECK_FALSE(deaf.receive(got, t_us));
  UNSIGNED_LONGLONGS_EQUAL(1, deaf.statistics().rx_overflow);
}

TEST(InMemoryBus, PassedDeadlineDropsAndCounts) {
  InMemoryEndpoint& a = bus.attach();
  InMemoryEndpoint& b = bus.attach();
  clock.set_time_us(5000);
  CHECK(a.send(frame(0x1, 0, 0), 4999) == CanSendResult::kDeadlinePassed);
  CHECK(a.send(frame(0x2, 0, 0), 5000) == CanSendResult::kQueued);  // deadline == now: still in time
  UNSIGNED_LONGLONGS_EQUAL(1, a.statistics().tx_timed_out);
  UNSIGNED_LONGLONGS_EQUAL(1, a.statistics().tx_frames);
  CanFrame got;
  std::uint64_t t_us = 0;
  CHECK_TRUE(b.receive(got, t_us));
  UNSIGNED_LONGS_EQUAL(0x2, got.id);
  CHECK_FALSE(b.receive(got, t_us));
}

TEST(InMemoryBus, InvalidFramesAreRejected) {
  InMemoryEndpoint& a = bus.attach();
  InMemoryEndpoint& b = bus.attach();
  CanFrame too_long = frame(0x1, 0, 0);
  too_long.dlc = 9;
  CanFrame error = frame(0x2, 8, 0);
  error.id |= CanFrame::kErrorFlag;
  CHECK(a.send(too_long, kNoDeadline) == CanSendResult::kError);
  CHECK(a.send(error, kNoDeadline) == CanSendResult::kError);
  UNSIGNED_LONGLONGS_EQUAL(2, a.statistics().tx_rejected);
  UNSIGNED_LONGS_EQUAL(0, b.queued());
}

TEST(InMemoryBus, BusOffEndpointNeitherSendsNorReceives) {
  InMemoryEndpoint& a = bus.attach();
  InMemoryEndpoint& b = bus.attach();
  b.set_state(CanBusState::kBusOff);
  b.set_state(CanBusState::kBusOff);
  CHECK(b.state() == CanBusState::kBusOff);
  UNSIGNED_LONGLONGS_EQUAL(1, b.statistics().bus_off_count);
  CHECK(b.send(frame(1, 0, 0), kNoDeadline) == CanSendResult::kBusOff);
  UNSIGNED_LONGLONGS_EQUAL(1, b.statistics().tx_rejected);
  UNSIGNED_LONGS_EQUAL(0, a.queued());
  a.send(frame(2, 0, 0), kNoDeadline);
  UNSIGNED_LONGS_EQUAL(0, b.queued());
  b.set_state(CanBusState::kErrorActive);
  a.send(frame(3, 0, 0), kNoDeadline);
  UNSIGNED_LONGS_EQUAL(1, b.queued());
  b.set_state(CanBusState::kBusOff);
  UNSIGNED_LONGLONGS_EQUAL(2, b.statistics().bus_off_count);
}

TEST(InMemoryBus, WaitReceiveRunsTheHookOnlyWhenTheQueueIsEmpty) {
  InMemoryEndpoint& master = bus.attach();
  InMemoryEndpoint& drive = bus.attach();
  int hook_calls = 0;
  std::uint64_t hook_timeout = 0;
  bus.set_wait_hook([&](InMemoryEndpoint& waiter, std::uint64_t timeout_us) {
    ++hook_calls;
    hook_timeout = timeout_us;
    if (waiter.index() == master.index()) drive.send(frame(0x181, 1, 7), kNoDeadline);  // the drive answers
  });
  CHECK_TRUE(master.wait_receive(500));
  LONGS_EQUAL(1, hook_calls);
  UNSIGNED_LONGLONGS_EQUAL(500, hook_timeout);
  CHECK_TRUE(master.wait_receive(500));  // frame already queued: no hook call
  LONGS_EQUAL(1, hook_calls);
  CanFrame got;
  std::uint64_t t_us = 0;
  CHECK_TRUE(master.receive(got, t_us));
  UNSIGNED_LONGS_EQUAL(0x181, got.id);
  // drive waits: the hook sends nothing for it, so the wait fails without any time passing
  CHECK_FALSE(drive.wait_receive(1000));
  LONGS_EQUAL(2, hook_calls);
  UNSIGNED_LONGLONGS_EQUAL(1000, clock.now_us());
}

TEST(InMemoryBus, WaitReceiveWithoutHookJustReportsTheQueue) {
  InMemoryEndpoint& a = bus.attach();
  InMemoryEndpoint& b = bus.attach();
  CHECK_FALSE(b.wait_receive(0));
  a.send(frame(1, 0, 0), kNoDeadline);
  CHECK_TRUE(b.wait_receive(0));
}

TEST(InMemoryBus, TxHookSeesEveryFrameOnTheBusWithSenderAndTime) {
  InMemoryEndpoint& a = bus.attach();
  InMemoryEndpoint& b = bus.attach();
  struct Seen {
    std::uint32_t id;
    std::uint64_t t_us;
    std::size_t sender;
  };
  std::vector<Seen> seen;
  bus.set_tx_hook([&](const CanFrame& f, std::uint64_t t_us, std::size_t sender) { seen.push_back({f.id, t_us, sender}); });
  a.send(frame(0x80, 0, 0), kNoDeadline);  // SYNC
  clock.advance_us(600);
  b.send(frame(0x181, 8, 0), kNoDeadline);
  a.send(frame(0x81, 0, 0), 0);            // deadline passed: never on the bus
  UNSIGNED_LONGS_EQUAL(2, seen.size());
  UNSIGNED_LONGS_EQUAL(0x80, seen[0].id);
  UNSIGNED_LONGLONGS_EQUAL(1000, seen[0].t_us);
  UNSIGNED_LONGS_EQUAL(0, seen[0].sender);
  UNSIGNED_LONGS_EQUAL(0x181, seen[1].id);
  UNSIGNED_LONGLONGS_EQUAL(1600, seen[1].t_us);
  UNSIGNED_LONGS_EQUAL(1, seen[1].sender);
}

TEST(InMemoryBus, EndpointsKeepTheirAddressesAndIndices) {
  InMemoryEndpoint& first = bus.attach();
  for (int i = 0; i < 20; ++i) bus.attach();
  POINTERS_EQUAL(&first, &bus.endpoint(0));
  UNSIGNED_LONGS_EQUAL(21, bus.endpoint_count());
  UNSIGNED_LONGS_EQUAL(20, bus.endpoint(20).index());
}
