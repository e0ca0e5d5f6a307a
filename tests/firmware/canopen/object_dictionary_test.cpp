// OdTable's lookups: on entries in ascending (index, sub) order they are a binary search, on any other order a
// linear scan; both must find exactly the entry a brute-force scan finds (first match), for every key present
// and for absent keys between, before and after them, and read/write/mappable_bits must agree.
#include <cstdint>
#include <vector>

#include "canopen/301/object_dictionary.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid::canopen;

namespace {

std::vector<OdEntry> sorted_entries() {
  std::vector<OdEntry> e;
  const std::uint16_t indices[] = {0x1005, 0x1016, 0x1017, 0x1400, 0x1600, 0x1800, 0x1A00, 0x6040, 0x6041, 0x6064};
  std::uint32_t v = 1;
  for (std::uint16_t index : indices) {
    const int subs = index == 0x1600 || index == 0x1A00 ? 9 : (index < 0x2000 ? 2 : 1);
    for (int s = 0; s < subs; ++s)
      e.push_back({index, static_cast<std::uint8_t>(s), 4, OdAccess::kReadWrite, index >= 0x6000, v++});
  }
  return e;
}

const OdEntry* brute_force(const std::vector<OdEntry>& e, std::uint16_t index, std::uint8_t sub) {
  for (const OdEntry& x : e)
    if (x.index == index && x.sub == sub) return &x;
  return nullptr;
}

void check_all_keys(std::vector<OdEntry>& e) {
  OdTable od(e.data(), e.size());
  for (unsigned index = 0x1000; index <= 0x6070; ++index) {
    for (unsigned sub = 0; sub < 12; ++sub) {
      const auto i = static_cast<std::uint16_t>(index);
      const auto s = static_cast<std::uint8_t>(sub);
      const OdEntry* expected = brute_force(e, i, s);
      POINTERS_EQUAL(expected, od.find(i, s));
      UNSIGNED_LONGS_EQUAL(expected != nullptr ? expected->value : 0u, od.get(i, s));
      UNSIGNED_LONGS_EQUAL(expected != nullptr && expected->pdo_mappable ? 32u : 0u, od.mappable_bits(i, s));
    }
  }
}

}  // namespace

TEST_GROUP(OdTable){};

TEST(OdTable, ascending_entries_are_searched_in_halves_and_find_what_a_scan_finds) {
  std::vector<OdEntry> e = sorted_entries();
  CHECK_TRUE(OdTable(e.data(), e.size()).sorted());
  check_all_keys(e);
}

TEST(OdTable, entries_out_of_order_or_repeated_fall_back_to_the_scan_with_the_first_match) {
  std::vector<OdEntry> reversed = sorted_entries();
  std::vector<OdEntry> r(reversed.rbegin(), reversed.rend());
  CHECK_FALSE(OdTable(r.data(), r.size()).sorted());
  check_all_keys(r);

  std::vector<OdEntry> twice = sorted_entries();
  twice.insert(twice.begin() + 3, twice[3]);  // a repeated key: not strictly ascending
  twice[4].value = 999;
  OdTable od(twice.data(), twice.size());
  CHECK_FALSE(od.sorted());
  UNSIGNED_LONGS_EQUAL(twice[3].value, od.get(twice[3].index, twice[3].sub));
}

TEST(OdTable, read_and_write_reach_the_same_entry_and_name_absent_objects_and_sub_indices) {
  std::vector<OdEntry> e = sorted_entries();
  OdTable od(e.data(), e.size());
  CHECK_EQUAL(sdo_abort::kNone, od.write(0x1A00, 5, 0x60640020u, 4));
  std::uint32_t v = 0;
  std::uint8_t size = 0;
  CHECK_EQUAL(sdo_abort::kNone, od.read(0x1A00, 5, v, size));
  UNSIGNED_LONGS_EQUAL(0x60640020u, v);
  UNSIGNED_LONGS_EQUAL(0x60640020u, brute_force(e, 0x1A00, 5)->value);
  CHECK_EQUAL(sdo_abort::kSubIndexDoesNotExist, od.read(0x1A00, 9, v, size));
  CHECK_EQUAL(sdo_abort::kObjectDoesNotExist, od.read(0x1A01, 0, v, size));
  CHECK_EQUAL(sdo_abort::kObjectDoesNotExist, od.read(0x0FFF, 0, v, size));
  CHECK_EQUAL(sdo_abort::kObjectDoesNotExist, od.read(0xFFFF, 0xFF, v, size));
}

TEST(OdTable, an_empty_table_finds_nothing) {
  OdTable od(nullptr, 0);
  CHECK_TRUE(od.find(0x1000, 0) == nullptr);
  UNSIGNED_LONGS_EQUAL(0, od.get(0x1000, 0));
}

namespace {

/// Vetoes odd values at one object and counts what it saw (write and write_entry must call it alike).
struct OddVeto final : OdWriteHook {
  int before = 0, after = 0;
  SdoAbortCode before_write(const OdTable&, const OdEntry& e, std::uint32_t value) override {
    ++before;
    return e.index == 0x6040 && (value & 1u) != 0 ? sdo_abort::kValueRange : sdo_abort::kNone;
  }
  void after_write(OdTable&, const OdEntry&) override { ++after; }
};

}  // namespace

TEST(OdTable, write_entry_gives_the_result_and_the_value_of_write_for_every_access_size_and_hook_veto) {
  // two tables of the same entries with sizes 1..4 and every access; each write by key on one and by entry on the
  // other: the same abort code, the same stored value, the same hook calls
  std::vector<OdEntry> a;
  const OdAccess access[] = {OdAccess::kReadOnly, OdAccess::kWriteOnly, OdAccess::kReadWrite};
  std::uint16_t index = 0x6040;
  for (std::uint8_t size = 1; size <= 4; ++size)
    for (OdAccess acc : access) a.push_back({index++, 0, size, acc, true, 0});
  a[0].access = OdAccess::kReadWrite;  // 0x6040: the vetoed object
  std::vector<OdEntry> b = a;
  OdTable ta(a.data(), a.size()), tb(b.data(), b.size());
  OddVeto ha, hb;
  ta.set_hook(&ha);
  tb.set_hook(&hb);
  std::uint32_t v = 0x9E3779B9u;
  for (int trial = 0; trial < 2000; ++trial) {
    v = v * 1664525u + 1013904223u;
    const std::size_t i = (v >> 8) % a.size();
    const auto size = static_cast<std::uint8_t>((v >> 4) % 6);  // 0 (unstated), 1..4, and 5 (too long for any)
    const SdoAbortCode ra = ta.write(a[i].index, a[i].sub, v, size);
    const SdoAbortCode rb = tb.write_entry(*tb.find(b[i].index, b[i].sub), v, size);
    UNSIGNED_LONGS_EQUAL(ra, rb);
    UNSIGNED_LONGS_EQUAL(a[i].value, b[i].value);
  }
  CHECK_EQUAL(ha.before, hb.before);
  CHECK_EQUAL(ha.after, hb.after);
  CHECK(ha.after > 100);
  CHECK(ha.before > ha.after);  // the veto was exercised
}

TEST(OdTable, assign_cuts_the_value_to_the_entry_size_as_set_does) {
  for (std::uint8_t size = 1; size <= 4; ++size) {
    OdEntry e{0x2000, 1, size, OdAccess::kReadWrite, false, 0};
    OdEntry f = e;
    OdTable t(&f, 1);
    OdTable::assign(e, 0xA5C3F00Du);
    CHECK_TRUE(t.set(0x2000, 1, 0xA5C3F00Du));
    UNSIGNED_LONGS_EQUAL(f.value, e.value);
    UNSIGNED_LONGS_EQUAL(size == 4 ? 0xA5C3F00Du : 0xA5C3F00Du & ((1u << (8 * size)) - 1u), e.value);
  }
}
