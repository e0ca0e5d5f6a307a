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
