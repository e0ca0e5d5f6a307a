// The event sinks: a scope makes an instance's counters active and restores the previous sink; nested
// scopes never mix their counts (threads: events_thread_test.cpp).
#include <cstdint>

#include "math/fixed/q31_32.hpp"
#include "support.hpp"

#include <CppUTest/TestHarness.h>

using skid::math::ArithmeticEvents;
using skid::math::ArithmeticScope;
using skid::test::Q;

namespace {

void saturate(int n) {
  for (int i = 0; i < n; ++i) (void)(Q::max() + Q(1));
}

}  // namespace

TEST_GROUP(FixedEvents){};

TEST(FixedEvents, ScopesNestAndRestoreTheirPredecessor) {
  const ArithmeticEvents before = skid::math::fixed::unscoped_events();
  ArithmeticEvents outer, inner;
  {
    ArithmeticScope<Q> a(outer);
    saturate(2);
    {
      ArithmeticScope<Q> b(inner);
      saturate(3);
      (void)(Q(1) / Q(0));
    }
    saturate(1);
  }
  saturate(4);  // no scope: the thread's fallback sink
  LONGS_EQUAL(3, outer.saturations);
  LONGS_EQUAL(0, outer.divisions_by_zero);
  LONGS_EQUAL(3, inner.saturations);
  LONGS_EQUAL(1, inner.divisions_by_zero);
  LONGS_EQUAL(before.saturations + 4, skid::math::fixed::unscoped_events().saturations);
  LONGS_EQUAL(4, inner.total());
}

TEST(FixedEvents, FloatingPointScopesAreEmpty) {
  ArithmeticEvents e;
  { ArithmeticScope<double> scope(e); }
  CHECK(e == ArithmeticEvents{});
}
