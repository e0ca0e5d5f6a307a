// The portable 128-bit routines (the ones the Cortex-M targets run) against the compiler's unsigned
// __int128, and the integer square root against its defining inequality.
#include <cstdint>

#include "math/fixed/wide_uint.hpp"
#include "support.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid::math::fixed::detail;
using skid::test::Random;

TEST_GROUP(WideUint){};

#if defined(__SIZEOF_INT128__)
TEST(WideUint, PortableProductAndQuotientEqualTheNativeOnes) {
  Random rnd(3);
  const std::uint64_t edges[] = {0, 1, 2, 0xFFFFFFFFu, 0x100000000u, 0xFFFFFFFFFFFFFFFFu, 0x8000000000000000u,
                                 0x7FFFFFFFFFFFFFFFu};
  auto check = [](std::uint64_t a, std::uint64_t b) {
    const U128 p = mul_u64_portable(a, b);
    if (!(p == from_native(static_cast<NativeU128>(a) * b))) FAIL("portable product differs");
    if (b == 0) return;
    std::uint64_t r1 = 0, r2 = 0;
    const U128 n{a >> 3, a * b};
    const U128 q1 = div_u128_u64_portable(n, b, r1);
    const U128 q2 = div_u128_u64(n, b, r2);
    if (!(q1 == q2) || r1 != r2) FAIL("portable quotient differs");
  };
  for (std::uint64_t a : edges) {
    for (std::uint64_t b : edges) check(a, b);
  }
  for (int k = 0; k < 300000; ++k) {
    const int sa = static_cast<int>(rnd.next() % 64u), sb = static_cast<int>(rnd.next() % 64u);
    check(rnd.next() >> sa, rnd.next() >> sb);
  }
  // Quotients of every width: numerators of 0..128 bits by divisors of 1..64 bits, and the add-back case
  // of long division (numerator digits just below a multiple of the divisor).
  for (int k = 0; k < 1000000; ++k) {
    const int bn = static_cast<int>(rnd.next() % 129u), bd = 1 + static_cast<int>(rnd.next() % 64u);
    U128 n{rnd.next(), rnd.next()};
    n = bn == 0 ? U128{} : shr(n, 128 - bn);
    const std::uint64_t d = (rnd.next() >> (64 - bd)) | (std::uint64_t{1} << (bd - 1));
    if ((k & 7) == 0) n = add(mul_u64_portable(rnd.next() >> 32, d), rnd.next() % 3u);
    std::uint64_t r1 = 0, r2 = 0;
    const U128 q1 = div_u128_u64_portable(n, d, r1);
    const U128 q2 = div_u128_u64(n, d, r2);
    if (!(q1 == q2) || r1 != r2) FAIL("portable quotient differs");
  }
}
#endif

TEST(WideUint, IntegerSquareRootIsTheFloorRoot) {
  Random rnd(4);
  for (int k = 0; k < 200000; ++k) {
    const U128 n{rnd.next() >> (2 + rnd.next() % 62u), rnd.next()};  // n < 2^126
    U128 rem{};
    const std::uint64_t s = isqrt_u128(n, rem);
    // s^2 + rem == n and rem <= 2 s (i.e. (s + 1)^2 > n).
    const U128 sq = mul_u64_portable(s, s);
    if (!(add(sq, rem) == n)) FAIL("s^2 + rem != n");
    if (!(rem.hi == 0 && rem.lo <= 2 * s)) FAIL("remainder larger than 2 s");
  }
  U128 rem{};
  LONGS_EQUAL(0, isqrt_u128(U128{0, 0}, rem));
  LONGS_EQUAL(1, isqrt_u128(U128{0, 3}, rem));
  LONGS_EQUAL(2, isqrt_u128(U128{0, 4}, rem));
}
