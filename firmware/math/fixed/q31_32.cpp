// Q31.32: division, the elementary functions and the event sink (math/fixed/q31_32.hpp).
//
// The functions work internally in Q1.62 (or Q2.61 where the value reaches pi) on 64-bit words with
// 128-bit products, so their own rounding (~2^-62 per operation) is far below the final rounding to
// Q31.32 (1/2 LSB = 2^-33). Series are truncated where the next term is below 2^-44 on the reduced
// interval. Constants were computed to 400 bits (mpmath) and rounded to nearest.
#include "math/fixed/q31_32.hpp"

#include <cstdint>

namespace skid::math::fixed {

using detail::U128;

namespace detail {
namespace {

#if defined(__linux__) || defined(__APPLE__) || defined(_WIN32) || defined(__unix__)
#define SKID_FIXED_EVENTS_STORAGE thread_local  // hosted: one active sink per thread
#else
#define SKID_FIXED_EVENTS_STORAGE  // bare metal: no threads (interrupts nest through ArithmeticScope)
#endif
SKID_FIXED_EVENTS_STORAGE ArithmeticEvents g_unscoped{};
SKID_FIXED_EVENTS_STORAGE ArithmeticEvents* g_active = nullptr;
#undef SKID_FIXED_EVENTS_STORAGE

ArithmeticEvents& active() { return g_active != nullptr ? *g_active : g_unscoped; }

}  // namespace

void note_saturation() { ++active().saturations; }
void note_division_by_zero() { ++active().divisions_by_zero; }
void note_domain_error() { ++active().domain_errors; }

ArithmeticEvents* exchange_active_events(ArithmeticEvents* sink) {
  ArithmeticEvents* previous = g_active;
  g_active = sink;
  return previous;
}

}  // namespace detail

ArithmeticEvents& unscoped_events() { return detail::g_unscoped; }

namespace {

using Raw = std::int64_t;
constexpr Raw kOne62 = Raw{1} << 62;

constexpr std::uint64_t magnitude(Raw r) { return Q31_32::magnitude(r); }

/// round(a b / 2^s) for |a b| / 2^s < 2^63 (no saturation inside the functions).
constexpr Raw mul_shift(Raw a, Raw b, int s) {
  const bool negative = (a < 0) != (b < 0);
  const U128 p = detail::mul_u64(magnitude(a), magnitude(b));
  const U128 r = detail::shr(detail::add(p, std::uint64_t{1} << (s - 1)), s);
  const auto m = static_cast<Raw>(r.lo);
  return negative ? -m : m;
}

constexpr Raw mul62(Raw a, Raw b) { return mul_shift(a, b, 62); }

/// round(v / 2^s), ties up.
constexpr Raw round_shift(Raw v, int s) { return (v + (Raw{1} << (s - 1))) >> s; }

/// Horner: c[0] + z (c[1] + z (c[2] + ...)), Q1.62.
template <int N>
constexpr Raw horner62(const Raw (&c)[N], Raw z) {
  Raw acc = c[N - 1];
  for (int i = N - 2; i >= 0; --i) acc = c[i] + mul62(z, acc);
  return acc;
}

// 1/n! in Q1.62 with the signs of the sine and cosine series.
constexpr Raw kSinSeries[] = {0x4000000000000000, -0x0aaaaaaaaaaaaaab, 0x0088888888888889, -0x0003403403403403,
                              0x00000b8ef1d2ab64, -0x0000001ae64567f5, 0x000000002c248c27};
constexpr Raw kCosSeries[] = {0x4000000000000000, -0x2000000000000000, 0x02aaaaaaaaaaaaab, -0x0016c16c16c16c17,
                              0x0000680680680680, -0x00000127e4fb778a, 0x000000023ddb1dff, -0x0000000003272e95};

constexpr std::uint64_t kInv2PiHi = 0x28be60db9391054aULL;  // floor(2^96 / (2 pi)), bits 32..95
constexpr std::uint64_t kInv2PiLo = 0x7f09d5f4ULL;          //                       bits 0..31
constexpr std::uint64_t kPiOver4Q64 = 0xc90fdaa22168c235ULL;
constexpr Raw kPiOver2Q61 = 0x3243f6a8885a308d;
constexpr Raw kPiQ61 = 0x6487ed5110b4611a;

/// An angle reduced to a quarter turn: x = (quadrant + a) pi/2 with a in [0, 1), and the angle theta in
/// [0, pi/4] (Q1.62) whose sine or cosine the series evaluate: theta = a pi/2, or pi/2 - a pi/2 (reflected).
struct ReducedAngle {
  unsigned quadrant;
  bool reflected;
  Raw theta;
};

ReducedAngle reduce(Raw x) {
  // Fraction of a turn, Q0.64: frac(|x| / 2 pi), from the 160-bit product |x| * 2^96 / (2 pi) (bits 64..127
  // of it, where |x| carries 2^32). The neglected low bits are below 2^-64 of a turn.
  const std::uint64_t ax = magnitude(x);
  const U128 hi = detail::mul_u64(ax, kInv2PiHi);
  const U128 lo = detail::mul_u64(ax, kInv2PiLo);
  const U128 sum = detail::add(hi, detail::shr(lo, 32));
  std::uint64_t phase = (sum.hi << 32) | (sum.lo >> 32);
  if (x < 0) phase = std::uint64_t{0} - phase;

  // Quadrant, then the reflection about pi/4 so that the series see theta in [0, pi/4].
  ReducedAngle r{static_cast<unsigned>(phase >> 62), false, 0};
  std::uint64_t u = phase & ((std::uint64_t{1} << 62) - 1);  // Q0.62 of a quarter turn
  r.reflected = u > (std::uint64_t{1} << 61);
  if (r.reflected) u = (std::uint64_t{1} << 62) - u;
  // theta = u * (pi/2) / 2^62 in Q1.62 = u * (pi/4 * 2^64) / 2^63.
  const U128 t = detail::add(detail::mul_u64(u, kPiOver4Q64), std::uint64_t{1} << 62);
  r.theta = static_cast<Raw>((t.hi << 1) | (t.lo >> 63));
  return r;
}

Raw sin_series62(Raw theta) { return mul62(theta, horner62(kSinSeries, mul62(theta, theta))); }
Raw cos_series62(Raw theta) { return horner62(kCosSeries, mul62(theta, theta)); }

/// sin (cosine = false) or cos (cosine = true) of the Q31.32 angle with raw word x, in Q1.62. Per quadrant q
/// of x = q pi/2 + a: sin x = (sin a, cos a, -sin a, -cos a)[q], cos x = (cos a, -sin a, -cos a, sin a)[q],
/// and sin a = cos theta, cos a = sin theta when reflected. Only the one series needed is evaluated.
Raw sin_or_cos62(Raw x, bool cosine) {
  const ReducedAngle r = reduce(x);
  const unsigned q = r.quadrant + (cosine ? 1u : 0u);  // cos x = sin(x + pi/2)
  const bool use_cos_of_a = (q & 1u) != 0;
  const Raw v = use_cos_of_a != r.reflected ? cos_series62(r.theta) : sin_series62(r.theta);
  return (q & 2u) != 0 ? -v : v;
}

Q31_32 from62(Raw v) { return Q31_32::from_raw(round_shift(v, 30)); }

// atan(k/8), k = 0..8, Q1.62.
constexpr Raw kAtanEighths[] = {0x0000000000000000, 0x07f56ea6ab0bdb72, 0x0fadbafc96406eb1,
                                0x16f61941e4def08e, 0x1dac670561bb4f69, 0x23c01757bdfd67e7,
                                0x292f1f464d3dc249, 0x2e014f8af08c679d, 0x3243f6a8885a308d};
// (-1)^n / (2n + 1), Q1.62.
constexpr Raw kAtanSeries[] = {0x4000000000000000,  -0x1555555555555555, 0x0ccccccccccccccd,
                               -0x0924924924924925, 0x071c71c71c71c71c,  -0x05d1745d1745d174};

/// floor(a 2^62 / b) for a <= b, b > 0 (Q1.62 quotient <= 1).
Raw ratio62(std::uint64_t a, std::uint64_t b) {
  std::uint64_t rem = 0;
  const U128 q = detail::div_u128_u64(detail::shl(U128{0, a}, 62), b, rem);
  return static_cast<Raw>(q.lo);
}

constexpr std::uint64_t kInvLn2Q63 = 0xb8aa3b295c17f0bcULL;
constexpr std::uint64_t kLn2Q64 = 0xb17217f7d1cf79acULL;
// 1/n!, n = 0..13, Q1.62 (all positive: e^r).
constexpr Raw kExpSeries[] = {0x4000000000000000, 0x4000000000000000, 0x2000000000000000, 0x0aaaaaaaaaaaaaab,
                              0x02aaaaaaaaaaaaab, 0x0088888888888889, 0x0016c16c16c16c17, 0x0003403403403403,
                              0x0000680680680680, 0x00000b8ef1d2ab64, 0x00000127e4fb778a, 0x0000001ae64567f5,
                              0x000000023ddb1dff, 0x000000002c248c27};

/// exp(-y) in Q1.62 for a Q31.32 raw y in [0, 24 * 2^32].
Raw exp_neg62(std::uint64_t y) {
  // y / ln 2 = n + f, f in [0, 1): exp(-y) = 2^-(n+1) e^{(1-f) ln 2}, with (1-f) ln 2 in (0, ln 2].
  const U128 p = detail::mul_u64(y, kInvLn2Q63);  // Q.95
  const auto n = static_cast<int>(p.hi >> 31);
  const std::uint64_t f64 = (p.hi << 33) | (p.lo >> 31);  // Q0.64 of f (truncated)
  // f below 2^-44: exp(-y) = 2^-n to 2^-44 relative (and e^r would round up to 2, out of Q1.62).
  if (f64 < (std::uint64_t{1} << 20)) return kOne62 >> n;
  const std::uint64_t g64 = std::uint64_t{0} - f64;       // 1 - f, Q0.64
  const U128 rp = detail::mul_u64(g64, kLn2Q64);          // r = g ln 2, Q0.128
  const auto r = static_cast<Raw>(rp.hi >> 2);            // Q1.62
  const Raw er = horner62(kExpSeries, r);                 // e^r in [1, 2]
  return round_shift(er, n + 1);
}

}  // namespace

Q31_32 operator/(Q31_32 a, Q31_32 b) {
  if (b.raw() == 0) {
    detail::note_division_by_zero();
    if (a.raw() == 0) return Q31_32();
    Q31_32 q = Q31_32::from_raw(a.raw() > 0 ? Q31_32::kMaxRaw : Q31_32::kMinRaw);
    return q;
  }
  const bool negative = (a.raw() < 0) != (b.raw() < 0);
  const std::uint64_t d = magnitude(b.raw());
  std::uint64_t rem = 0;
  const U128 q = detail::div_u128_u64(detail::shl(U128{0, magnitude(a.raw())}, 32), d, rem);
  // Round to nearest, ties away from zero: rem >= d / 2 (rem < d <= 2^63, so 2 rem fits).
  const U128 rounded = detail::add(q, 2 * rem >= d ? 1u : 0u);
  if (rounded.hi != 0 || rounded.lo > static_cast<std::uint64_t>(Q31_32::kMaxRaw)) {
    return Q31_32::saturated(!negative);
  }
  const auto m = static_cast<Raw>(rounded.lo);
  return Q31_32::from_raw(negative ? -m : m);
}

Q31_32 sin(Q31_32 x) { return from62(sin_or_cos62(x.raw(), false)); }

Q31_32 cos(Q31_32 x) { return from62(sin_or_cos62(x.raw(), true)); }

Q31_32 atan2(Q31_32 y, Q31_32 x) {
  if (x.raw() == 0 && y.raw() == 0) return Q31_32();
  const std::uint64_t ax = magnitude(x.raw()), ay = magnitude(y.raw());
  const bool swapped = ay > ax;
  const Raw t = swapped ? ratio62(ax, ay) : ratio62(ay, ax);  // in [0, 1]
  // atan t = atan c + atan d, c = k/8 nearest to t, d = (t - c) / (1 + t c), |d| <= 1/16.
  const int k = static_cast<int>((t + (Raw{1} << 58)) >> 59);
  const Raw c = static_cast<Raw>(k) << 59;
  const Raw num = t - c;
  const std::uint64_t den = static_cast<std::uint64_t>(kOne62) + static_cast<std::uint64_t>(mul62(t, c));  // <= 2^63
  Raw d = ratio62(magnitude(num), den);
  if (num < 0) d = -d;
  const Raw atan_t = kAtanEighths[k] + mul62(d, horner62(kAtanSeries, mul62(d, d)));  // Q1.62, <= pi/4
  Raw a = round_shift(atan_t, 1);                                                       // Q2.61
  if (swapped) a = kPiOver2Q61 - a;
  if (x.raw() < 0) a = kPiQ61 - a;
  if (y.raw() < 0) a = -a;
  return Q31_32::from_raw(round_shift(a, 29));
}

Q31_32 tanh(Q31_32 x) {
  const std::uint64_t ax = magnitude(x.raw());
  // 1 - tanh(12) = 7.6e-11 < 2^-33: +-1 is the correctly rounded result from there on.
  constexpr std::uint64_t kFlat = std::uint64_t{12} << 32;
  Raw t62 = kOne62;
  if (ax < kFlat) {
    const auto e = static_cast<std::uint64_t>(exp_neg62(2 * ax));  // e^{-2|x|} in (0, 1], Q1.62
    const auto one = static_cast<std::uint64_t>(kOne62);
    t62 = ratio62(one - e, one + e);  // 1 + e <= 2^63: unsigned
  }
  const Q31_32 t = from62(t62);
  return x.raw() < 0 ? -t : t;
}

Q31_32 sqrt(Q31_32 x) {
  if (x.raw() < 0) {
    detail::note_domain_error();
    return Q31_32();
  }
  // round(sqrt(raw * 2^32)): floor root, then up by one when the remainder exceeds the root.
  U128 rem{};
  const std::uint64_t root = detail::isqrt_u128(detail::shl(U128{0, static_cast<std::uint64_t>(x.raw())}, 32), rem);
  const bool up = rem.hi != 0 || rem.lo > root;
  return Q31_32::from_raw(static_cast<Raw>(root + (up ? 1u : 0u)));
}

}  // namespace skid::math::fixed
