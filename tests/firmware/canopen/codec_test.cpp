// NMT, heartbeat, SYNC and EMCY: codecs against hand-built frames, SYNC timing, heartbeat timeouts.
#include <cstdint>
#include <initializer_list>

#include "canopen/301/emcy.hpp"
#include "canopen/301/heartbeat_consumer.hpp"
#include "canopen/301/heartbeat_producer.hpp"
#include "canopen/301/nmt.hpp"
#include "canopen/301/sync.hpp"
#include "canopen/frame_sink.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid::canopen;
using skid::hal::CanFrame;

namespace {
CanFrame frame(std::uint32_t id, std::uint8_t dlc, std::initializer_list<std::uint8_t> bytes) {
  CanFrame f = CanFrame::standard(id, dlc);
  int i = 0;
  for (std::uint8_t b : bytes) f.data[i++] = b;
  return f;
}

/// Records the deadline of every frame; refuses every frame when `refuse` is set.
struct DeadlineLog final : FrameSink {
  std::uint64_t deadlines[8] = {};
  int n = 0;
  bool refuse = false;
  bool send(const CanFrame&, std::uint64_t tx_deadline_us) override {
    if (n < 8) deadlines[n++] = tx_deadline_us;
    return !refuse;
  }
};
}  // namespace

TEST_GROUP(Nmt){};

TEST(Nmt, CommandsEncodeAsCia301) {
  CHECK(encode_nmt(NmtCommand::kStart, 0) == frame(0x000, 2, {0x01, 0x00}));
  CHECK(encode_nmt(NmtCommand::kStop, 3) == frame(0x000, 2, {0x02, 0x03}));
  CHECK(encode_nmt(NmtCommand::kEnterPreOperational, 16) == frame(0x000, 2, {0x80, 0x10}));
  CHECK(encode_nmt(NmtCommand::kResetNode, 1) == frame(0x000, 2, {0x81, 0x01}));
  CHECK(encode_nmt(NmtCommand::kResetCommunication, 0) == frame(0x000, 2, {0x82, 0x00}));
}

TEST(Nmt, DecodeRejectsUnknownCommandAndWrongLength) {
  NmtRequest r;
  CHECK_TRUE(decode_nmt(frame(0x000, 2, {0x82, 0x04}), r));
  CHECK(r.command == NmtCommand::kResetCommunication);
  CHECK_EQUAL(4, r.node);
  CHECK_TRUE(r.addresses(4));
  CHECK_FALSE(r.addresses(5));
  CHECK_FALSE(decode_nmt(frame(0x000, 2, {0x03, 0x00}), r));
  CHECK_FALSE(decode_nmt(frame(0x000, 1, {0x01}), r));
  CHECK_FALSE(decode_nmt(frame(0x001, 2, {0x01, 0x00}), r));
}

TEST(Nmt, HeartbeatAndBootUpFrames) {
  CHECK(encode_boot_up(5) == frame(0x705, 1, {0x00}));
  CHECK(encode_heartbeat(16, NmtState::kPreOperational) == frame(0x710, 1, {0x7F}));
  CHECK(encode_heartbeat(1, NmtState::kOperational) == frame(0x701, 1, {0x05}));
  HeartbeatMessage m;
  CHECK_TRUE(decode_heartbeat(frame(0x704, 1, {0x04}), m));
  CHECK_EQUAL(4, m.node);
  CHECK(m.state == NmtState::kStopped);
  CHECK_TRUE(decode_heartbeat(frame(0x704, 1, {0x85}), m));  // toggle bit ignored
  CHECK(m.state == NmtState::kOperational);
  CHECK_FALSE(decode_heartbeat(frame(0x704, 1, {0x03}), m));
  CHECK_FALSE(decode_heartbeat(frame(0x700, 1, {0x05}), m));
}

TEST(Nmt, SlaveStateMachine) {
  bool boot = false;
  CHECK(nmt_next_state(NmtState::kOperational, NmtCommand::kResetCommunication, &boot) == NmtState::kPreOperational);
  CHECK_TRUE(boot);
  CHECK(nmt_next_state(NmtState::kPreOperational, NmtCommand::kStart, &boot) == NmtState::kOperational);
  CHECK_FALSE(boot);
  CHECK(nmt_next_state(NmtState::kOperational, NmtCommand::kStop, &boot) == NmtState::kStopped);
  CHECK(nmt_next_state(NmtState::kStopped, NmtCommand::kEnterPreOperational, &boot) == NmtState::kPreOperational);
}

TEST_GROUP(Sync){};

TEST(Sync, PeriodAndCounterLikeTheStandard) {
  SyncProducer p;
  SyncConfig c;
  c.period_us = 500;
  c.counter_overflow = 240;
  CHECK_TRUE(c.check().ok());
  p.configure(c);
  FrameBuffer<8> out;
  p.start(0);
  CHECK_EQUAL(0, p.process(499, out));
  CHECK_EQUAL(1, p.process(600, out));  // "advance to 600 us; expect one frame, id 0x80, counter 1"
  CHECK_EQUAL(1u, out.size());
  CHECK(out[0] == frame(0x080, 1, {1}));
  CHECK_EQUAL(0, p.process(999, out));
  CHECK_EQUAL(1, p.process(1000, out));
  CHECK(out[1] == frame(0x080, 1, {2}));
  CHECK_EQUAL(1500u, p.next_due_us());
}

TEST(Sync, CounterWrapsFromOverflowToOne) {
  SyncProducer p;
  SyncConfig c;
  c.period_us = 100;
  c.counter_overflow = 4;
  p.configure(c);
  p.start(0);
  FrameBuffer<16> out;
  for (std::uint64_t t = 100; t <= 600; t += 100) p.process(t, out);
  const std::uint8_t expect[] = {1, 2, 3, 4, 1, 2};
  CHECK_EQUAL(6u, out.size());
  for (int i = 0; i < 6; ++i) CHECK_EQUAL(expect[i], out[i].data[0]);
}

TEST(Sync, Overflow240WrapsAt240) {
  SyncProducer p;
  SyncConfig c;
  c.counter_overflow = 240;
  p.configure(c);
  FrameBuffer<250> out;
  for (int i = 0; i < 242; ++i) CHECK_TRUE(p.send_now(out, skid::hal::kNoTxDeadline));
  CHECK_EQUAL(240, out[239].data[0]);
  CHECK_EQUAL(1, out[240].data[0]);
  CHECK_EQUAL(2, out[241].data[0]);
}

TEST(Sync, NoCounterGivesEmptyFrameAndMissedPeriodsAreSkipped) {
  SyncProducer p;
  SyncConfig c;
  c.period_us = 1000;
  p.configure(c);
  p.start(0);
  FrameBuffer<4> out;
  CHECK_EQUAL(1, p.process(3500, out));
  CHECK(out[0] == CanFrame::standard(0x080, 0));
  CHECK_EQUAL(2u, p.missed());
  CHECK_EQUAL(4000u, p.next_due_us());
  SyncMessage m;
  CHECK_TRUE(decode_sync(out[0], 0x080, m));
  CHECK_FALSE(m.has_counter);
  CHECK_TRUE(decode_sync(frame(0x080, 1, {7}), 0x080, m));
  CHECK_EQUAL(7, m.counter);
  CHECK_FALSE(decode_sync(frame(0x080, 1, {0}), 0x080, m));
}

TEST(Sync, TransmitDeadlineIsTheNextGridTime) {
  // T = 1000 us from 0: the SYNC due at 1000 and sent at 1000 or 1700 must be out before 2000; sent at
  // 3500 (two periods skipped), before 4000. A refused SYNC still uses its slot and its counter.
  SyncProducer p;
  SyncConfig c;
  c.period_us = 1000;
  c.counter_overflow = 240;
  p.configure(c);
  p.start(0);
  DeadlineLog log;
  CHECK_EQUAL(1, p.process(1000, log));
  CHECK_EQUAL(1, p.process(2700, log));
  log.refuse = true;
  CHECK_EQUAL(1, p.process(5500, log));
  CHECK_EQUAL(3, log.n);
  CHECK_EQUAL(2000u, log.deadlines[0]);
  CHECK_EQUAL(3000u, log.deadlines[1]);
  CHECK_EQUAL(6000u, log.deadlines[2]);
  CHECK_EQUAL(3u, p.last_counter());
  CHECK_EQUAL(2u, p.missed());
}

TEST(Sync, ConfigCheckNamesField) {
  SyncConfig c;
  c.counter_overflow = 1;
  STRCMP_EQUAL("counter_overflow", c.check().field);
  c.counter_overflow = 241;
  STRCMP_EQUAL("counter_overflow", c.check().field);
}

TEST_GROUP(Heartbeat){};

TEST(Heartbeat, ProducerPeriod) {
  HeartbeatProducer p;
  p.configure(3, 100);
  p.start(0);
  FrameBuffer<4> out;
  CHECK_EQUAL(0, p.process(99999, NmtState::kOperational, out));
  CHECK_EQUAL(1, p.process(100000, NmtState::kOperational, out));
  CHECK(out[0] == frame(0x703, 1, {0x05}));
}

TEST(Heartbeat, ProducerSendsWithoutDeadlineAndDoesNotMakeUpMissedPeriods) {
  HeartbeatProducer p;
  p.configure(3, 100);
  p.start(0);
  DeadlineLog log;
  CHECK_EQUAL(1, p.process(100000, NmtState::kOperational, log));
  CHECK_EQUAL(1, p.process(350000, NmtState::kOperational, log));  // late: 200 ms missed, not made up
  CHECK_EQUAL(2, log.n);
  CHECK_EQUAL(skid::hal::kNoTxDeadline, log.deadlines[0]);
  CHECK_EQUAL(skid::hal::kNoTxDeadline, log.deadlines[1]);
  CHECK_EQUAL(400000u, p.next_due_us());
}

TEST(Heartbeat, ConsumerReportsBootUpStateChangeTimeoutAndResume) {
  HeartbeatConsumer<4> hc;
  CHECK_TRUE(hc.add_node(1, 250000));
  CHECK_TRUE(hc.add_node(16, 250000));
  HeartbeatEvent ev;
  HeartbeatEvent evs[4];
  CHECK_EQUAL(0, hc.check_timeouts(10000000, evs, 4));  // not monitored before the first heartbeat
  CHECK_TRUE(hc.on_frame(frame(0x701, 1, {0x00}), 1000, &ev));
  CHECK(ev.kind == HeartbeatEventKind::kBootUp);
  CHECK_TRUE(hc.boot_up_seen(1));
  CHECK_FALSE(hc.all_booted());
  CHECK_TRUE(hc.on_frame(frame(0x710, 1, {0x00}), 2000, &ev));
  CHECK_TRUE(hc.all_booted());
  CHECK_TRUE(hc.on_frame(frame(0x701, 1, {0x7F}), 100000, &ev));
  CHECK(ev.kind == HeartbeatEventKind::kStateChanged);
  CHECK(ev.previous == NmtState::kBootUp);
  CHECK_TRUE(hc.on_frame(frame(0x701, 1, {0x7F}), 200000, &ev));
  CHECK(ev.kind == HeartbeatEventKind::kNone);
  CHECK_FALSE(hc.on_frame(frame(0x702, 1, {0x7F}), 200000, &ev));  // not monitored
  // node 16: last at 2000 -> timed out after 252000; node 1: last at 200000 -> after 450000
  CHECK_EQUAL(0, hc.check_timeouts(252000, evs, 4));
  CHECK_EQUAL(1, hc.check_timeouts(252001, evs, 4));
  CHECK(evs[0].kind == HeartbeatEventKind::kTimeout);
  CHECK_EQUAL(16, evs[0].node);
  CHECK_EQUAL(0, hc.check_timeouts(300000, evs, 4));  // reported once
  CHECK_TRUE(hc.timed_out(16));
  CHECK_EQUAL(1, hc.check_timeouts(450001, evs, 4));
  CHECK_EQUAL(1, evs[0].node);
  CHECK_TRUE(hc.on_frame(frame(0x710, 1, {0x05}), 500000, &ev));
  CHECK(ev.kind == HeartbeatEventKind::kResumed);
  CHECK_FALSE(hc.timed_out(16));
  CHECK(hc.state(16) == NmtState::kOperational);
}

TEST(Heartbeat, CapacityIsFixed) {
  HeartbeatConsumer<2> hc;
  CHECK_TRUE(hc.add_node(1, 1));
  CHECK_TRUE(hc.add_node(2, 1));
  CHECK_FALSE(hc.add_node(3, 1));
  CHECK_FALSE(hc.add_node(0, 1));
}

TEST_GROUP(Emcy){};

TEST(Emcy, CodecAndLastPerNode) {
  EmcyMessage m;
  m.node = 2;
  m.error_code = 0x2310;  // continuous over-current
  m.error_register = 0x03;
  m.manufacturer[0] = 0xAA;
  m.manufacturer[4] = 0x55;
  CHECK(encode_emcy(m) == frame(0x082, 8, {0x10, 0x23, 0x03, 0xAA, 0, 0, 0, 0x55}));
  EmcyConsumer<4> ec;
  ec.add_node(2);
  CHECK_FALSE(ec.on_frame(frame(0x083, 8, {1, 0, 0, 0, 0, 0, 0, 0}), 5));  // not watched
  CHECK_FALSE(ec.on_frame(frame(0x080, 1, {1}), 5));                       // SYNC, not EMCY
  CHECK_TRUE(ec.on_frame(encode_emcy(m), 10));
  const EmcyRecord* r = ec.record(2);
  CHECK(r != nullptr);
  CHECK_EQUAL(0x2310, r->last.error_code);
  CHECK_EQUAL(0x03, r->last.error_register);
  CHECK_EQUAL(0x55, r->last.manufacturer[4]);
  CHECK_TRUE(r->error_active());
  CHECK_TRUE(ec.on_frame(frame(0x082, 8, {0, 0, 0, 0, 0, 0, 0, 0}), 20));  // error reset
  CHECK_FALSE(ec.record(2)->error_active());
  CHECK_EQUAL(2u, ec.record(2)->count);
}
