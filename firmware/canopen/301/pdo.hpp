// CiA 301 PDO: mapping (0x1600+n RPDO / 0x1A00+n TPDO: sub 0 count, sub 1..8 entries
// index << 16 | sub << 8 | bit length), communication parameters (0x1400+n / 0x1800+n: sub 1
// COB-ID with bit 31 = invalid, sub 2 transmission type, sub 3 inhibit time, sub 5 event timer,
// sub 6 SYNC start value), the frame codec by a mapping (little-endian, entries packed from bit 0
// in mapping order), dummy entries (index 0x0002..0x0007, sub 0: skipped on receive, zero on
// transmit), and the SYNC-driven decisions of the device side (TPDO due on this SYNC? RPDO to be
// actuated now or at the next SYNC?).
#pragma once

#include <cstdint>

#include "canopen/301/object_dictionary.hpp"
#include "hal/can_frame.hpp"

namespace skid::canopen {

inline constexpr int kMaxPdoEntries = 8;
inline constexpr int kMaxPdoBits = 64;

/// Dummy-mapping data types (CiA 301 static data types usable as placeholders).
namespace dummy {
inline constexpr std::uint16_t kInteger8 = 0x0002;
inline constexpr std::uint16_t kInteger16 = 0x0003;
inline constexpr std::uint16_t kInteger32 = 0x0004;
inline constexpr std::uint16_t kUnsigned8 = 0x0005;
inline constexpr std::uint16_t kUnsigned16 = 0x0006;
inline constexpr std::uint16_t kUnsigned32 = 0x0007;
}  // namespace dummy

/// Bit length of a dummy type (0 if the index is not a dummy).
constexpr std::uint8_t dummy_bits(std::uint16_t index) {
  switch (index) {
    case dummy::kInteger8: case dummy::kUnsigned8: return 8;
    case dummy::kInteger16: case dummy::kUnsigned16: return 16;
    case dummy::kInteger32: case dummy::kUnsigned32: return 32;
    default: return 0;
  }
}

struct PdoMapEntry {
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  std::uint8_t bits = 0;

  constexpr std::uint32_t raw() const {
    return (static_cast<std::uint32_t>(index) << 16) | (static_cast<std::uint32_t>(sub) << 8) | bits;
  }
  static constexpr PdoMapEntry from_raw(std::uint32_t v) {
    return {static_cast<std::uint16_t>(v >> 16), static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v)};
  }
  constexpr bool is_dummy() const { return dummy_bits(index) != 0; }
  constexpr bool operator==(const PdoMapEntry&) const = default;
};

struct PdoMapping {
  std::uint8_t count = 0;
  PdoMapEntry entries[kMaxPdoEntries] = {};

  constexpr bool add(PdoMapEntry e) {
    if (count >= kMaxPdoEntries) return false;
    entries[count++] = e;
    return true;
  }
  int total_bits() const;
  /// Bytes on the wire: ceil(total_bits / 8).
  std::uint8_t dlc() const { return static_cast<std::uint8_t>((total_bits() + 7) / 8); }
  /// count <= 8, every entry 1..64 bits, total <= 64, dummy entries with their type's length.
  bool valid() const;
};

/// A valid mapping's place in the frame, computed once (a PDO as configured, or a mapping fixed at compile time):
/// the codec of every frame then neither validates the mapping again nor recounts its length. Entries are packed
/// from bit 0 in mapping order; a dummy entry has mask 0.
struct PdoLayout {
  std::uint8_t count = 0;
  std::uint8_t dlc = 0;  ///< ceil(total bits / 8)
  bool valid = false;    ///< false: the mapping was invalid (count 0, the codec refuses every frame)
  std::uint8_t offset[kMaxPdoEntries] = {};
  std::uint64_t mask[kMaxPdoEntries] = {};
};

/// The layout of mapping (valid == mapping.valid()).
constexpr PdoLayout pdo_layout(const PdoMapping& mapping) {
  PdoLayout l;
  if (mapping.count > kMaxPdoEntries) return l;
  int offset = 0;
  for (int i = 0; i < mapping.count; ++i) {
    const PdoMapEntry& e = mapping.entries[i];
    if (e.bits == 0 || e.bits > kMaxPdoBits) return PdoLayout{};
    if (e.is_dummy() && (e.sub != 0 || e.bits != dummy_bits(e.index))) return PdoLayout{};
    if (offset + e.bits > kMaxPdoBits) return PdoLayout{};
    l.offset[i] = static_cast<std::uint8_t>(offset);
    l.mask[i] = e.is_dummy() ? 0 : (e.bits >= 64 ? ~0ull : (1ull << e.bits) - 1ull);
    offset += e.bits;
  }
  l.count = mapping.count;
  l.dlc = static_cast<std::uint8_t>((offset + 7) / 8);
  l.valid = true;
  return l;
}

/// The codec by a layout: the same frames and values as encode_pdo / decode_pdo by its mapping.
bool encode_pdo(const PdoLayout& layout, const std::uint64_t* values, std::uint32_t cob_id, hal::CanFrame& out);
bool decode_pdo(const PdoLayout& layout, const hal::CanFrame& frame, std::uint64_t* values);

/// Raw values, one per mapping entry (the low `bits` bits are used; dummy entries ignored on encode).
bool encode_pdo(const PdoMapping& mapping, const std::uint64_t* values, std::uint32_t cob_id, hal::CanFrame& out);
/// False when the mapping is invalid or the frame is shorter than the mapping (CiA 301: a PDO with
/// fewer bytes than mapped is not processed; extra bytes are ignored). Dummy entries give 0.
bool decode_pdo(const PdoMapping& mapping, const hal::CanFrame& frame, std::uint64_t* values);

/// The same through an object dictionary: reads the mapped objects (TPDO) / writes them (RPDO,
/// dummy entries skipped). Mapped objects must be byte-sized (8/16/32 bits). Return 0 or an abort code.
SdoAbortCode encode_pdo_from_od(const PdoMapping& mapping, const ObjectDictionary& od, std::uint32_t cob_id,
                                hal::CanFrame& out);
SdoAbortCode decode_pdo_to_od(const PdoMapping& mapping, const hal::CanFrame& frame, ObjectDictionary& od);

/// Sign extension of a raw field of `bits` bits.
constexpr std::int64_t sign_extend(std::uint64_t raw, int bits) {
  if (bits <= 0 || bits >= 64) return static_cast<std::int64_t>(raw);
  const std::uint64_t m = 1ull << (bits - 1);
  raw &= (1ull << bits) - 1ull;
  return static_cast<std::int64_t>((raw ^ m) - m);
}

/// Transmission types (0x1400+n / 0x1800+n sub 2).
namespace transmission {
inline constexpr std::uint8_t kSynchronousAcyclic = 0;  ///< TPDO: at SYNC when an event occurred
inline constexpr std::uint8_t kSyncMax = 240;           ///< 1..240: every n-th SYNC
inline constexpr std::uint8_t kRtrSynchronous = 252;
inline constexpr std::uint8_t kRtrEvent = 253;
inline constexpr std::uint8_t kEventManufacturer = 254;
inline constexpr std::uint8_t kEventProfile = 255;
}  // namespace transmission

constexpr bool is_synchronous(std::uint8_t type) { return type <= transmission::kSyncMax; }
constexpr bool is_cyclic_synchronous(std::uint8_t type) { return type >= 1 && type <= transmission::kSyncMax; }
constexpr bool is_event_driven(std::uint8_t type) { return type >= transmission::kEventManufacturer; }
constexpr bool is_valid_rpdo_type(std::uint8_t type) { return is_synchronous(type) || is_event_driven(type); }
constexpr bool is_valid_tpdo_type(std::uint8_t type) { return is_synchronous(type) || type >= transmission::kRtrSynchronous; }

struct PdoCommParams {
  std::uint32_t cob_id = 0x80000000u;  ///< sub 1 incl. flag bits (default: invalid)
  std::uint8_t transmission_type = transmission::kEventProfile;
  std::uint16_t inhibit_time_100us = 0;  ///< sub 3
  std::uint16_t event_timer_ms = 0;      ///< sub 5
  std::uint8_t sync_start = 0;           ///< sub 6 (TPDO): 0 = not used, 1..240

  bool enabled() const { return (cob_id & 0x80000000u) == 0; }
  std::uint32_t can_id() const { return cob_id & 0x7FFu; }
};

/// Device side, TPDO with a synchronous transmission type: decides on each SYNC whether the PDO is
/// due. Types 1..240 without a SYNC start value (or with a SYNC that has no counter): due on the
/// n-th, 2n-th, ... SYNC after reset(). With start value s (1..240) and a counting SYNC: due on the
/// first SYNC whose counter equals s, then on every n-th SYNC after it (keeps counting across the
/// counter overflow; with overflow 240 and n dividing 240 the phase is the same in every round).
/// Type 0: due on a SYNC when an event is pending (acyclic synchronous). Other types: never.
class TpdoSyncScheduler {
 public:
  void configure(std::uint8_t transmission_type, std::uint8_t sync_start) {
    type_ = transmission_type;
    start_ = sync_start;
    reset();
  }
  void reset() {
    started_ = false;
    count_ = 0;
  }
  bool on_sync(bool has_counter, std::uint8_t counter, bool event_pending = false);

 private:
  std::uint8_t type_ = transmission::kEventProfile;
  std::uint8_t start_ = 0;
  bool started_ = false;
  std::uint8_t count_ = 0;  ///< SYNCs since the last transmission
};

/// Device side, RPDO: event-driven types (254/255) act on reception; synchronous types (0..240) act
/// at the next SYNC with the data of the last frame received before it (CiA 301).
class RpdoSyncLatch {
 public:
  void configure(std::uint8_t transmission_type) {
    type_ = transmission_type;
    pending_ = false;
  }
  /// Returns true when the frame is to be applied now; otherwise it is held for the next SYNC.
  bool on_frame(const hal::CanFrame& frame);
  /// Returns true (with the held frame) when a frame is to be applied at this SYNC.
  bool on_sync(hal::CanFrame& out);

 private:
  std::uint8_t type_ = transmission::kEventProfile;
  bool pending_ = false;
  hal::CanFrame held_;
};

/// Reads a PDO's communication and mapping parameters from a dictionary (comm_index 0x1400+n /
/// 0x1800+n, map_index 0x1600+n / 0x1A00+n). Absent subs keep their defaults; false when the
/// COB-ID or the mapping is missing or the mapping invalid.
bool read_pdo_config(const ObjectDictionary& od, std::uint16_t comm_index, std::uint16_t map_index,
                     PdoCommParams& comm, PdoMapping& mapping);

/// Device side: the CiA 301 rules for writing PDO parameters, as an OdWriteHook for OdTable.
///  - COB-ID (sub 1): changing the identifier of a valid PDO is refused (0x06090030); set bit 31 first.
///  - transmission type (sub 2): RPDO 0..240, 254, 255; TPDO 0..240, 252..255 (else 0x06090030).
///  - SYNC start value (sub 6): 0..240 (else 0x06090030), only while the PDO is invalid (0x08000022).
///  - mapping sub 0: only while the PDO is invalid (0x08000022); every entry must be a dummy or a
///    mappable object of that length (0x06040041); total <= 64 bits (0x06040042); <= 8 entries.
///  - mapping entries (sub 1..8): only while sub 0 is 0 (0x08000022).
class PdoConfigGuard final : public OdWriteHook {
 public:
  SdoAbortCode before_write(const OdTable& od, const OdEntry& entry, std::uint32_t value) override;
};

}  // namespace skid::canopen
