// sin, cos, atan2, tanh and sqrt of Q31.32 against long double over their whole input range: dense grids
// where the functions vary, log-uniform random raw words over the full range, and the extremes. The bound
// asserted is the one docs/fixed-point.md states; the measured maximum is printed.
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "math/fixed/q31_32.hpp"
#include "support.hpp"

#include <CppUTest/TestHarness.h>

using skid::math::ArithmeticEvents;
using skid::math::ArithmeticScope;
using skid::test::exact;
using skid::test::kGridThinning;
using skid::test::lsb_error;
using skid::test::Q;
using skid::test::Random;

namespace {

constexpr long double kBoundLsb = 0.51L;  // docs/fixed-point.md (measured: 0.50004)

struct Worst {
  const char* name;
  long double err = 0;
  long double at = 0;
  void take(long double e, long double x) {
    if (e > err) err = e, at = x;
  }
  ~Worst() { std::printf("\n  %-6s max error %.6Lf LSB at x = %.10Lg", name, err, at); }
};

void extremes(void (*f)(std::int64_t)) {
  const std::int64_t e[] = {0,           1,           -1,          2,           Q::kMaxRaw,     -Q::kMaxRaw,
                            Q::kMaxRaw - 1, 1LL << 32, -(1LL << 32), 1LL << 40, 1LL << 62,      -(1LL << 62),
                            (1LL << 62) + 1, 0x7FFFFFFFFFFF0000LL};
  for (std::int64_t r : e) f(r);
}

}  // namespace

TEST_GROUP(FixedElementary) {
  ArithmeticEvents events;
};

TEST(FixedElementary, SineAndCosine) {
  ArithmeticScope<Q> scope(events);
  static Worst ws{"sin"}, wc{"cos"};
  static auto check = [](std::int64_t r) {
    const Q x = Q::from_raw(r);
    const long double xl = exact(x);
    ws.take(lsb_error(skid::math::fixed::sin(x), sinl(xl)), xl);
    wc.take(lsb_error(skid::math::fixed::cos(x), cosl(xl)), xl);
  };
  // Dense over [-8, 8] (every 2^-10 rad, offset so the grid does not sit on round numbers), then random
  // over the whole range, then the extremes (arguments up to 2^31 rad).
  for (std::int64_t r = -(8LL << 32) + 12345; r <= (8LL << 32); r += (1LL << 22) * kGridThinning) check(r);
  Random rnd(5);
  for (int k = 0; k < 1000000 / kGridThinning; ++k) check(rnd.raw_log_uniform());
  extremes([](std::int64_t r) { check(r); });
  CHECK(ws.err <= kBoundLsb);
  CHECK(wc.err <= kBoundLsb);
  LONGS_EQUAL(0, events.total());
  // Exact points.
  CHECK(skid::math::fixed::sin(Q(0)) == Q(0));
  CHECK(skid::math::fixed::cos(Q(0)) == Q(1));
}

TEST(FixedElementary, ArcTangentOfTwoArguments) {
  ArithmeticScope<Q> scope(events);
  static Worst w{"atan2"};
  static auto check = [](std::int64_t ry, std::int64_t rx) {
    const Q y = Q::from_raw(ry), x = Q::from_raw(rx);
    w.take(lsb_error(skid::math::fixed::atan2(y, x), atan2l(exact(y), exact(x))), atan2l(exact(y), exact(x)));
  };
  // Dense in angle on circles of radius 2^-30 .. 2^30: 4096 angles each.
  for (int e = -30; e <= 30; e += 3) {
    for (int k = 0; k < 4096 / kGridThinning; ++k) {
      const long double a = (static_cast<long double>(k) + 0.37L) * 2.0L * 3.14159265358979323846L / (4096.0L / kGridThinning) -
                            3.14159265358979323846L;
      const long double rad = std::ldexp(1.0L, e);
      check(static_cast<std::int64_t>(std::ldexp(rad * sinl(a), 32)), static_cast<std::int64_t>(std::ldexp(rad * cosl(a), 32)));
    }
  }
  Random rnd(6);
  for (int k = 0; k < 1000000 / kGridThinning; ++k) check(rnd.raw_log_uniform(), rnd.raw_log_uniform());
  // Axes, the extremes and the smallest non-zero arguments.
  const std::int64_t v[] = {0, 1, -1, Q::kMaxRaw, -Q::kMaxRaw, 1LL << 32, -(1LL << 32), 3, -7};
  for (std::int64_t a : v) {
    for (std::int64_t b : v) check(a, b);
  }
  CHECK(w.err <= kBoundLsb);
  CHECK(skid::math::fixed::atan2(Q(0), Q(0)) == Q(0));
  CHECK(skid::math::fixed::atan2(Q(0), Q(-1)) == Q(3.14159265358979323846));
  LONGS_EQUAL(0, events.total());
}

TEST(FixedElementary, HyperbolicTangent) {
  ArithmeticScope<Q> scope(events);
  static Worst w{"tanh"};
  static auto check = [](std::int64_t r) {
    const Q x = Q::from_raw(r);
    w.take(lsb_error(skid::math::fixed::tanh(x), tanhl(exact(x))), exact(x));
  };
  // Dense over [-14, 14] (every 2^-12), the flat part's edge at 12 at every LSB around it, random, extremes.
  for (std::int64_t r = -(14LL << 32) + 777; r <= (14LL << 32); r += (1LL << 20) * kGridThinning) check(r);
  for (std::int64_t r = (12LL << 32) - 4096; r <= (12LL << 32) + 4096; r += kGridThinning) check(r), check(-r);
  Random rnd(7);
  for (int k = 0; k < 1000000 / kGridThinning; ++k) check(rnd.raw_log_uniform());
  extremes([](std::int64_t r) { check(r); });
  CHECK(w.err <= kBoundLsb);
  CHECK(skid::math::fixed::tanh(Q(0)) == Q(0));
  CHECK(skid::math::fixed::tanh(Q(20)) == Q(1));
  LONGS_EQUAL(0, events.total());
}

TEST(FixedElementary, SquareRoot) {
  ArithmeticScope<Q> scope(events);
  static Worst w{"sqrt"};
  static auto check = [](std::int64_t r) {
    const Q x = Q::from_raw(r);
    w.take(lsb_error(skid::math::fixed::sqrt(x), sqrtl(exact(x))), exact(x));
  };
  for (std::int64_t r = 0; r < (1LL << 20); r += kGridThinning) check(r);  // every raw word below 2^-12
  Random rnd(8);
  for (int k = 0; k < 1000000 / kGridThinning; ++k) {
    const std::int64_t r = rnd.raw_log_uniform();
    check(r < 0 ? -r : r);
  }
  check(Q::kMaxRaw);
  check(Q::kMaxRaw - 1);
  CHECK(w.err <= 0.5L);  // correctly rounded
  LONGS_EQUAL(0, events.total());
  CHECK(skid::math::fixed::sqrt(Q(-1)) == Q(0));
  LONGS_EQUAL(1, events.domain_errors);
  CHECK(skid::math::fixed::sqrt(Q(4)) == Q(2));
}
