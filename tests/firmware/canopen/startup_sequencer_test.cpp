// Start-up from power-on to operation enabled against emulated nodes built from this layer's own
// device side (SDO server over an OdTable with the PDO rules, CiA 402 device, NMT slave, TPDO on SYNC).
#include <cstdint>

#include "canopen/301/nmt.hpp"
#include "canopen/301/pdo.hpp"
#include "canopen/301/sdo_server.hpp"
#include "canopen/301/sync.hpp"
#include "canopen/402/cia402.hpp"
#include "canopen/frame_sink.hpp"
#include "canopen/robot_bus_layout.hpp"
#include "canopen/startup_sequencer.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid::canopen;
using skid::hal::CanFrame;

namespace {

struct FakeDrive {
  static constexpr int kEntries = 48;
  OdEntry e[kEntries];
  int n = 0;
  OdTable od{e, 0};
  PdoConfigGuard guard;
  SdoServer server{od, 1};
  Cia402Device dev;
  NmtState nmt = NmtState::kPreOperational;
  TpdoSyncScheduler tpdo1;
  bool responsive = true;

  void add(std::uint16_t i, std::uint8_t s, std::uint8_t size, OdAccess a, bool map, std::uint32_t v) {
    e[n++] = OdEntry{i, s, size, a, map, v};
  }
  void build(std::uint8_t node) {
    n = 0;
    add(0x1017, 0, 2, OdAccess::kReadWrite, false, 0);
    add(0x6040, 0, 2, OdAccess::kReadWrite, true, 0);
    add(0x6041, 0, 2, OdAccess::kReadOnly, true, 0);
    add(0x6060, 0, 1, OdAccess::kReadWrite, false, 0);
    add(0x6064, 0, 4, OdAccess::kReadOnly, true, 0);
    add(0x606C, 0, 4, OdAccess::kReadOnly, true, 0);
    add(0x6071, 0, 2, OdAccess::kReadWrite, true, 0);
    add(0x6072, 0, 2, OdAccess::kReadWrite, false, 0);
    add(0x6076, 0, 4, OdAccess::kReadOnly, false, 4500);
    add(0x6077, 0, 2, OdAccess::kReadOnly, true, 0);
    for (std::uint16_t c : {std::uint16_t{0x1400}, std::uint16_t{0x1401}, std::uint16_t{0x1800}, std::uint16_t{0x1801}}) {
      const bool t = c >= 0x1800;
      add(c, 1, 4, OdAccess::kReadWrite, false, 0x80000000u | ((t ? 0x180u : 0x200u) + node));
      add(c, 2, 1, OdAccess::kReadWrite, false, 255);
      if (t) add(c, 6, 1, OdAccess::kReadWrite, false, 0);
      const std::uint16_t m = static_cast<std::uint16_t>(c + 0x200);
      add(m, 0, 1, OdAccess::kReadWrite, false, 0);
      for (std::uint8_t s = 1; s <= 4; ++s) add(m, s, 4, OdAccess::kReadWrite, false, 0);
    }
    od = OdTable(e, static_cast<std::size_t>(n));
    od.set_hook(&guard);
    server.set_node(node);
  }
};

struct Bus final : FrameSink {
  FrameBuffer<64> pending;
  bool send(const CanFrame& f, std::uint64_t tx_deadline_us) override { return pending.send(f, tx_deadline_us); }
};

}  // namespace

TEST_GROUP(Startup) {
  RobotBusLayout layout;
  StartupConfig config;
  FakeDrive drive[4];
  Bus bus;  // frames waiting for delivery to everybody
  SyncProducer sync;
  std::uint8_t loc_nmt_boot = 0;
  OdEntry loc_e[24];
  OdTable loc_od{loc_e, 0};
  SdoServer loc_server{loc_od, 16};
  PdoConfigGuard loc_guard;
  std::uint64_t now = 0;

  void setup() override {
    config.layout = layout;
    for (int w = 0; w < 4; ++w) drive[w].build(layout.drive_node[w]);
    int k = 0;
    loc_e[k++] = {0x1017, 0, 2, OdAccess::kReadWrite, false, 0};
    for (std::uint8_t s = 1; s <= 2; ++s) loc_e[k++] = {0x2000, s, 4, OdAccess::kReadOnly, true, 0};
    for (std::uint8_t s = 1; s <= 4; ++s) loc_e[k++] = {0x2001, s, 2, OdAccess::kReadOnly, true, 0};
    for (std::uint16_t c : {std::uint16_t{0x1800}, std::uint16_t{0x1801}}) {
      loc_e[k++] = {c, 1, 4, OdAccess::kReadWrite, false, 0x80000000u};
      loc_e[k++] = {c, 2, 1, OdAccess::kReadWrite, false, 255};
      const std::uint16_t m = static_cast<std::uint16_t>(c + 0x200);
      loc_e[k++] = {m, 0, 1, OdAccess::kReadWrite, false, 0};
      for (std::uint8_t s = 1; s <= 4; ++s) loc_e[k++] = {m, s, 4, OdAccess::kReadWrite, false, 0};
    }
    loc_od = OdTable(loc_e, static_cast<std::size_t>(k));
    loc_od.set_hook(&loc_guard);
    SyncConfig sc;
    sc.period_us = 2000;
    sc.counter_overflow = 240;
    sync.configure(sc);
  }

  // Delivers every pending frame to the nodes and the master until the bus is quiet.
  void deliver(StartupSequencer& seq) {
    for (int round = 0; round < 20 && !bus.pending.empty(); ++round) {
      FrameBuffer<64> frames = {};
      for (const CanFrame& f : bus.pending) frames.send(f, skid::hal::kNoTxDeadline);
      bus.pending.clear();
      for (const CanFrame& f : frames) {
        node_side(f);
        seq.on_frame(f, now, bus);
      }
    }
  }

  void node_side(const CanFrame& f) {
    NmtRequest r;
    if (decode_nmt(f, r)) {
      for (int w = 0; w < 4; ++w) {
        if (!r.addresses(layout.drive_node[w]) || !drive[w].responsive) continue;
        bool boot = false;
        drive[w].nmt = nmt_next_state(drive[w].nmt, r.command, &boot);
        if (boot) {
          drive[w].dev.reset();
          drive[w].dev.power_up_complete();
          bus.send(encode_boot_up(layout.drive_node[w]), skid::hal::kNoTxDeadline);
        }
        if (drive[w].nmt == NmtState::kOperational) {
          PdoCommParams c;
          PdoMapping m;
          CHECK_TRUE(read_pdo_config(drive[w].od, 0x1800, 0x1A00, c, m));
          drive[w].tpdo1.configure(c.transmission_type, c.sync_start);
        }
      }
      if (r.addresses(16) && r.command == NmtCommand::kResetCommunication) bus.send(encode_boot_up(16), skid::hal::kNoTxDeadline);
      return;
    }
    SyncMessage sm;
    if (decode_sync(f, 0x080, sm)) {
      for (int w = 0; w < 4; ++w) {
        if (drive[w].nmt != NmtState::kOperational || !drive[w].tpdo1.on_sync(sm.has_counter, sm.counter)) continue;
        drive[w].od.set(0x6041, 0, drive[w].dev.statusword());
        PdoCommParams c;
        PdoMapping m;
        read_pdo_config(drive[w].od, 0x1800, 0x1A00, c, m);
        CanFrame out;
        CHECK_EQUAL(0u, encode_pdo_from_od(m, drive[w].od, c.can_id(), out));
        bus.send(out, skid::hal::kNoTxDeadline);
      }
      return;
    }
    for (int w = 0; w < 4; ++w) {
      if (drive[w].responsive) drive[w].server.on_frame(f, bus);
      int wheel = -1;
      std::uint16_t cw = 0;
      if (drive[w].nmt == NmtState::kOperational && decode_controlword_rpdo(layout, f, wheel, cw) && wheel == w)
        drive[w].dev.on_controlword(cw);
    }
    loc_server.on_frame(f, bus);
  }

  void run(StartupSequencer& seq, std::uint64_t until_us) {
    for (; now <= until_us && !seq.operational() && !seq.failed(); now += 1000) {
      if (seq.sync_required()) {
        if (!sync.running()) sync.start(now);
        sync.process(now, bus);
      }
      seq.process(now, bus);
      deliver(seq);
    }
  }
};

TEST(Startup, DriveScriptFollowsDisableRemapEnable) {
  SdoScript<kStartupScriptCapacity> s;
  CHECK_TRUE(build_drive_script(config, 2, s));
  CHECK_EQUAL(34u, s.size());
  CHECK_EQUAL(0x6060, s.request(0).index);
  CHECK_EQUAL(10u, s.request(0).value);
  CHECK(s.request(3).direction == SdoDirection::kRead);
  // RPDO2 (targets) of wheel 3: dummy, dummy, 0x6071, dummy
  CHECK_EQUAL(0x1401, s.request(10).index);
  CHECK_EQUAL(0x80000200u, s.request(10).value);
  CHECK_EQUAL(0x00030010u, s.request(12).value);
  CHECK_EQUAL(0x60710010u, s.request(14).value);
  CHECK_EQUAL(0x00030010u, s.request(15).value);
  // TPDO2: type 4, SYNC start 3, then enabled
  const std::size_t last = s.size() - 1;
  CHECK_EQUAL(0x1801, s.request(last).index);
  CHECK_EQUAL(0x40000283u, s.request(last).value);
  CHECK_EQUAL(6, s.request(last - 1).sub);
  CHECK_EQUAL(3u, s.request(last - 1).value);
  CHECK_EQUAL(4u, s.request(last - 2).value);
}

TEST(Startup, ScriptBuildersReportAScriptTooSmall) {
  // 34 transfers per drive, 17 for the localization node: one fewer does not fit.
  SdoScript<34> drive_fits;
  SdoScript<33> drive_short;
  CHECK_TRUE(build_drive_script(config, 0, drive_fits));
  CHECK_FALSE(build_drive_script(config, 0, drive_short));
  CHECK_TRUE(drive_short.overflowed());
  SdoScript<17> loc_fits;
  SdoScript<16> loc_short;
  CHECK_TRUE(build_localization_script(config, loc_fits));
  CHECK_FALSE(build_localization_script(config, loc_short));
  CHECK(kStartupScriptCapacity >= 34);
}

TEST(Startup, DriveStatuswordCountsOnlyFromTheEnablePhase) {
  StartupSequencer seq(config);
  FrameBuffer<4> out;
  seq.on_drive_statusword(0, 0x0040, now, out);  // idle
  seq.start(now, out);
  CHECK_EQUAL(1u, out.size());  // NMT reset communication
  seq.on_drive_statusword(0, 0x0040, now, out);  // waiting for boot-ups: no controlword yet
  seq.on_drive_statusword(-1, 0x0040, now, out);
  seq.on_drive_statusword(4, 0x0040, now, out);
  CHECK_EQUAL(1u, out.size());
  CHECK(seq.phase() == StartupPhase::kWaitBootUp);
}

TEST(Startup, PowerOnToOperationEnabled) {
  StartupSequencer seq(config);
  seq.start(now, bus);
  CHECK(bus.pending[0] == encode_nmt(NmtCommand::kResetCommunication, 0));
  run(seq, 3000000);
  CHECK_FALSE(seq.failed());
  CHECK_TRUE(seq.operational());
  for (int w = 0; w < 4; ++w) {
    CHECK(drive[w].dev.state() == Cia402State::kOperationEnabled);
    CHECK_EQUAL(10u, drive[w].od.get(0x6060, 0));
    CHECK_EQUAL(100u, drive[w].od.get(0x1017, 0));
    CHECK_EQUAL(static_cast<std::uint32_t>(w + 1), drive[w].od.get(0x1801, 6));
    CHECK_EQUAL(0x200u, drive[w].od.get(0x1401, 1));
    DOUBLES_EQUAL(4.5, seq.rated_torque_nm(w), 1e-12);
  }
  CHECK_EQUAL(0x40000190u, loc_od.get(0x1800, 1));
  CHECK_EQUAL(4u, loc_od.get(0x1A01, 0));
}

TEST(Startup, MissingBootUpNamesTheNode) {
  drive[2].responsive = false;
  StartupSequencer seq(config);
  seq.start(now, bus);
  run(seq, 3000000);
  CHECK_TRUE(seq.failed());
  CHECK(seq.error().kind == StartupErrorKind::kBootUpTimeout);
  CHECK_EQUAL(3, seq.error().node);
}

TEST(Startup, SdoAbortNamesNodeObjectAndCode) {
  // Drive 2 has no 0x6072: its server aborts with 0x06020000.
  for (int i = 0; i < drive[1].n; ++i)
    if (drive[1].e[i].index == 0x6072) drive[1].e[i].index = 0x2FFF;
  StartupSequencer seq(config);
  seq.start(now, bus);
  run(seq, 3000000);
  CHECK_TRUE(seq.failed());
  CHECK(seq.error().kind == StartupErrorKind::kSdoFailed);
  CHECK_EQUAL(2, seq.error().node);
  CHECK_EQUAL(0x6072, seq.error().index);
  CHECK(seq.error().sdo_status == SdoStatus::kServerAbort);
  CHECK_EQUAL(sdo_abort::kObjectDoesNotExist, seq.error().abort_code);
}

TEST(Startup, DriveStuckInFaultTimesOutWithItsState) {
  StartupSequencer seq(config);
  seq.start(now, bus);
  run(seq, 3000000);  // finishes (operational)
  CHECK_TRUE(seq.operational());
  StartupSequencer seq2(config);
  now += 1000;
  seq2.start(now, bus);
  deliver(seq2);
  drive[3].dev.raise_fault();
  drive[3].dev.fault_reaction_complete();  // fault stays present: reset refused
  run(seq2, now + 3000000);
  CHECK_TRUE(seq2.failed());
  CHECK(seq2.error().kind == StartupErrorKind::kEnableTimeout);
  CHECK_EQUAL(4, seq2.error().node);
  CHECK(seq2.error().drive_state == Cia402State::kFault);
}
