// The object-dictionary seam of the SDO server and of the PDO codec: read/write of values of 1..4
// bytes by (index, sub-index), answering with an SDO abort code (0 = success). OdTable implements it
// over a caller-owned array of entries (no heap); an optional OdWriteHook can veto or observe writes
// (the PDO configuration rules, the CiA 402 controlword).
#pragma once

#include <cstddef>
#include <cstdint>

#include "canopen/301/sdo.hpp"

namespace skid::canopen {

class ObjectDictionary {
 public:
  /// On success value holds the (zero-extended) value and size its length in bytes.
  virtual SdoAbortCode read(std::uint16_t index, std::uint8_t sub, std::uint32_t& value, std::uint8_t& size) const = 0;
  /// size 1..4, or 0 when the writer did not indicate it (then the entry's size is used).
  virtual SdoAbortCode write(std::uint16_t index, std::uint8_t sub, std::uint32_t value, std::uint8_t size) = 0;
  /// Whether the object exists and may be mapped into a PDO, and its length in bits (0 if not).
  virtual std::uint8_t mappable_bits(std::uint16_t index, std::uint8_t sub) const = 0;

 protected:
  ~ObjectDictionary() = default;
};

enum class OdAccess : std::uint8_t { kReadOnly, kWriteOnly, kReadWrite };

struct OdEntry {
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  std::uint8_t size = 4;  ///< bytes, 1..4
  OdAccess access = OdAccess::kReadWrite;
  bool pdo_mappable = false;
  std::uint32_t value = 0;  ///< zero-extended raw value
};

class OdTable;

/// Called by OdTable::write() after the access and length checks, before the value is stored.
class OdWriteHook {
 public:
  /// Returns 0 to accept the write, or the abort code to refuse it.
  virtual SdoAbortCode before_write(const OdTable& od, const OdEntry& entry, std::uint32_t value) = 0;
  /// Called once the value is stored.
  virtual void after_write(OdTable& /*od*/, const OdEntry& /*entry*/) {}

 protected:
  ~OdWriteHook() = default;
};

/// Lookups are a binary search when the entries are in strictly ascending (index, sub) order (checked once at
/// construction), else a linear scan (the first match); either finds the same entry. A direct-mapped cache of the
/// last positions found (256 slots: the 20-odd objects a node touches every cycle rarely share one) answers the
/// repeated lookups of the application and the timers (one table per node; the cache makes concurrent lookups on
/// one table from several threads unsafe). Entry pointers stay valid as long as the caller's array does.
class OdTable final : public ObjectDictionary {
 public:
  OdTable(OdEntry* entries, std::size_t count);

  void set_hook(OdWriteHook* hook) { hook_ = hook; }

  SdoAbortCode read(std::uint16_t index, std::uint8_t sub, std::uint32_t& value, std::uint8_t& size) const override;
  SdoAbortCode write(std::uint16_t index, std::uint8_t sub, std::uint32_t value, std::uint8_t size) override;
  /// write() on an entry of this table found before (a PDO's mapped object, bound when the PDO is configured):
  /// the access and length checks and the hook, without the lookup; the same result as
  /// write(entry.index, entry.sub, value, size).
  SdoAbortCode write_entry(OdEntry& entry, std::uint32_t value, std::uint8_t size);
  std::uint8_t mappable_bits(std::uint16_t index, std::uint8_t sub) const override;

  /// Local (device-side) access without access rights or hook: the application's view.
  OdEntry* find(std::uint16_t index, std::uint8_t sub);
  const OdEntry* find(std::uint16_t index, std::uint8_t sub) const;
  std::uint32_t get(std::uint16_t index, std::uint8_t sub) const;  ///< 0 when absent
  bool set(std::uint16_t index, std::uint8_t sub, std::uint32_t value);  ///< false when absent
  /// set() on an entry found before: the value cut to the entry's size.
  static void assign(OdEntry& entry, std::uint32_t value) {
    entry.value = entry.size < 4 ? value & ((1u << (8 * entry.size)) - 1u) : value;
  }
  bool has_index(std::uint16_t index) const;
  /// Whether lookups are a binary search (entries in strictly ascending (index, sub) order).
  bool sorted() const { return sorted_; }

 private:
  std::size_t position(std::uint16_t index, std::uint8_t sub) const;  ///< count_ when absent
  std::size_t search(std::uint32_t key) const;                        ///< count_ when absent

  static constexpr unsigned kCacheBits = 8;
  static constexpr std::size_t kCacheSlots = std::size_t{1} << kCacheBits;
  static constexpr std::uint16_t kNoPosition = 0xFFFF;

  OdEntry* entries_;
  std::size_t count_;
  bool sorted_ = true;
  mutable std::uint16_t cache_[kCacheSlots];  ///< entry positions by key hash, kNoPosition when empty
  OdWriteHook* hook_ = nullptr;
};

}  // namespace skid::canopen
