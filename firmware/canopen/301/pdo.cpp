#include "canopen/301/pdo.hpp"

#include <bit>
#include <cstring>

#include "canopen/301/cob_id.hpp"

namespace skid::canopen {

int PdoMapping::total_bits() const {
  int bits = 0;
  for (int i = 0; i < count && i < kMaxPdoEntries; ++i) bits += entries[i].bits;
  return bits;
}

bool PdoMapping::valid() const { return pdo_layout(*this).valid; }

namespace {

// The 8 data bytes as one word, byte 0 least significant (CiA 301 numbers are little-endian): one load and,
// on a big-endian target, a byte swap.
std::uint64_t payload_of(const hal::CanFrame& f) {
  std::uint64_t p = 0;
  std::memcpy(&p, f.data, sizeof p);
  if constexpr (std::endian::native == std::endian::big) p = __builtin_bswap64(p);
  return p;
}

void set_payload(hal::CanFrame& f, std::uint64_t p) {
  if constexpr (std::endian::native == std::endian::big) p = __builtin_bswap64(p);
  std::memcpy(f.data, &p, sizeof p);
}

}  // namespace

bool encode_pdo(const PdoLayout& layout, const std::uint64_t* values, std::uint32_t cob, hal::CanFrame& out) {
  if (!layout.valid) return false;
  std::uint64_t payload = 0;
  for (int i = 0; i < layout.count; ++i) payload |= (values[i] & layout.mask[i]) << layout.offset[i];
  out = hal::CanFrame::standard(cob, layout.dlc);
  // the fields end within dlc bytes (pdo_layout), so the bytes beyond them come out 0
  set_payload(out, payload);
  return true;
}

bool decode_pdo(const PdoLayout& layout, const hal::CanFrame& frame, std::uint64_t* values) {
  if (!layout.valid || frame.dlc < layout.dlc || frame.dlc > 8) return false;
  std::uint64_t payload = payload_of(frame);
  if (frame.dlc < 8) payload &= (1ull << (8 * frame.dlc)) - 1ull;
  for (int i = 0; i < layout.count; ++i) values[i] = (payload >> layout.offset[i]) & layout.mask[i];
  return true;
}

bool encode_pdo(const PdoMapping& mapping, const std::uint64_t* values, std::uint32_t cob, hal::CanFrame& out) {
  return encode_pdo(pdo_layout(mapping), values, cob, out);
}

bool decode_pdo(const PdoMapping& mapping, const hal::CanFrame& frame, std::uint64_t* values) {
  return decode_pdo(pdo_layout(mapping), frame, values);
}

SdoAbortCode encode_pdo_from_od(const PdoMapping& mapping, const ObjectDictionary& od, std::uint32_t cob,
                                hal::CanFrame& out) {
  std::uint64_t values[kMaxPdoEntries] = {};
  for (int i = 0; i < mapping.count && i < kMaxPdoEntries; ++i) {
    const PdoMapEntry& e = mapping.entries[i];
    if (e.is_dummy()) continue;
    if (od.mappable_bits(e.index, e.sub) != e.bits) return sdo_abort::kNotMappable;
    std::uint32_t v = 0;
    std::uint8_t size = 0;
    const SdoAbortCode a = od.read(e.index, e.sub, v, size);
    if (a != sdo_abort::kNone) return a;
    values[i] = v;
  }
  return encode_pdo(mapping, values, cob, out) ? sdo_abort::kNone : sdo_abort::kPdoLengthExceeded;
}

SdoAbortCode decode_pdo_to_od(const PdoMapping& mapping, const hal::CanFrame& frame, ObjectDictionary& od) {
  std::uint64_t values[kMaxPdoEntries] = {};
  if (!decode_pdo(mapping, frame, values)) return sdo_abort::kPdoLengthExceeded;
  for (int i = 0; i < mapping.count; ++i) {
    const PdoMapEntry& e = mapping.entries[i];
    if (e.is_dummy()) continue;
    if (od.mappable_bits(e.index, e.sub) != e.bits || e.bits % 8 != 0) return sdo_abort::kNotMappable;
    const SdoAbortCode a = od.write(e.index, e.sub, static_cast<std::uint32_t>(values[i]),
                                    static_cast<std::uint8_t>(e.bits / 8));
    if (a != sdo_abort::kNone) return a;
  }
  return sdo_abort::kNone;
}

bool TpdoSyncScheduler::on_sync(bool has_counter, std::uint8_t counter, bool event_pending) {
  if (type_ == transmission::kSynchronousAcyclic) return event_pending;
  if (!is_cyclic_synchronous(type_)) return false;
  if (!started_) {
    if (start_ != 0 && has_counter) {
      if (counter != start_) return false;
      started_ = true;
      count_ = 0;
      return true;
    }
    started_ = true;
    count_ = 0;
  }
  ++count_;
  if (count_ >= type_) {
    count_ = 0;
    return true;
  }
  return false;
}

bool RpdoSyncLatch::on_frame(const hal::CanFrame& frame) {
  if (!is_synchronous(type_)) return true;
  held_ = frame;
  pending_ = true;
  return false;
}

bool RpdoSyncLatch::on_sync(hal::CanFrame& out) {
  if (!pending_) return false;
  out = held_;
  pending_ = false;
  return true;
}

bool read_pdo_config(const ObjectDictionary& od, std::uint16_t comm_index, std::uint16_t map_index,
                     PdoCommParams& comm, PdoMapping& mapping) {
  std::uint32_t v = 0;
  std::uint8_t size = 0;
  if (od.read(comm_index, 1, v, size) != sdo_abort::kNone) return false;
  comm = PdoCommParams{};
  comm.cob_id = v;
  if (od.read(comm_index, 2, v, size) == sdo_abort::kNone) comm.transmission_type = static_cast<std::uint8_t>(v);
  if (od.read(comm_index, 3, v, size) == sdo_abort::kNone) comm.inhibit_time_100us = static_cast<std::uint16_t>(v);
  if (od.read(comm_index, 5, v, size) == sdo_abort::kNone) comm.event_timer_ms = static_cast<std::uint16_t>(v);
  if (od.read(comm_index, 6, v, size) == sdo_abort::kNone) comm.sync_start = static_cast<std::uint8_t>(v);
  if (od.read(map_index, 0, v, size) != sdo_abort::kNone || v > kMaxPdoEntries) return false;
  mapping = PdoMapping{};
  const int n = static_cast<int>(v);
  for (int i = 1; i <= n; ++i) {
    if (od.read(map_index, static_cast<std::uint8_t>(i), v, size) != sdo_abort::kNone) return false;
    mapping.add(PdoMapEntry::from_raw(v));
  }
  return mapping.valid();
}

namespace {

bool is_rpdo_comm(std::uint16_t i) { return i >= 0x1400 && i <= 0x15FF; }
bool is_rpdo_map(std::uint16_t i) { return i >= 0x1600 && i <= 0x17FF; }
bool is_tpdo_comm(std::uint16_t i) { return i >= 0x1800 && i <= 0x19FF; }
bool is_tpdo_map(std::uint16_t i) { return i >= 0x1A00 && i <= 0x1BFF; }

bool pdo_valid(const OdTable& od, std::uint16_t comm_index) {
  const OdEntry* e = od.find(comm_index, 1);
  return e != nullptr && (e->value & cob_id_bits::kInvalid) == 0;
}

}  // namespace

SdoAbortCode PdoConfigGuard::before_write(const OdTable& od, const OdEntry& entry, std::uint32_t value) {
  const std::uint16_t idx = entry.index;
  if (is_rpdo_comm(idx) || is_tpdo_comm(idx)) {
    const bool valid_now = pdo_valid(od, idx);
    if (entry.sub == 1) {
      const bool stays_valid = (value & cob_id_bits::kInvalid) == 0;
      if (valid_now && stays_valid && (value & cob_id_bits::kIdMask) != (entry.value & cob_id_bits::kIdMask))
        return sdo_abort::kValueRange;
    } else if (entry.sub == 2) {
      const std::uint8_t t = static_cast<std::uint8_t>(value);
      if (value > 0xFF || (is_rpdo_comm(idx) ? !is_valid_rpdo_type(t) : !is_valid_tpdo_type(t)))
        return sdo_abort::kValueRange;
    } else if (entry.sub == 6) {
      if (value > transmission::kSyncMax) return sdo_abort::kValueRange;
      if (valid_now) return sdo_abort::kDeviceState;
    }
    return sdo_abort::kNone;
  }
  if (is_rpdo_map(idx) || is_tpdo_map(idx)) {
    const std::uint16_t comm = static_cast<std::uint16_t>(idx - 0x200);
    if (entry.sub == 0) {
      if (pdo_valid(od, comm)) return sdo_abort::kDeviceState;
      if (value > kMaxPdoEntries) return sdo_abort::kPdoLengthExceeded;
      int bits = 0;
      for (std::uint32_t i = 1; i <= value; ++i) {
        const OdEntry* m = od.find(idx, static_cast<std::uint8_t>(i));
        if (m == nullptr) return sdo_abort::kNotMappable;
        const PdoMapEntry me = PdoMapEntry::from_raw(m->value);
        const bool ok = me.is_dummy() ? (me.sub == 0 && me.bits == dummy_bits(me.index))
                                      : (me.bits != 0 && od.mappable_bits(me.index, me.sub) == me.bits);
        if (!ok) return sdo_abort::kNotMappable;
        bits += me.bits;
      }
      if (bits > kMaxPdoBits) return sdo_abort::kPdoLengthExceeded;
      return sdo_abort::kNone;
    }
    const OdEntry* count = od.find(idx, 0);
    if (count != nullptr && count->value != 0) return sdo_abort::kDeviceState;
    return sdo_abort::kNone;
  }
  return sdo_abort::kNone;
}

}  // namespace skid::canopen
