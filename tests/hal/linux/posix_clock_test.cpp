// PosixClock: CLOCK_MONOTONIC in microseconds; sleep_until_us returns only once the time is reached,
// even when signals interrupt the sleep. No wall-clock thresholds: only ordering is checked.
#include <signal.h>
#include <sys/time.h>
#include <time.h>

#include <cstdint>

#include "hal/linux/posix_clock.hpp"

#include <CppUTest/TestHarness.h>

using skid::hal::PosixClock;

namespace {

volatile sig_atomic_t g_alarms = 0;
void on_alarm(int) { g_alarms = g_alarms + 1; }

std::uint64_t monotonic_us_direct() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000u + static_cast<std::uint64_t>(ts.tv_nsec) / 1000u;
}

}  // namespace

TEST_GROUP(PosixClock){};

TEST(PosixClock, IsClockMonotonicInMicroseconds) {
  PosixClock clock;
  const std::uint64_t before = monotonic_us_direct();
  const std::uint64_t t = clock.now_us();
  const std::uint64_t after = monotonic_us_direct();
  CHECK(before <= t);
  CHECK(t <= after);
}

TEST(PosixClock, NeverGoesBackwards) {
  PosixClock clock;
  std::uint64_t last = clock.now_us();
  for (int i = 0; i < 10000; ++i) {
    const std::uint64_t t = clock.now_us();
    CHECK(t >= last);
    last = t;
  }
}

TEST(PosixClock, SleepUntilReturnsAtOrAfterTheTarget) {
  PosixClock clock;
  const std::uint64_t target = clock.now_us() + 3000;
  clock.sleep_until_us(target);
  CHECK(clock.now_us() >= target);
}

TEST(PosixClock, SleepUntilAPassedTimeReturnsWithoutSleeping) {
  // Ordering only: the sleeps to passed times (0, the epoch, and one microsecond ago) take less time
  // than one real sleep of 20 ms measured on the same clock right after them. A host stall can delay
  // one attempt, so one attempt in five must show it; a sleep that waits for passed times fails all.
  PosixClock clock;
  int shorter = 0;
  for (int attempt = 0; attempt < 5; ++attempt) {
    const std::uint64_t t0 = clock.now_us();
    clock.sleep_until_us(0);
    clock.sleep_until_us(t0 - 1);
    const std::uint64_t t1 = clock.now_us();
    clock.sleep_until_us(t1 + 20000);
    const std::uint64_t t2 = clock.now_us();
    CHECK(t2 >= t1 + 20000);
    if (t1 - t0 < t2 - t1) ++shorter;
  }
  CHECK(shorter >= 1);
}

TEST(PosixClock, SleepSurvivesSignals) {
  struct sigaction sa {};
  sa.sa_handler = on_alarm;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: clock_nanosleep returns EINTR
  struct sigaction old {};
  sigaction(SIGALRM, &sa, &old);
  itimerval every_2ms{{0, 2000}, {0, 2000}};
  itimerval off{};
  setitimer(ITIMER_REAL, &every_2ms, nullptr);

  PosixClock clock;
  const std::uint64_t target = clock.now_us() + 30000;  // several alarms fall inside the sleep
  g_alarms = 0;
  clock.sleep_until_us(target);
  const std::uint64_t woke = clock.now_us();
  setitimer(ITIMER_REAL, &off, nullptr);
  sigaction(SIGALRM, &old, nullptr);

  CHECK(g_alarms > 0);  // the sleep was interrupted ...
  CHECK(woke >= target);  // ... and resumed until the target
}
