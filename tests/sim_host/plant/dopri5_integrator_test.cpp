// The adaptive integrator on an ODE with a known solution: six decoupled components (a harmonic oscillator, its
// integral, two decays and a ramp), x(t) = (cos t, -sin t, e^-t, t, e^-2t, sin t) from x(0) = (1, 0, 1, 0, 1, 0).
//   - with the error control out of the way (a tolerance no step can miss), one span is one Dormand-Prince step,
//     and halving the step divides the global error by about 2^5 (fifth order);
//   - with error control, the error follows the tolerance, the steps end exactly at the span's end, and a
//     callback returning false stops the integration on that step's state.
#include <cmath>
#include <vector>

#include "plant/dopri5_integrator.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;

namespace {

void rhs(void*, const sim::State& x, sim::State& d) {
  d << x[1], -x[0], -x[2], 1.0, -2.0 * x[4], x[0];
}

sim::State exact(double t) {
  sim::State x;
  x << std::cos(t), -std::sin(t), std::exp(-t), t, std::exp(-2.0 * t), std::sin(t);
  return x;
}

sim::State start() { return exact(0.0); }

struct StepLog {
  std::vector<double> t, h;
  int stop_after = -1;  // < 0: never stop
};

bool log_step(void* ctx, double t, double h, const sim::State&) {
  auto& log = *static_cast<StepLog*>(ctx);
  log.t.push_back(t);
  log.h.push_back(h);
  return log.stop_after < 0 || static_cast<int>(log.t.size()) < log.stop_after;
}

sim::AdaptiveTolerance tolerance(double abs_tol) {
  sim::AdaptiveTolerance tol;
  tol.rel_tol = 0;
  tol.abs_tol.fill(abs_tol);
  return tol;
}

/// Integrates [0, t_end] in n spans; returns the largest component error at t_end.
double error_after_spans(const sim::AdaptiveTolerance& tol, double t_end, int n, sim::AdaptiveStats* stats) {
  sim::Dopri5Integrator integ(tol);
  sim::State x = start();
  StepLog log;
  for (int k = 0; k < n; ++k) integ.advance(rhs, nullptr, x, t_end / n, log_step, &log);
  if (stats != nullptr) *stats = integ.stats();
  return (x - exact(t_end)).cwiseAbs().maxCoeff();
}

}  // namespace

TEST_GROUP(Dopri5Integrator){};

TEST(Dopri5Integrator, one_step_per_span_without_error_control_is_fifth_order) {
  const sim::AdaptiveTolerance loose = tolerance(1e3);
  sim::AdaptiveStats st;
  const double e1 = error_after_spans(loose, 2.0, 20, &st);
  CHECK_EQUAL(20u, st.accepted);  // one step per span, none rejected
  CHECK_EQUAL(0u, st.rejected);
  CHECK_EQUAL(20u, st.periods);
  const double e2 = error_after_spans(loose, 2.0, 40, nullptr);
  const double e4 = error_after_spans(loose, 2.0, 80, nullptr);
  const double order12 = std::log2(e1 / e2), order24 = std::log2(e2 / e4);
  CHECK(order12 > 4.6 && order12 < 5.4);
  CHECK(order24 > 4.6 && order24 < 5.4);
}

TEST(Dopri5Integrator, the_error_follows_the_tolerance) {
  sim::AdaptiveStats loose_st, tight_st;
  const double loose = error_after_spans(tolerance(1e-6), 5.0, 1, &loose_st);
  const double tight = error_after_spans(tolerance(1e-10), 5.0, 1, &tight_st);
  CHECK(loose < 1e-4);   // a few dozen steps of local error <= 1e-6
  CHECK(tight < 1e-8);
  CHECK(tight < loose / 100);
  CHECK(tight_st.accepted > 3 * loose_st.accepted);  // (1e4)^(1/5) = 6.3 times the steps, about
  // FSAL: 6 evaluations per attempted step, and one for each span's first derivative
  CHECK_EQUAL(6 * (tight_st.accepted + tight_st.rejected) + 1, tight_st.rhs_evals);
}

TEST(Dopri5Integrator, the_last_step_ends_exactly_at_the_span) {
  sim::Dopri5Integrator integ(tolerance(1e-9));
  sim::State x = start();
  const double span = 0.37;  // not a multiple of any step the controller proposes
  for (int k = 0; k < 3; ++k) {
    StepLog log;
    CHECK_TRUE(integ.advance(rhs, nullptr, x, span, log_step, &log));
    CHECK(log.t.size() > 2);
    CHECK_EQUAL(span, log.t.back());  // exactly
    double sum = 0, prev = 0;
    for (std::size_t i = 0; i < log.t.size(); ++i) {
      CHECK(log.t[i] > prev);
      DOUBLES_EQUAL(log.t[i] - prev, log.h[i], 1e-15);
      prev = log.t[i];
      sum += log.h[i];
    }
    DOUBLES_EQUAL(span, sum, 1e-14);
  }
  DOUBLES_EQUAL(0.0, (x - exact(3 * span)).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(Dopri5Integrator, a_callback_returning_false_stops_on_that_step) {
  sim::Dopri5Integrator integ(tolerance(1e-9));
  sim::State x = start();
  StepLog log;
  log.stop_after = 2;
  CHECK_FALSE(integ.advance(rhs, nullptr, x, 1.0, log_step, &log));
  CHECK_EQUAL(2u, log.t.size());
  DOUBLES_EQUAL(0.0, (x - exact(log.t.back())).cwiseAbs().maxCoeff(), 1e-8);
}
