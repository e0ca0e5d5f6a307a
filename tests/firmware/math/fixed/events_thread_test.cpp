// Scopes in different threads never mix their counts: the active sink is thread_local on hosted builds.
// Own executable, labelled no-qemu-user: qemu-aarch64 7.2 hangs in this binary's thread start-up and join.
#include <cstdint>
#include <thread>

#include "math/fixed/q31_32.hpp"
#include "support.hpp"

#include <CppUTest/TestHarness.h>

using skid::math::ArithmeticEvents;
using skid::math::ArithmeticScope;
using skid::test::Q;

TEST_GROUP(FixedEventsThreads){};

TEST(FixedEventsThreads, ThreadsKeepTheirOwnActiveSink) {
  ArithmeticEvents a, b;
  auto work = [](ArithmeticEvents* sink, int n) {
    ArithmeticScope<Q> scope(*sink);
    for (int k = 0; k < 1000; ++k) {
      for (int i = 0; i < n; ++i) (void)(Q::max() + Q(1));
    }
  };
  std::thread ta(work, &a, 1), tb(work, &b, 3);
  ta.join();
  tb.join();
  LONGS_EQUAL(1000, a.saturations);
  LONGS_EQUAL(3000, b.saturations);
}

