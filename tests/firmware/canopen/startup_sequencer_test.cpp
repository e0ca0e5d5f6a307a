// Start-up from power-on to operation enabled against emulated nodes built from this layer's own
// device side (SDO server over an OdTable with the PDO rules, CiA 402 device, NMT slave, TPDO on SYNC).
#include <cstdint>
#include <vector>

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

/// PDO rules plus what a drive without dummy mapping refuses.
struct DriveGuard final : OdWriteHook {
  PdoConfigGuard pdo;
  bool refuse_dummy = false;
  SdoAbortCode before_write(const OdTable& od, const OdEntry& entry, std::uint32_t value) override {
    const bool mapping = entry.index >= 0x1600 && entry.index <= 0x17FF && entry.sub >= 1;
    if (refuse_dummy && mapping && PdoMapEntry::from_raw(value).is_dummy()) return sdo_abort::kNotMappable;
    return pdo.before_write(od, entry, value);
  }
};

struct FakeDrive {
  static constexpr int kEntries = 64;
  OdEntry e[kEntries];
  int n = 0;
  OdTable od{e, 0};
  DriveGuard guard;
  SdoServer server{od, 1};
  Cia402Device dev;
  NmtState nmt = NmtState::kPreOperational;
  TpdoSyncScheduler tpdo1;
  bool responsive = true;
  int drop_requests = 0;  ///< SDO requests ignored before the server answers again (a lost frame each)
  std::vector<SdoFrame> requests;  ///< every SDO request the server received, in order

  void add(std::uint16_t i, std::uint8_t s, std::uint8_t size, OdAccess a, bool map, std::uint32_t v) {
    e[n++] = OdEntry{i, s, size, a, map, v};
  }
  /// Removes an object (the server then answers 0x06020000 / 0x06090011 for it).
  void remove(std::uint16_t i, std::uint8_t s) {
    for (int k = 0; k < n; ++k)
      if (e[k].index == i && e[k].sub == s) e[k].index = 0x2FFF;
  }
  void build(std::uint8_t node, std::uint32_t rated_mnm = 4500) {
    n = 0;
    add(0x1006, 0, 4, OdAccess::kReadWrite, false, 0);
    add(0x1007, 0, 4, OdAccess::kReadWrite, false, 0);
    add(0x1016, 1, 4, OdAccess::kReadWrite, false, 0);
    add(0x1017, 0, 2, OdAccess::kReadWrite, false, 0);
    add(0x1019, 0, 1, OdAccess::kReadWrite, false, 0);
    add(0x6007, 0, 2, OdAccess::kReadWrite, false, 1);
    add(0x6040, 0, 2, OdAccess::kReadWrite, true, 0);
    add(0x6041, 0, 2, OdAccess::kReadOnly, true, 0);
    add(0x6060, 0, 1, OdAccess::kReadWrite, false, 0);
    add(0x6064, 0, 4, OdAccess::kReadOnly, true, 0);
    add(0x606C, 0, 4, OdAccess::kReadOnly, true, 0);
    add(0x6071, 0, 2, OdAccess::kReadWrite, true, 0);
    add(0x6072, 0, 2, OdAccess::kReadWrite, false, 0);
    add(0x6076, 0, 4, OdAccess::kReadOnly, false, rated_mnm);
    add(0x6077, 0, 2, OdAccess::kReadOnly, true, 0);
    for (std::uint16_t c : {std::uint16_t{0x1400}, std::uint16_t{0x1401}, std::uint16_t{0x1800}, std::uint16_t{0x1801}}) {
      const bool t = c >= 0x1800;
      add(c, 1, 4, OdAccess::kReadWrite, false, 0x80000000u | ((t ? 0x180u : 0x200u) + node));
      add(c, 2, 1, OdAccess::kReadWrite, false, 255);
      if (t) add(c, 6, 1, OdAccess::kReadWrite, false, 0);
      if (!t) add(c, 5, 2, OdAccess::kReadWrite, false, 0);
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
  OdEntry loc_e[32];
  OdTable loc_od{loc_e, 0};
  SdoServer loc_server{loc_od, 16};
  PdoConfigGuard loc_guard;
  std::uint64_t now = 0;

  void setup() override {
    config.layout = layout;
    config.peak_torque_nm = 9.0;  // 2000 per mille of the fake drives' 4.5 N m
    config.target_deadline_ms = 10;
    for (int w = 0; w < 4; ++w) drive[w].build(layout.drive_node[w]);
    int k = 0;
    loc_e[k++] = {0x1017, 0, 2, OdAccess::kReadWrite, false, 0};  // no SYNC objects: all three are skipped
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
      SdoFrame req;
      if (decode_sdo_request(f, layout.drive_node[w], req) && req.kind != SdoFrameKind::kAbort) {
        if (drive[w].drop_requests > 0) {
          --drive[w].drop_requests;
          continue;
        }
        drive[w].requests.push_back(req);
      }
      if (drive[w].responsive) drive[w].server.on_frame(f, bus);
      int wheel = -1;
      std::uint16_t cw = 0;
      if (drive[w].nmt == NmtState::kOperational && decode_controlword_rpdo(layout, f, wheel, cw) && wheel == w)
        drive[w].dev.on_controlword(cw);
    }
    loc_server.on_frame(f, bus);
  }

  void run_until(StartupSequencer& seq, std::uint64_t until_us) {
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
  CHECK_TRUE(build_drive_script(config, 2, 2000, false, s));
  CHECK_EQUAL(40u, s.size());
  CHECK_EQUAL(0x6060, s.request(0).index);
  CHECK_EQUAL(10u, s.request(0).value);
  CHECK_EQUAL(0x6072, s.request(2).index);
  CHECK_EQUAL(2000u, s.request(2).value);
  // The master's heartbeat (node 127, 150 ms), the abort connection option (quick stop), the SYNC objects.
  CHECK_EQUAL(0x1016, s.request(3).index);
  CHECK_EQUAL(1, s.request(3).sub);
  CHECK_EQUAL((127u << 16) | 150u, s.request(3).value);
  CHECK_FALSE(s.request(3).optional);
  CHECK_EQUAL(0x6007, s.request(4).index);
  CHECK_EQUAL(3u, s.request(4).value);
  CHECK_FALSE(s.request(4).optional);
  const std::uint16_t sync_objects[] = {0x1006, 0x1019, 0x1006, 0x1007};
  const std::uint32_t sync_values[] = {0, 240, 2000, 2000};
  for (int i = 0; i < 4; ++i) {
    CHECK_EQUAL(sync_objects[i], s.request(5 + static_cast<std::size_t>(i)).index);
    CHECK_EQUAL(sync_values[i], s.request(5 + static_cast<std::size_t>(i)).value);
    CHECK_TRUE(s.request(5 + static_cast<std::size_t>(i)).optional);
  }
  // RPDO2 (targets) of wheel 3: dummy, dummy, 0x6071, dummy; its deadline (event timer) before it is valid.
  const std::size_t t = s.find(0x1401, 1);
  CHECK_EQUAL(0x80000200u, s.request(t).value);
  CHECK_EQUAL(0x00030010u, s.request(t + 2).value);
  CHECK_EQUAL(0x60710010u, s.request(t + 4).value);
  CHECK_EQUAL(0x00030010u, s.request(t + 5).value);
  CHECK_EQUAL(5, s.request(t + 8).sub);
  CHECK_EQUAL(10u, s.request(t + 8).value);
  CHECK_TRUE(s.request(t + 8).optional);
  CHECK_EQUAL(0x200u, s.request(t + 9).value);
  // TPDO2: type 4, SYNC start 3, then enabled
  const std::size_t last = s.size() - 1;
  CHECK_EQUAL(0x1801, s.request(last).index);
  CHECK_EQUAL(0x40000283u, s.request(last).value);
  CHECK_EQUAL(6, s.request(last - 1).sub);
  CHECK_EQUAL(3u, s.request(last - 1).value);
  CHECK_EQUAL(4u, s.request(last - 2).value);
  // Its own target RPDO instead: 0x300 + node, 0x6071 alone.
  CHECK_TRUE(build_drive_script(config, 2, 2000, true, s));
  const std::size_t o = s.find(0x1401, 1);
  CHECK_EQUAL(0x80000303u, s.request(o).value);
  CHECK_EQUAL(0x60710010u, s.request(o + 2).value);
  CHECK_EQUAL(1u, s.request(o + 3).value);
  CHECK_EQUAL(0x303u, s.request(o + 6).value);
}

TEST(Startup, ScriptBuildersReportAScriptTooSmallOrAValueTooLarge) {
  // 40 transfers per drive, 21 for the localization node: one fewer does not fit.
  SdoScript<40> drive_fits;
  SdoScript<39> drive_short;
  CHECK_TRUE(build_drive_script(config, 0, 2000, false, drive_fits));
  CHECK_FALSE(build_drive_script(config, 0, 2000, false, drive_short));
  CHECK_TRUE(drive_short.overflowed());
  SdoScript<21> loc_fits;
  SdoScript<20> loc_short;
  CHECK_TRUE(build_localization_script(config, loc_fits));
  CHECK_FALSE(build_localization_script(config, loc_short));
  CHECK(kStartupScriptCapacity >= 40);
  // 0x6072 is UNSIGNED16: 66000 does not fit, the script says which request.
  CHECK_FALSE(build_drive_script(config, 0, 66000, false, drive_fits));
  CHECK_TRUE(drive_fits.out_of_range());
  CHECK_EQUAL(0x6072, drive_fits.bad_request().index);
  CHECK_EQUAL(66000u, drive_fits.bad_request().value);
}

TEST(Startup, MaxTorqueIsPeakOverTheRatedTorqueTheDriveReports) {
  CHECK_EQUAL(4000u, max_torque_permille(100.0, 25.0));   // a 25 N m drive for a 100 N m peak
  CHECK_EQUAL(3333u, max_torque_permille(100.0, 30.0));
  CHECK_EQUAL(66000u, max_torque_permille(66.0, 1.0));    // beyond UNSIGNED16: the sequencer refuses it
  CHECK_EQUAL(kMaxTorqueWireOnly, max_torque_permille(0.0, 30.0));  // no limit but the wire's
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
  run_until(seq, 3000000);
  CHECK_FALSE(seq.failed());
  CHECK_TRUE(seq.operational());
  for (int w = 0; w < 4; ++w) {
    CHECK(drive[w].dev.state() == Cia402State::kOperationEnabled);
    CHECK_EQUAL(10u, drive[w].od.get(0x6060, 0));
    CHECK_EQUAL(100u, drive[w].od.get(0x1017, 0));
    CHECK_EQUAL(2000u, drive[w].od.get(0x6072, 0));
    CHECK_EQUAL((127u << 16) | 150u, drive[w].od.get(0x1016, 1));
    CHECK_EQUAL(3u, drive[w].od.get(0x6007, 0));
    CHECK_EQUAL(240u, drive[w].od.get(0x1019, 0));
    CHECK_EQUAL(2000u, drive[w].od.get(0x1006, 0));
    CHECK_EQUAL(2000u, drive[w].od.get(0x1007, 0));
    CHECK_EQUAL(10u, drive[w].od.get(0x1401, 5));
    CHECK_EQUAL(static_cast<std::uint32_t>(w + 1), drive[w].od.get(0x1801, 6));
    CHECK_EQUAL(0x200u, drive[w].od.get(0x1401, 1));
    DOUBLES_EQUAL(4.5, seq.rated_torque_nm(w), 1e-12);
    CHECK_EQUAL(2000u, seq.max_torque_permille(w));
    DOUBLES_EQUAL(9.0, seq.torque_limit_nm(w), 1e-12);
    // The rated torque is read first, before anything is written.
    CHECK(drive[w].requests.at(0).kind == SdoFrameKind::kUploadRequest);
    CHECK_EQUAL(0x6076, drive[w].requests.at(0).index);
  }
  CHECK_EQUAL(0, seq.own_target_mask());
  CHECK_EQUAL(0x40000190u, loc_od.get(0x1800, 1));
  CHECK_EQUAL(4u, loc_od.get(0x1A01, 0));
  // The localization node has none of the SYNC objects: each skipped and recorded, in order.
  CHECK_EQUAL(4u, seq.skipped_count());
  const std::uint16_t skipped[] = {0x1006, 0x1019, 0x1006, 0x1007};
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK_EQUAL(16, seq.skipped()[i].node);
    CHECK_EQUAL(skipped[i], seq.skipped()[i].index);
    CHECK_EQUAL(sdo_abort::kObjectDoesNotExist, seq.skipped()[i].abort_code);
  }
}

TEST(Startup, ADriveRatedDifferentlyGetsTheLimitOfTheIntendedPeak) {
  drive[1].build(layout.drive_node[1], 25000);  // 25 N m rated
  config.peak_torque_nm = 100.0;
  StartupSequencer seq(config);
  seq.start(now, bus);
  run_until(seq, 3000000);
  CHECK_TRUE(seq.operational());
  CHECK_EQUAL(4000u, drive[1].od.get(0x6072, 0));  // not 1000 x 100 / 30
  DOUBLES_EQUAL(100.0, seq.torque_limit_nm(1), 1e-9);
}

TEST(Startup, ALimitThatDoesNotFitUnsigned16FailsBeforeItIsWritten) {
  drive[0].build(layout.drive_node[0], 100);  // 0.1 N m rated: 1000 x 9 / 0.1 = 90000 per mille
  StartupSequencer seq(config);
  seq.start(now, bus);
  run_until(seq, 3000000);
  CHECK_TRUE(seq.failed());
  CHECK(seq.error().kind == StartupErrorKind::kMaxTorqueRange);
  CHECK_EQUAL(1, seq.error().node);
  CHECK_EQUAL(0x6072, seq.error().index);
  CHECK_EQUAL(90000u, seq.error().value);
  for (const SdoFrame& r : drive[0].requests) CHECK(r.index != 0x6072);
  CHECK_EQUAL(0u, drive[0].od.get(0x6072, 0));  // untouched
}

TEST(Startup, ARequiredObjectTheDriveLacksFailsNamingIt) {
  drive[2].remove(0x1016, 1);
  StartupSequencer seq(config);
  seq.start(now, bus);
  run_until(seq, 3000000);
  CHECK_TRUE(seq.failed());
  CHECK(seq.error().kind == StartupErrorKind::kObjectMissing);
  CHECK_EQUAL(3, seq.error().node);
  CHECK_EQUAL(0x1016, seq.error().index);
  CHECK_EQUAL(1, seq.error().sub);
  CHECK_EQUAL(sdo_abort::kObjectDoesNotExist, seq.error().abort_code);
}

TEST(Startup, OptionalObjectsTheDriveLacksAreSkipped) {
  drive[1].remove(0x1019, 0);
  drive[1].remove(0x1401, 5);
  StartupSequencer seq(config);
  seq.start(now, bus);
  run_until(seq, 3000000);
  CHECK_TRUE(seq.operational());
  CHECK_EQUAL(2u + 4u, seq.skipped_count());  // drive 2: 0x1019, the target deadline; then the localization node
  CHECK_EQUAL(2, seq.skipped()[0].node);
  CHECK_EQUAL(0x1019, seq.skipped()[0].index);
  CHECK_EQUAL(0x1401, seq.skipped()[1].index);
  CHECK_EQUAL(5, seq.skipped()[1].sub);
  CHECK_EQUAL(2000u, drive[1].od.get(0x1006, 0));  // the others were written
}

TEST(Startup, ADriveWithoutDummyMappingGetsItsOwnTargetRpdo) {
  drive[2].guard.refuse_dummy = true;
  StartupSequencer seq(config);
  seq.start(now, bus);
  run_until(seq, 3000000);
  CHECK_TRUE(seq.operational());
  CHECK_EQUAL(1u << 2, seq.own_target_mask());
  CHECK_EQUAL(0x303u, drive[2].od.get(0x1401, 1));
  CHECK_EQUAL(1u, drive[2].od.get(0x1601, 0));
  CHECK_EQUAL(0x60710010u, drive[2].od.get(0x1601, 1));
  CHECK_EQUAL(10u, drive[2].od.get(0x1401, 5));
  for (int w : {0, 1, 3}) {
    CHECK_EQUAL(0x200u, drive[w].od.get(0x1401, 1));
    CHECK_EQUAL(4u, drive[w].od.get(0x1601, 0));
  }
}

TEST(Startup, AnSdoRequestThatTimedOutIsSentAgain) {
  drive[0].drop_requests = 2;  // the first 0x6076 read and its first retry are lost
  StartupSequencer seq(config);
  seq.start(now, bus);
  run_until(seq, 3000000);
  CHECK_TRUE(seq.operational());
  CHECK_EQUAL(2u, seq.sdo_retries_used());
  // Without retries the same loss fails the start-up with the timeout.
  for (int w = 0; w < 4; ++w) drive[w].build(layout.drive_node[w]);
  drive[0].drop_requests = 1;
  config.sdo_retries = 0;
  StartupSequencer seq2(config);
  now += 1000;
  seq2.start(now, bus);
  run_until(seq2, now + 3000000);
  CHECK_TRUE(seq2.failed());
  CHECK(seq2.error().kind == StartupErrorKind::kSdoFailed);
  CHECK(seq2.error().sdo_status == SdoStatus::kTimeout);
  CHECK_EQUAL(0x6076, seq2.error().index);
}

TEST(Startup, MissingBootUpNamesTheNode) {
  drive[2].responsive = false;
  StartupSequencer seq(config);
  seq.start(now, bus);
  run_until(seq, 3000000);
  CHECK_TRUE(seq.failed());
  CHECK(seq.error().kind == StartupErrorKind::kBootUpTimeout);
  CHECK_EQUAL(3, seq.error().node);
}

TEST(Startup, SdoAbortNamesNodeObjectAndCode) {
  // Drive 2's 0x6060 is read-only: its server aborts the write with 0x06010002.
  for (int i = 0; i < drive[1].n; ++i)
    if (drive[1].e[i].index == 0x6060) drive[1].e[i].access = OdAccess::kReadOnly;
  StartupSequencer seq(config);
  seq.start(now, bus);
  run_until(seq, 3000000);
  CHECK_TRUE(seq.failed());
  CHECK(seq.error().kind == StartupErrorKind::kSdoFailed);
  CHECK_EQUAL(2, seq.error().node);
  CHECK_EQUAL(0x6060, seq.error().index);
  CHECK(seq.error().sdo_status == SdoStatus::kServerAbort);
  CHECK_EQUAL(sdo_abort::kReadOnly, seq.error().abort_code);
}

TEST(Startup, DriveStuckInFaultTimesOutWithItsState) {
  StartupSequencer seq(config);
  seq.start(now, bus);
  run_until(seq, 3000000);  // finishes (operational)
  CHECK_TRUE(seq.operational());
  StartupSequencer seq2(config);
  now += 1000;
  seq2.start(now, bus);
  deliver(seq2);
  drive[3].dev.raise_fault();
  drive[3].dev.fault_reaction_complete();  // fault stays present: reset refused
  run_until(seq2, now + 3000000);
  CHECK_TRUE(seq2.failed());
  CHECK(seq2.error().kind == StartupErrorKind::kEnableTimeout);
  CHECK_EQUAL(4, seq2.error().node);
  CHECK(seq2.error().drive_state == Cia402State::kFault);
}
