// 128-bit unsigned helpers for the fixed-point scalar: full 64x64 -> 128 products, 128 / 64 division and
// 128-bit integer square root, all exact. Two implementations give the same bits by construction (the
// results are exact integers): the compiler's unsigned __int128 where it has one (x86-64, aarch64 hosts)
// and a portable one on 32-bit halves (Cortex-M, where it compiles to UMULL and 32-bit shifts). The
// portable one is always compiled and the unit tests compare the two (tests/firmware/math/fixed/).
#pragma once

#include <cstdint>

namespace skid::math::fixed::detail {

struct U128 {
  std::uint64_t hi = 0;
  std::uint64_t lo = 0;
};

constexpr bool operator==(U128 a, U128 b) { return a.hi == b.hi && a.lo == b.lo; }

constexpr U128 add(U128 a, std::uint64_t b) {
  const std::uint64_t lo = a.lo + b;
  return {a.hi + (lo < b ? 1u : 0u), lo};
}

constexpr U128 add(U128 a, U128 b) {
  const std::uint64_t lo = a.lo + b.lo;
  return {a.hi + b.hi + (lo < b.lo ? 1u : 0u), lo};
}

constexpr bool less(U128 a, U128 b) { return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo); }

/// a - b for a >= b.
constexpr U128 sub(U128 a, U128 b) { return {a.hi - b.hi - (a.lo < b.lo ? 1u : 0u), a.lo - b.lo}; }

/// a << s for 0 <= s < 128.
constexpr U128 shl(U128 a, int s) {
  if (s == 0) return a;
  if (s >= 64) return {a.lo << (s - 64), 0};
  return {(a.hi << s) | (a.lo >> (64 - s)), a.lo << s};
}

/// a >> s for 0 <= s < 128.
constexpr U128 shr(U128 a, int s) {
  if (s == 0) return a;
  if (s >= 64) return {0, a.hi >> (s - 64)};
  return {a.hi >> s, (a.lo >> s) | (a.hi << (64 - s))};
}

/// Number of significant bits (0 for 0).
constexpr int bit_length(std::uint64_t v) {
  int n = 0;
  while (v != 0) {
    v >>= 1;
    ++n;
  }
  return n;
}

/// a * b, exact, on 32-bit halves (four 32x32 -> 64 products).
constexpr U128 mul_u64_portable(std::uint64_t a, std::uint64_t b) {
  constexpr std::uint64_t kLow32 = 0xFFFFFFFFu;
  const std::uint64_t a0 = a & kLow32, a1 = a >> 32;
  const std::uint64_t b0 = b & kLow32, b1 = b >> 32;
  const std::uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  const std::uint64_t mid = (p00 >> 32) + (p01 & kLow32) + (p10 & kLow32);  // < 3 * 2^32
  return {p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32), (mid << 32) | (p00 & kLow32)};
}

/// floor(n / d) and n mod d for d != 0: long division in base 2^32 (Knuth, TAOCP vol. 2, 4.3.1, algorithm D),
/// each quotient digit estimated by a 64 / 32 division and corrected at most twice. On a 32-bit target this is
/// a few 64 / 32 divisions instead of one subtraction per bit.
constexpr U128 div_u128_u64_portable(U128 n, std::uint64_t d, std::uint64_t& rem) {
  constexpr std::uint64_t kBase = std::uint64_t{1} << 32;
  constexpr std::uint64_t kMask = kBase - 1;
  std::uint32_t u[5] = {static_cast<std::uint32_t>(n.lo), static_cast<std::uint32_t>(n.lo >> 32),
                        static_cast<std::uint32_t>(n.hi), static_cast<std::uint32_t>(n.hi >> 32), 0};
  std::uint32_t q[4] = {0, 0, 0, 0};
  int m = 4;  // significant digits of n
  while (m > 0 && u[m - 1] == 0) --m;
  if ((d >> 32) == 0) {
    // One-digit divisor: schoolbook, one 64 / 32 division per digit.
    std::uint64_t k = 0;
    for (int j = m - 1; j >= 0; --j) {
      const std::uint64_t cur = (k << 32) | u[j];
      q[j] = static_cast<std::uint32_t>(cur / d);
      k = cur - static_cast<std::uint64_t>(q[j]) * d;
    }
    rem = k;
    return {(static_cast<std::uint64_t>(q[3]) << 32) | q[2], (static_cast<std::uint64_t>(q[1]) << 32) | q[0]};
  }
  if (m < 2 || (m == 2 && ((static_cast<std::uint64_t>(u[1]) << 32) | u[0]) < d)) {
    rem = (static_cast<std::uint64_t>(u[1]) << 32) | u[0];
    return {};
  }
  // Two-digit divisor, normalised so that its top bit is set; n shifted alike into m + 1 digits.
  const int s = 63 - (bit_length(d) - 1);
  const std::uint64_t dn = d << s;
  const std::uint32_t v1 = static_cast<std::uint32_t>(dn >> 32), v0 = static_cast<std::uint32_t>(dn);
  std::uint32_t un[5] = {0, 0, 0, 0, 0};
  for (int i = m; i >= 0; --i) {
    const std::uint64_t hi = i < 5 ? static_cast<std::uint64_t>(u[i]) << s : 0;
    const std::uint64_t lo = i > 0 && s > 0 ? static_cast<std::uint64_t>(u[i - 1]) >> (32 - s) : 0;
    un[i] = static_cast<std::uint32_t>((hi | lo) & kMask);
  }
  for (int j = m - 2; j >= 0; --j) {
    const std::uint64_t num = (static_cast<std::uint64_t>(un[j + 2]) << 32) | un[j + 1];
    std::uint64_t qhat = num / v1;
    std::uint64_t rhat = num - qhat * v1;
    while (qhat >= kBase || qhat * v0 > ((rhat << 32) | un[j])) {
      --qhat;
      rhat += v1;
      if (rhat >= kBase) break;
    }
    // un[j..j+2] -= qhat * dn; qhat is at most one too large (then the divisor is added back).
    U128 p = mul_u64_portable(qhat, dn);
    const U128 w{un[j + 2], (static_cast<std::uint64_t>(un[j + 1]) << 32) | un[j]};
    if (less(w, p)) {
      --qhat;
      p = sub(p, U128{0, dn});
    }
    const U128 r = sub(w, p);
    un[j] = static_cast<std::uint32_t>(r.lo);
    un[j + 1] = static_cast<std::uint32_t>(r.lo >> 32);
    un[j + 2] = static_cast<std::uint32_t>(r.hi);
    q[j] = static_cast<std::uint32_t>(qhat);
  }
  rem = ((static_cast<std::uint64_t>(un[1]) << 32) | un[0]) >> s;  // < d: the top digit is zero
  return {(static_cast<std::uint64_t>(q[3]) << 32) | q[2], (static_cast<std::uint64_t>(q[1]) << 32) | q[0]};
}

#if defined(__SIZEOF_INT128__)
inline constexpr bool kNativeInt128 = true;
__extension__ using NativeU128 = unsigned __int128;

constexpr U128 from_native(NativeU128 v) {
  return {static_cast<std::uint64_t>(v >> 64), static_cast<std::uint64_t>(v)};
}
constexpr NativeU128 to_native(U128 v) { return (static_cast<NativeU128>(v.hi) << 64) | v.lo; }

constexpr U128 mul_u64(std::uint64_t a, std::uint64_t b) {
  return from_native(static_cast<NativeU128>(a) * b);
}
constexpr U128 div_u128_u64(U128 n, std::uint64_t d, std::uint64_t& rem) {
  const NativeU128 nn = to_native(n);
  rem = static_cast<std::uint64_t>(nn % d);
  return from_native(nn / d);
}
#else
inline constexpr bool kNativeInt128 = false;

constexpr U128 mul_u64(std::uint64_t a, std::uint64_t b) { return mul_u64_portable(a, b); }
constexpr U128 div_u128_u64(U128 n, std::uint64_t d, std::uint64_t& rem) { return div_u128_u64_portable(n, d, rem); }
#endif

/// floor(sqrt(n)) for n < 2^126, digit by digit (exact); rem = n - root^2.
constexpr std::uint64_t isqrt_u128(U128 n, U128& rem) {
  U128 r{};
  std::uint64_t root = 0;
  const int pairs = (n.hi != 0 ? 64 + bit_length(n.hi) : bit_length(n.lo)) / 2 + 1;
  for (int i = pairs - 1; i >= 0; --i) {
    r = add(shl(r, 2), shr(n, 2 * i).lo & 3u);
    root <<= 1;
    const U128 trial = add(U128{0, root}, U128{0, root + 1});  // 2 root + 1, without overflow
    if (r.hi > trial.hi || (r.hi == trial.hi && r.lo >= trial.lo)) {
      const std::uint64_t borrow = r.lo < trial.lo ? 1u : 0u;
      r = {r.hi - trial.hi - borrow, r.lo - trial.lo};
      root |= 1u;
    }
  }
  rem = r;
  return root;
}

}  // namespace skid::math::fixed::detail
