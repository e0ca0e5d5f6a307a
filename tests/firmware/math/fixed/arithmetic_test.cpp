// Q31.32 arithmetic against exact integer references: products and quotients from the compiler's 128-bit
// integers (or long double), saturation exactly where the true result leaves the range, and no undefined
// behaviour at any operand (the host-asan preset runs these with UBSan).
#include <cmath>
#include <cstdint>
#include <limits>

#include "math/fixed/q31_32.hpp"
#include "support.hpp"

#include <CppUTest/TestHarness.h>

using skid::math::ArithmeticEvents;
using skid::math::ArithmeticScope;
using skid::test::Q;
using skid::test::Random;

namespace {

constexpr std::int64_t kMax = Q::kMaxRaw;

#if defined(__SIZEOF_INT128__)
__extension__ using I128 = __int128;

/// round(a b / 2^32), ties away from zero, saturated: the independent reference.
std::int64_t reference_mul(std::int64_t a, std::int64_t b, bool& saturated) {
  const I128 p = static_cast<I128>(a) * b;
  const I128 mag = p < 0 ? -p : p;
  I128 q = (mag + (I128{1} << 31)) >> 32;
  saturated = q > kMax;
  if (saturated) q = kMax;
  return static_cast<std::int64_t>(p < 0 ? -q : q);
}

std::int64_t reference_div(std::int64_t a, std::int64_t b, bool& saturated) {
  const I128 n = static_cast<I128>(a) * (I128{1} << 32);
  const I128 mn = n < 0 ? -n : n;
  const I128 mb = b < 0 ? -static_cast<I128>(b) : b;
  I128 q = mn / mb;
  if (2 * (mn % mb) >= mb) ++q;
  saturated = q > kMax;
  if (saturated) q = kMax;
  return static_cast<std::int64_t>(((a < 0) != (b < 0)) ? -q : q);
}
#endif

std::int64_t edge_value(int i) {
  static const std::int64_t kEdges[] = {0,          1,          -1,          2,           Q::kOneRaw,  -Q::kOneRaw,
                                        kMax,       -kMax,      kMax - 1,    -kMax + 1,   1LL << 31,   -(1LL << 31),
                                        1LL << 32,  (1LL << 47) + 12345,     -(1LL << 47), 3037000499LL, 1LL << 62,
                                        -(1LL << 62), 0x7FFFFFFFLL, -0x80000000LL};
  return kEdges[i];
}
constexpr int kEdgeCount = 20;

}  // namespace

TEST_GROUP(FixedArithmetic) {
  ArithmeticEvents events;
};

TEST(FixedArithmetic, ConversionsRoundToNearestAndSaturate) {
  ArithmeticScope<Q> scope(events);
  LONGS_EQUAL(0, Q(0.0).raw());
  CHECK(Q(1.5).raw() == 3 * (Q::kOneRaw / 2));
  CHECK(Q(-2).raw() == -2 * Q::kOneRaw);
  // 2^-33 is half an LSB: ties away from zero.
  CHECK(Q(std::ldexp(1.0, -33)).raw() == 1);
  CHECK(Q(-std::ldexp(1.0, -33)).raw() == -1);
  CHECK(Q(std::ldexp(1.0, -34)).raw() == 0);
  CHECK(Q(0.1).raw() == 429496730);  // 0.1 * 2^32 = 429496729.6
  LONGS_EQUAL(0, events.total());
  // The largest double below 2^31 converts; 2^31 and beyond saturate, as do the infinities.
  CHECK(Q(2147483647.9999997).raw() > 0);
  LONGS_EQUAL(0, events.saturations);
  CHECK(Q(2147483648.0).raw() == kMax);
  CHECK(Q(-1e300).raw() == -kMax);
  CHECK(Q(std::numeric_limits<double>::infinity()).raw() == kMax);
  CHECK(Q(2147483648LL).raw() == kMax);
  CHECK(Q(std::numeric_limits<int>::min()).raw() == -kMax);
  LONGS_EQUAL(5, events.saturations);
  CHECK(Q(std::numeric_limits<double>::quiet_NaN()).raw() == 0);
  LONGS_EQUAL(1, events.domain_errors);
  // Back to double and int.
  DOUBLES_EQUAL(-2.25, static_cast<double>(Q(-2.25)), 0.0);
  LONGS_EQUAL(-2, static_cast<int>(Q(-2.75)));
  LONGS_EQUAL(2, static_cast<int>(Q(2.75)));
  LONGS_EQUAL(std::numeric_limits<int>::max(), static_cast<int>(Q::max()));
  // The raw word outside the symmetric range.
  CHECK(Q::from_raw(std::numeric_limits<std::int64_t>::min()).raw() == -kMax);
  LONGS_EQUAL(6, events.saturations);
}

TEST(FixedArithmetic, AdditionSaturatesExactlyAtTheRange) {
  ArithmeticScope<Q> scope(events);
  CHECK((Q::from_raw(kMax - 5) + Q::from_raw(5)).raw() == kMax);
  CHECK((Q::from_raw(-kMax + 5) - Q::from_raw(5)).raw() == -kMax);
  LONGS_EQUAL(0, events.saturations);
  CHECK((Q::from_raw(kMax - 5) + Q::from_raw(6)).raw() == kMax);
  CHECK((Q::from_raw(-kMax) - Q::from_raw(1)).raw() == -kMax);  // the raw INT64_MIN is not produced
  CHECK((Q::max() + Q::max()).raw() == kMax);
  CHECK((Q::lowest() + Q::lowest()).raw() == -kMax);
  CHECK((Q::max() - Q::lowest()).raw() == kMax);
  CHECK((Q::lowest() - Q::max()).raw() == -kMax);
  LONGS_EQUAL(6, events.saturations);
  CHECK((-Q::lowest()).raw() == kMax);
  CHECK(skid::math::fixed::abs(Q::lowest()).raw() == kMax);
  LONGS_EQUAL(6, events.saturations);
}

#if defined(__SIZEOF_INT128__)
TEST(FixedArithmetic, ProductsMatchThe128BitReference) {
  ArithmeticScope<Q> scope(events);
  Random rnd(1);
  std::uint32_t expected_saturations = 0;
  auto check = [&](std::int64_t a, std::int64_t b) {
    bool sat = false;
    const std::int64_t want = reference_mul(a, b, sat);
    const Q got = Q::from_raw(a) * Q::from_raw(b);
    if (got.raw() != want) FAIL("product differs from the 128-bit reference");
    expected_saturations += sat ? 1u : 0u;
  };
  for (int i = 0; i < kEdgeCount; ++i) {
    for (int j = 0; j < kEdgeCount; ++j) check(edge_value(i), edge_value(j));
  }
  for (int k = 0; k < 200000; ++k) check(rnd.raw_log_uniform(), rnd.raw_log_uniform());
  LONGS_EQUAL(expected_saturations, events.saturations);
  CHECK(expected_saturations > 1000);  // the random operands do reach beyond the range
  // Ties: 2^-32 * 0.5 = 2^-33 rounds away from zero, to +-1 LSB.
  CHECK((Q::from_raw(1) * Q(0.5)).raw() == 1);
  CHECK((Q::from_raw(-1) * Q(0.5)).raw() == -1);
  CHECK((Q::from_raw(1) * Q(0.25)).raw() == 0);
}

TEST(FixedArithmetic, QuotientsMatchThe128BitReference) {
  ArithmeticScope<Q> scope(events);
  Random rnd(2);
  std::uint32_t expected_saturations = 0;
  auto check = [&](std::int64_t a, std::int64_t b) {
    if (b == 0) return;
    bool sat = false;
    const std::int64_t want = reference_div(a, b, sat);
    const Q got = Q::from_raw(a) / Q::from_raw(b);
    if (got.raw() != want) FAIL("quotient differs from the 128-bit reference");
    expected_saturations += sat ? 1u : 0u;
  };
  for (int i = 0; i < kEdgeCount; ++i) {
    for (int j = 0; j < kEdgeCount; ++j) check(edge_value(i), edge_value(j));
  }
  for (int k = 0; k < 200000; ++k) check(rnd.raw_log_uniform(), rnd.raw_log_uniform());
  LONGS_EQUAL(expected_saturations, events.saturations);
  CHECK(expected_saturations > 1000);
  LONGS_EQUAL(0, events.divisions_by_zero);
}
#endif

TEST(FixedArithmetic, DivisionByZeroGivesTheSignedMaximumAndIsCounted) {
  ArithmeticScope<Q> scope(events);
  CHECK((Q(3) / Q(0)).raw() == kMax);
  CHECK((Q(-3) / Q(0)).raw() == -kMax);
  CHECK((Q(0) / Q(0)).raw() == 0);
  LONGS_EQUAL(3, events.divisions_by_zero);
  LONGS_EQUAL(0, events.saturations);
  // Exact quotients.
  CHECK(Q(1) / Q(4) == Q(0.25));
  CHECK(Q(-7) / Q(2) == Q(-3.5));
  CHECK(Q(1) / Q::from_raw(1) == Q::max());  // 2^32 / 2^-32 = 2^64: saturated
  LONGS_EQUAL(1, events.saturations);
}

TEST(FixedArithmetic, FloorIsExactAndSaturatesOnlyBelowTheLowestInteger) {
  ArithmeticScope<Q> scope(events);
  using skid::math::fixed::floor;
  CHECK(floor(Q(2.5)) == Q(2));
  CHECK(floor(Q(-2.5)) == Q(-3));
  CHECK(floor(Q(-3)) == Q(-3));
  CHECK(floor(Q::from_raw(-1)) == Q(-1));
  CHECK(floor(Q::max()) == Q::from_raw(kMax & ~(Q::kOneRaw - 1)));
  LONGS_EQUAL(0, events.saturations);
  CHECK(floor(Q::lowest()) == Q::lowest());  // -2^31 + 2^-32: its floor -2^31 is not representable
  LONGS_EQUAL(1, events.saturations);
}

TEST(FixedArithmetic, ConstantExpressionsNeedNoRuntime) {
  constexpr Q a = Q(0.75) * Q(4) + Q(1) - Q(-0.5);
  static_assert(a.raw() == 9 * (Q::kOneRaw / 2));
  static_assert(Q(2) > Q(1.5) && Q(-1) < Q(0) && Q(3) == Q(3.0));
  CHECK(a == Q(4.5));
}
