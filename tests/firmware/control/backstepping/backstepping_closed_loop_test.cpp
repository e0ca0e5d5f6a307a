// Substitute backstepping law in closed loop with the constrained model (its design model): the
// Lyapunov function, computed here from its definition with the true friction coefficients, is
// non-increasing, its decrease equals the integrated dissipation while the projection is inactive,
// the tracking error converges and the adaptation stays in its box.
#include <algorithm>
#include <cmath>

#include "constrained_plant.hpp"

#include <CppUTest/TestHarness.h>

namespace {

using namespace bs_test;
using skid::control::BacksteppingController;
using skid::control::BacksteppingGains;
using skid::control::ControllerModel;

struct RunResult {
  double V0 = 0, VT = 0;
  double max_rise = 0;        ///< largest V(k+1) - V(k) over the run
  double dissipated = 0;      ///< trapezoidal integral of W = kx ex^2 + (kth/ky) v_r sin^2 eth + kv ev^2 + kw ew^2
  double err0 = 0, errT = 0;  ///< tracking error norm at start and end
  double max_err = 0;         ///< largest tracking error norm over the run
  double max_err_late = 0;    ///< largest tracking error norm over the last quarter
  double max_vel_err = 0;     ///< largest |ev|, |ew| over the run
  Q qT{};
  double fr_lo = 1e9, fr_hi = -1e9, mu_lo = 1e9, mu_hi = -1e9;  ///< range of the estimates
};

// RK4 on the plant and the adaptation states, then the controller's project() (as a simulator does).
RunResult simulate(const BacksteppingController<double>& ctl, const TrueFriction& f, const Q& q0, double T,
                   double h = 1e-3) {
  const Ellipse ref;
  RunResult r;
  Q q = q0;
  Lyap l = lyapunov(ctl.gains(), ref, f, 0.0, q);
  r.V0 = l.V;
  r.err0 = tracking_error_norm(l);
  const int n = static_cast<int>(std::lround(T / h));
  for (int k = 0; k < n; ++k) {
    const double t = k * h;
    q = rk4_step(ctl, ref, f, t, q, h);
    Xc xc = Xc::Zero();
    xc[0] = q.fr_hat;
    xc[1] = q.mu_hat;
    ctl.project(xc);
    q.fr_hat = xc[0];
    q.mu_hat = xc[1];
    const Lyap ln = lyapunov(ctl.gains(), ref, f, t + h, q);
    r.max_rise = std::max(r.max_rise, ln.V - l.V);
    r.dissipated += 0.5 * h * (l.W + ln.W);
    r.max_err = std::max(r.max_err, tracking_error_norm(ln));
    if (k >= 3 * n / 4) r.max_err_late = std::max(r.max_err_late, tracking_error_norm(ln));
    r.max_vel_err = std::max({r.max_vel_err, std::abs(ln.ev), std::abs(ln.ew)});
    r.fr_lo = std::min(r.fr_lo, q.fr_hat);
    r.fr_hi = std::max(r.fr_hi, q.fr_hat);
    r.mu_lo = std::min(r.mu_lo, q.mu_hat);
    r.mu_hi = std::max(r.mu_hi, q.mu_hat);
    l = ln;
  }
  r.VT = l.V;
  r.errT = tracking_error_norm(l);
  r.qT = q;
  return r;
}

ControllerModel<double> model_with(double fr_hat, double mu_hat) {
  ControllerModel<double> m;
  m.estimates.fr = fr_hat;
  m.estimates.mu = mu_hat;
  return m;
}

// Pose off the reference (the ellipse starts at z_r = (3, 0) heading pi/2): z = (2.6, -0.3), heading
// error 0.33 rad. With matched_velocity the body velocity equals (v_c, omega_c) (ev = ew = 0 at t = 0),
// otherwise it is (0.3 m/s, 0.1 rad/s).
Q perturbed_start(const BacksteppingGains<double>& g, double fr_hat, double mu_hat, bool matched_velocity) {
  const double th = 1.9;
  Q q{2.6 - kD0 * std::cos(th), -0.3 - kD0 * std::sin(th), th, 0.3, 0.1, fr_hat, mu_hat};
  if (matched_velocity) {
    const Lyap l = lyapunov(g, Ellipse{}, TrueFriction{}, 0.0, q);
    q.vx = l.v_c;
    q.w = l.w_c;
  }
  return q;
}

}  // namespace

TEST_GROUP(BacksteppingClosedLoop){};

// Paper gains (k1..k7 of Table 2 in the assumed roles), wrong initial estimates (fr_hat = 0.07,
// mu_hat = 0.8; true 0.1, 0.9), velocity matched at t = 0 so that the projection stays inactive.
TEST(BacksteppingClosedLoop, LyapunovDecreasesByTheDissipationAndTrackingConverges) {
  const BacksteppingGains<double> g;
  const BacksteppingController<double> ctl(model_with(0.07, 0.8), g);
  const RunResult r = simulate(ctl, TrueFriction{}, perturbed_start(g, 0.07, 0.8, true), 60.0);
  CHECK(r.fr_lo > g.fr_min && r.mu_lo > g.mu_min && r.fr_hi < g.fr_max && r.mu_hi < g.mu_max);  // projection idle
  CHECK(r.V0 > 0.5);
  CHECK(r.max_rise <= 1e-10 * r.V0);                          // V_dot = -W <= 0, up to RK4 error
  DOUBLES_EQUAL(r.V0 - r.VT, r.dissipated, 1e-5 * r.V0);      // V(0) - V(T) = integral of W
  CHECK(r.err0 > 0.4);
  CHECK(r.max_err_late < 0.1 * r.err0);
  CHECK(r.errT < 0.06 * r.err0);
}

// Large initial velocity error: the adaptation hits the box at once (mu_hat rate of hundreds per
// second). Projection only adds dissipation: V still never rises, V(0) - V(T) >= integral of W, and
// the estimates stay in the box.
TEST(BacksteppingClosedLoop, ProjectionKeepsVNonIncreasingAndEstimatesInTheBox) {
  const BacksteppingGains<double> g;
  const BacksteppingController<double> ctl(model_with(0.05, 0.5), g);
  const RunResult r = simulate(ctl, TrueFriction{}, perturbed_start(g, 0.05, 0.5, false), 40.0);
  DOUBLES_EQUAL(g.mu_min, r.mu_lo, 0.0);  // the lower face was reached, and held
  CHECK(r.fr_lo >= g.fr_min && r.fr_hi <= g.fr_max && r.mu_hi <= g.mu_max);
  CHECK(r.max_rise <= 1e-10 * r.V0);
  CHECK(r.V0 - r.VT >= r.dissipated - 1e-5 * r.V0);
  CHECK(r.V0 - r.VT > r.dissipated + 1.0);  // the projection did remove a finite amount
  CHECK(r.max_err_late < 0.1 * r.err0);
}

// Exact estimates and zero initial error: the vehicle stays on the reference.
TEST(BacksteppingClosedLoop, ExactEstimatesAndZeroInitialErrorStayOnTheReference) {
  const BacksteppingGains<double> g;
  const BacksteppingController<double> ctl(model_with(0.1, 0.9), g);
  const auto r0 = Ellipse{}.sample(0.0);
  const double th = r0.p[2];
  Q q{r0.p[0] - kD0 * std::cos(th), r0.p[1] - kD0 * std::sin(th), th, std::hypot(r0.dp[0], r0.dp[1]), r0.dp[2],
      0.1, 0.9};
  const RunResult r = simulate(ctl, TrueFriction{}, q, 30.0);
  CHECK(r.V0 < 1e-20);
  CHECK(r.max_err < 1e-7);
  CHECK(r.max_vel_err < 1e-7);
  DOUBLES_EQUAL(0.1, r.qT.fr_hat, 1e-9);
  DOUBLES_EQUAL(0.9, r.qT.mu_hat, 1e-9);
}

// Faster fr adaptation (gamma_fr = 0.05 instead of k5 = 5e-4): along the ellipse the regressors are
// persistently exciting and both estimates converge to the true coefficients, which the paper gains
// only do slowly for fr_hat.
TEST(BacksteppingClosedLoop, EstimatesConvergeToTheTrueCoefficients) {
  BacksteppingGains<double> g;
  g.k5 = 0.05;
  const BacksteppingController<double> ctl(model_with(0.04, 0.6), g);
  const TrueFriction f;
  const RunResult r = simulate(ctl, f, perturbed_start(g, 0.04, 0.6, true), 60.0);
  CHECK(r.max_rise <= 1e-10 * r.V0);
  CHECK(std::abs(r.qT.fr_hat - f.fr) < 0.05 * std::abs(0.04 - f.fr));
  CHECK(std::abs(r.qT.mu_hat - f.mu) < 0.05 * std::abs(0.6 - f.mu));
  CHECK(r.max_err_late < 0.01 * r.err0);
}

// True mu above the box (2.5 > mu_max = 1.5): no Lyapunov guarantee, but the estimate climbs to the
// face and never leaves the box.
TEST(BacksteppingClosedLoop, EstimateSaturatesAtTheFaceWhenTheTruthIsOutside) {
  BacksteppingGains<double> g;
  g.mu_max = 1.5;
  const BacksteppingController<double> ctl(model_with(0.1, 1.0), g);
  TrueFriction f;
  f.mu = 2.5;
  const RunResult r = simulate(ctl, f, perturbed_start(g, 0.1, 1.0, true), 20.0);
  DOUBLES_EQUAL(1.5, r.mu_hi, 0.0);
  DOUBLES_EQUAL(1.5, r.qT.mu_hat, 0.0);
  CHECK(r.mu_lo >= g.mu_min);
}
