#include "canopen/301/object_dictionary.hpp"

namespace skid::canopen {

namespace {

constexpr std::uint32_t key(std::uint16_t index, std::uint8_t sub) {
  return (static_cast<std::uint32_t>(index) << 8) | sub;
}

}  // namespace

OdTable::OdTable(OdEntry* entries, std::size_t count) : entries_(entries), count_(count) {
  for (std::size_t i = 1; i < count_ && sorted_; ++i)
    sorted_ = key(entries_[i - 1].index, entries_[i - 1].sub) < key(entries_[i].index, entries_[i].sub);
  for (std::uint16_t& c : cache_) c = kNoPosition;
}

std::size_t OdTable::search(std::uint32_t k) const {
  if (!sorted_) {
    for (std::size_t i = 0; i < count_; ++i)
      if (key(entries_[i].index, entries_[i].sub) == k) return i;
    return count_;
  }
  std::size_t lo = 0, hi = count_;  // the first entry not below k is in [lo, hi]
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (key(entries_[mid].index, entries_[mid].sub) < k) lo = mid + 1;
    else hi = mid;
  }
  return lo < count_ && key(entries_[lo].index, entries_[lo].sub) == k ? lo : count_;
}

std::size_t OdTable::position(std::uint16_t index, std::uint8_t sub) const {
  const std::uint32_t k = key(index, sub);
  std::uint16_t& slot = cache_[static_cast<std::uint32_t>(k * 2654435761u) >> (32 - kCacheBits)];  // Fibonacci hash
  if (slot != kNoPosition && key(entries_[slot].index, entries_[slot].sub) == k) return slot;
  const std::size_t i = search(k);
  // only positions that fit the slot are cached; an unsorted table caches the first match, as it scans
  if (i < count_ && i < kNoPosition) slot = static_cast<std::uint16_t>(i);
  return i;
}

OdEntry* OdTable::find(std::uint16_t index, std::uint8_t sub) {
  const std::size_t i = position(index, sub);
  return i < count_ ? &entries_[i] : nullptr;
}

const OdEntry* OdTable::find(std::uint16_t index, std::uint8_t sub) const {
  const std::size_t i = position(index, sub);
  return i < count_ ? &entries_[i] : nullptr;
}

bool OdTable::has_index(std::uint16_t index) const {  // error paths only
  for (std::size_t i = 0; i < count_; ++i)
    if (entries_[i].index == index) return true;
  return false;
}

std::uint32_t OdTable::get(std::uint16_t index, std::uint8_t sub) const {
  const OdEntry* e = find(index, sub);
  return e != nullptr ? e->value : 0;
}

bool OdTable::set(std::uint16_t index, std::uint8_t sub, std::uint32_t value) {
  OdEntry* e = find(index, sub);
  if (e == nullptr) return false;
  assign(*e, value);
  return true;
}

SdoAbortCode OdTable::read(std::uint16_t index, std::uint8_t sub, std::uint32_t& value, std::uint8_t& size) const {
  const OdEntry* e = find(index, sub);
  if (e == nullptr) return has_index(index) ? sdo_abort::kSubIndexDoesNotExist : sdo_abort::kObjectDoesNotExist;
  if (e->access == OdAccess::kWriteOnly) return sdo_abort::kWriteOnly;
  value = e->value;
  size = e->size;
  return sdo_abort::kNone;
}

SdoAbortCode OdTable::write(std::uint16_t index, std::uint8_t sub, std::uint32_t value, std::uint8_t size) {
  OdEntry* e = find(index, sub);
  if (e == nullptr) return has_index(index) ? sdo_abort::kSubIndexDoesNotExist : sdo_abort::kObjectDoesNotExist;
  return write_entry(*e, value, size);
}

SdoAbortCode OdTable::write_entry(OdEntry& e, std::uint32_t value, std::uint8_t size) {
  if (e.access == OdAccess::kReadOnly) return sdo_abort::kReadOnly;
  if (size != 0 && size > e.size) return sdo_abort::kLengthTooHigh;
  if (size != 0 && size < e.size) return sdo_abort::kLengthTooLow;
  const std::uint32_t v = e.size < 4 ? value & ((1u << (8 * e.size)) - 1u) : value;
  if (hook_ != nullptr) {
    const SdoAbortCode veto = hook_->before_write(*this, e, v);
    if (veto != sdo_abort::kNone) return veto;
  }
  e.value = v;
  if (hook_ != nullptr) hook_->after_write(*this, e);
  return sdo_abort::kNone;
}

std::uint8_t OdTable::mappable_bits(std::uint16_t index, std::uint8_t sub) const {
  const OdEntry* e = find(index, sub);
  if (e == nullptr || !e->pdo_mappable) return 0;
  return static_cast<std::uint8_t>(8 * e->size);
}

}  // namespace skid::canopen
