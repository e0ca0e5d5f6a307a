// PDO mapping codec, dummy entries, the shared target RPDO, SYNC-start staggering, RPDO latching.
#include <cstdint>

#include "canopen/301/pdo.hpp"
#include "canopen/robot_bus_layout.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid::canopen;
using skid::hal::CanFrame;

TEST_GROUP(Pdo){};

TEST(Pdo, MapEntryRawFormat) {
  CHECK_EQUAL(0x60710010u, (PdoMapEntry{0x6071, 0, 16}.raw()));
  CHECK_EQUAL(0x00030010u, (PdoMapEntry{dummy::kInteger16, 0, 16}.raw()));
  CHECK((PdoMapEntry::from_raw(0x20000220u) == PdoMapEntry{0x2000, 2, 32}));
}

TEST(Pdo, EncodeDecodeLittleEndianInMappingOrder) {
  const PdoMapping m = drive_tpdo1_mapping();
  const std::uint64_t v[3] = {0x0637, static_cast<std::uint64_t>(-2) & 0xFFFF, 0x12345678};
  CanFrame f;
  CHECK_TRUE(encode_pdo(m, v, 0x181, f));
  const std::uint8_t expect[8] = {0x37, 0x06, 0xFE, 0xFF, 0x78, 0x56, 0x34, 0x12};
  CHECK_EQUAL(8, f.dlc);
  MEMCMP_EQUAL(expect, f.data, 8);
  std::uint64_t back[8];
  CHECK_TRUE(decode_pdo(m, f, back));
  CHECK_EQUAL(-2, sign_extend(back[1], 16));
  CHECK_EQUAL(0x12345678u, back[2]);
  f.dlc = 7;
  CHECK_FALSE(decode_pdo(m, f, back));  // shorter than mapped: not processed
}

TEST(Pdo, SharedTargetFrameWithDummyEntries) {
  // Master's frame: wheel 1..4 = 100, -200, 300, -400 per mille.
  RobotBusLayout layout;
  const std::int16_t p[4] = {100, -200, 300, -400};
  const CanFrame f = encode_torque_targets_raw(layout, p);
  const std::uint8_t expect[8] = {0x64, 0x00, 0x38, 0xFF, 0x2C, 0x01, 0x70, 0xFE};
  CHECK_EQUAL(0x200u, f.id);
  MEMCMP_EQUAL(expect, f.data, 8);
  // Each drive's mapping takes its own slot only.
  for (int w = 0; w < 4; ++w) {
    const PdoMapping m = target_rpdo_mapping(w);
    CHECK_EQUAL(64, m.total_bits());
    std::uint64_t v[8];
    CHECK_TRUE(decode_pdo(m, f, v));
    for (int i = 0; i < 4; ++i) {
      CHECK_EQUAL(i == w, !m.entries[i].is_dummy());
      CHECK_EQUAL(i == w ? p[i] : 0, static_cast<int>(sign_extend(v[i], 16)));
    }
  }
}

TEST(Pdo, OdCodecSkipsDummies) {
  OdEntry e[] = {{0x6071, 0, 2, OdAccess::kReadWrite, true, 0}};
  OdTable od{e, 1};
  const std::uint8_t data[8] = {0x64, 0x00, 0x38, 0xFF, 0x2C, 0x01, 0x70, 0xFE};
  CanFrame f = CanFrame::standard(0x200, 8);
  for (int i = 0; i < 8; ++i) f.data[i] = data[i];
  CHECK_EQUAL(0u, decode_pdo_to_od(target_rpdo_mapping(2), f, od));
  CHECK_EQUAL(300u, od.get(0x6071, 0));
}

TEST(Pdo, StaggeredPositionWithSyncStart) {
  // Type 4 with start value = wheel 1..4: each SYNC counter k triggers exactly one wheel, also across
  // the wrap 240 -> 1.
  TpdoSyncScheduler s[4];
  for (int w = 0; w < 4; ++w) s[w].configure(4, static_cast<std::uint8_t>(w + 1));
  std::uint8_t counter = 0;
  for (int k = 0; k < 500; ++k) {
    counter = static_cast<std::uint8_t>(counter >= 240 ? 1 : counter + 1);
    int due = 0, which = -1;
    for (int w = 0; w < 4; ++w)
      if (s[w].on_sync(true, counter)) {
        ++due;
        which = w;
      }
    CHECK_EQUAL(1, due);
    CHECK_EQUAL((counter - 1) % 4, which);
  }
}

TEST(Pdo, SyncStartWaitsForTheCounterAndTypeOneIsEveryCycle) {
  TpdoSyncScheduler s;
  s.configure(4, 3);
  CHECK_FALSE(s.on_sync(true, 1));
  CHECK_FALSE(s.on_sync(true, 2));
  CHECK_TRUE(s.on_sync(true, 3));
  CHECK_FALSE(s.on_sync(true, 4));
  CHECK_FALSE(s.on_sync(true, 5));
  CHECK_FALSE(s.on_sync(true, 6));
  CHECK_TRUE(s.on_sync(true, 7));
  TpdoSyncScheduler every;
  every.configure(1, 0);
  for (int i = 0; i < 5; ++i) CHECK_TRUE(every.on_sync(true, static_cast<std::uint8_t>(i + 1)));
  TpdoSyncScheduler event;
  event.configure(255, 0);
  CHECK_FALSE(event.on_sync(true, 1));
  TpdoSyncScheduler acyclic;
  acyclic.configure(0, 0);
  CHECK_FALSE(acyclic.on_sync(true, 1, false));
  CHECK_TRUE(acyclic.on_sync(true, 2, true));
}

TEST(Pdo, RpdoActuatesOnReceptionOrAtNextSync) {
  CanFrame in = CanFrame::standard(0x200, 8), out;
  RpdoSyncLatch event;
  event.configure(255);
  CHECK_TRUE(event.on_frame(in));
  CHECK_FALSE(event.on_sync(out));
  RpdoSyncLatch sync;
  sync.configure(1);
  CHECK_FALSE(sync.on_frame(in));
  in.data[0] = 7;
  CHECK_FALSE(sync.on_frame(in));  // the last one before the SYNC counts
  CHECK_TRUE(sync.on_sync(out));
  CHECK_EQUAL(7, out.data[0]);
  CHECK_FALSE(sync.on_sync(out));
}

TEST(Pdo, ConfigGuardEnforcesDisableBeforeRemap) {
  OdEntry e[] = {
      {0x1800, 1, 4, OdAccess::kReadWrite, false, 0x40000181u},
      {0x1800, 2, 1, OdAccess::kReadWrite, false, 255},
      {0x1800, 6, 1, OdAccess::kReadWrite, false, 0},
      {0x1A00, 0, 1, OdAccess::kReadWrite, false, 1},
      {0x1A00, 1, 4, OdAccess::kReadWrite, false, 0x60410010u},
      {0x1A00, 2, 4, OdAccess::kReadWrite, false, 0},
      {0x6041, 0, 2, OdAccess::kReadOnly, true, 0},
      {0x6064, 0, 4, OdAccess::kReadOnly, true, 0},
      {0x1017, 0, 2, OdAccess::kReadWrite, false, 0},
  };
  OdTable od{e, sizeof(e) / sizeof(e[0])};
  PdoConfigGuard guard;
  od.set_hook(&guard);
  CHECK_EQUAL(sdo_abort::kDeviceState, od.write(0x1A00, 0, 0, 1));       // PDO valid
  CHECK_EQUAL(sdo_abort::kValueRange, od.write(0x1800, 1, 0x40000182u, 4));  // new id while valid
  CHECK_EQUAL(0u, od.write(0x1800, 1, 0xC0000181u, 4));
  CHECK_EQUAL(sdo_abort::kDeviceState, od.write(0x1A00, 1, 0x60640020u, 4));  // count not 0
  CHECK_EQUAL(0u, od.write(0x1A00, 0, 0, 1));
  CHECK_EQUAL(0u, od.write(0x1A00, 1, 0x60640010u, 4));  // wrong length, detected at count
  CHECK_EQUAL(sdo_abort::kNotMappable, od.write(0x1A00, 0, 1, 1));
  CHECK_EQUAL(0u, od.write(0x1A00, 1, 0x60640020u, 4));
  CHECK_EQUAL(0u, od.write(0x1A00, 0, 1, 1));
  CHECK_EQUAL(sdo_abort::kValueRange, od.write(0x1800, 2, 241, 1));
  CHECK_EQUAL(0u, od.write(0x1800, 6, 2, 1));
  CHECK_EQUAL(0u, od.write(0x1800, 1, 0x40000181u, 4));
  CHECK_EQUAL(sdo_abort::kDeviceState, od.write(0x1800, 6, 3, 1));
  PdoCommParams c;
  PdoMapping m;
  CHECK_TRUE(read_pdo_config(od, 0x1800, 0x1A00, c, m));
  CHECK_TRUE(c.enabled());
  CHECK_EQUAL(0x181u, c.can_id());
  CHECK_EQUAL(2, c.sync_start);
  CHECK_EQUAL(1, m.count);
  CHECK((m.entries[0] == PdoMapEntry{0x6064, 0, 32}));
}

namespace {

/// The CiA 301 packing bit by bit (entry k's bit j at payload bit offset_k + j, byte i = payload bits 8i..8i+7),
/// and the validity rules, written out independently of the codec.
struct ReferencePdo {
  bool valid = false;
  int bits = 0;
  std::uint8_t bytes[8] = {};
};

ReferencePdo reference_encode(const PdoMapping& m, const std::uint64_t* values) {
  ReferencePdo r;
  if (m.count > kMaxPdoEntries) return r;
  int offset = 0;
  for (int k = 0; k < m.count; ++k) {
    const PdoMapEntry& e = m.entries[k];
    const std::uint8_t dummy_len = e.index == 2 || e.index == 5 ? 8 : e.index == 3 || e.index == 6 ? 16
                                   : e.index == 4 || e.index == 7 ? 32 : 0;
    if (e.bits == 0 || e.bits > 64) return r;
    if (dummy_len != 0 && (e.sub != 0 || e.bits != dummy_len)) return r;
    for (int j = 0; j < e.bits; ++j) {
      const int at = offset + j;
      if (at >= 64) return r;
      const bool bit = dummy_len == 0 && ((values[k] >> j) & 1u) != 0;
      if (bit) r.bytes[at / 8] = static_cast<std::uint8_t>(r.bytes[at / 8] | (1u << (at % 8)));
    }
    offset += e.bits;
  }
  r.valid = true;
  r.bits = offset;
  return r;
}

std::uint64_t next(std::uint64_t& s) {  // splitmix64
  std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

TEST(Pdo, LayoutCodecMatchesTheBitwisePackingOnRandomMappings) {
  // random mappings of 0..9 entries (valid and not: zero or oversized lengths, bad dummies, > 64 bits), random
  // values: the layout and the mapping codec give the reference's frame, and decode returns each entry's bits
  std::uint64_t seed = 7;
  int valid_seen = 0, invalid_seen = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    PdoMapping m;
    m.count = static_cast<std::uint8_t>(next(seed) % 10);
    std::uint64_t values[kMaxPdoEntries] = {};
    for (int k = 0; k < kMaxPdoEntries; ++k) {
      const std::uint64_t r = next(seed);
      const std::uint16_t index = r % 4 == 0 ? static_cast<std::uint16_t>(2 + (r >> 8) % 6) : 0x6000;
      const std::uint8_t lengths[] = {1, 3, 8, 8, 16, 16, 32, 32, 7, 12, 64, 0, 65};
      const std::uint8_t bits = r % 4 == 0 && (r >> 16) % 8 != 0
                                    ? dummy_bits(index)
                                    : lengths[(r >> 20) % (sizeof lengths)];
      m.entries[k] = {index, static_cast<std::uint8_t>(r % 4 == 0 && (r >> 24) % 8 == 0 ? 1 : 0), bits};
      values[k] = next(seed);
    }
    const ReferencePdo ref = reference_encode(m, values);
    const PdoLayout layout = pdo_layout(m);
    CHECK_EQUAL(ref.valid, layout.valid);
    CHECK_EQUAL(ref.valid, m.valid());
    CanFrame a, b;
    CHECK_EQUAL(ref.valid, encode_pdo(layout, values, 0x181, a));
    CHECK_EQUAL(ref.valid, encode_pdo(m, values, 0x181, b));
    if (!ref.valid) {
      ++invalid_seen;
      continue;
    }
    ++valid_seen;
    const int dlc = (ref.bits + 7) / 8;
    CHECK_EQUAL(dlc, a.dlc);
    MEMCMP_EQUAL(ref.bytes, a.data, 8);
    CHECK_EQUAL(dlc, b.dlc);
    MEMCMP_EQUAL(ref.bytes, b.data, 8);
    std::uint64_t back[kMaxPdoEntries] = {};
    CHECK_TRUE(decode_pdo(layout, a, back));
    for (int k = 0; k < m.count; ++k) {
      const PdoMapEntry& e = m.entries[k];
      const std::uint64_t mask = e.bits >= 64 ? ~0ull : (1ull << e.bits) - 1ull;
      CHECK_EQUAL(e.is_dummy() ? 0u : values[k] & mask, back[k]);
    }
    if (dlc > 0) {  // a frame shorter than the mapping is refused
      CanFrame shorter = a;
      shorter.dlc = static_cast<std::uint8_t>(dlc - 1);
      CHECK_FALSE(decode_pdo(layout, shorter, back));
      CHECK_FALSE(decode_pdo(m, shorter, back));
    }
  }
  CHECK(valid_seen > 2000);
  CHECK(invalid_seen > 2000);
}
