// The gain checks of skid-sim check against hand-computed cases: the sampled error dynamics' roots, the
// zero-dynamics map of (31)-(32) against the inverse of H of (30), the internal dynamics' rate against finite
// differences of (33), the closed loop on a straight line (eigenvalues known in closed form), the excitation flagged
// only where the friction does not damp eta either, and the figure-eights'
// gain sets (two that diverge when run, the paper's that tracks).
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "check/gain_check.hpp"
#include "model/friction.hpp"
#include "scenario/scenario_parser.hpp"
#include "sim/controller_factory.hpp"
#include "sim/run.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;

namespace {

sim::Scenario straight_line(const std::string& iol, double rate_hz = 500, int delay = 0, const char* mu_hat = "0.9") {
  return sim::parse_scenario(
      "name: t\nduration_s: 4\ninitial_state: {vx_mps: 1}\n"
      "trajectory: {type: polynomial, x_coeffs: [0, 1], y_coeffs: [0]}\n"
      "terrain: {type: constant, mu: 0.9, fr: 0.1}\nestimates: {mu: " + std::string(mu_hat) + ", fr: 0.1, beta: 100}\n"
      "controllers: {iol: " + iol + "}\n"
      "timing: {substep_s: 1.0e-4, rate_hz: " + std::to_string(rate_hz) +
          ", actuation_delay_periods: " + std::to_string(delay) + "}\n",
      "test.yaml");
}

sim::Scenario figure_eight(const std::string& gains) {
  sim::Scenario sc = sim::load_scenario(SKID_SOURCE_DIR "/scenarios/paper-figure-eight.yaml");
  const std::string text = "controllers: {iol: " + gains + "}\n";
  const sim::Scenario over = sim::parse_scenario("name: g\nduration_s: 60\ninitial_state: {}\n"
                                                 "trajectory: {type: polynomial}\n" + text, "gains.yaml");
  sc.robot.controllers.iol = over.robot.controllers.iol;
  return sc;
}

std::vector<double> sorted_real(const std::vector<std::complex<double>>& ev) {
  std::vector<double> r;
  for (const auto& z : ev) r.push_back(z.real());
  std::sort(r.begin(), r.end());
  return r;
}

}  // namespace

TEST_GROUP(GainCheck){};

TEST(GainCheck, SampledErrorDynamicsRoots) {
  // Delay 0: e_{k+1} = (1 - T lambda) e_k.
  DOUBLES_EQUAL(0.92, sim::sampled_error_radius(40, 0.002, 0), 1e-12);
  DOUBLES_EQUAL(1.5, sim::sampled_error_radius(250, 0.01, 0), 1e-12);  // T lambda = 2.5 > 2: unstable
  DOUBLES_EQUAL(1.0, sim::sampled_error_radius(200, 0.01, 0), 1e-12);  // the boundary T lambda = 2
  // Delay 1: z^2 - z + T lambda = 0. T lambda = 0.16: z = 0.8, 0.2; T lambda = 0.5: |z| = sqrt(0.5);
  // T lambda = 1: |z| = 1, the boundary (half the undelayed one).
  DOUBLES_EQUAL(0.8, sim::sampled_error_radius(16, 0.01, 1), 1e-12);
  DOUBLES_EQUAL(std::sqrt(0.5), sim::sampled_error_radius(50, 0.01, 1), 1e-12);
  DOUBLES_EQUAL(1.0, sim::sampled_error_radius(100, 0.01, 1), 1e-12);
  CHECK_TRUE(sim::sampled_error_radius(150, 0.01, 1) > 1);
  CHECK_TRUE(sim::sampled_error_radius(150, 0.01, 0) < 1);
}

TEST(GainCheck, ZeroDynamicsMapIsTheInverseOfH) {
  // (30): (eta, y) = H e; on y = 0, e = H^-1 (eta, 0, 0): (e1, e2) = (c11, c21) eta; (42) gives c11 = alpha1 omega_d,
  // c21 = alpha2 v_xd.
  control::IolGains<double> g;
  g.k11 = 70;
  g.k12 = -13;
  g.k22 = 120;
  g.alpha1 = 1.7;
  g.alpha2 = 0.6;
  const double vxd = 1.3, wd = -0.4;
  const Eigen::Matrix<double, 2, 3> K = control::iol_output_gain(g, vxd, wd);
  Eigen::Matrix3d H;
  H << 0, 0, 1, K.row(0), K.row(1);
  const Eigen::Vector3d e = H.inverse() * Eigen::Vector3d(1, 0, 0);
  const sim::ZeroDynamicsMap c = sim::zero_dynamics_map(g, vxd, wd);
  DOUBLES_EQUAL(e[0], c.c11, 1e-12);
  DOUBLES_EQUAL(e[1], c.c21, 1e-12);
  DOUBLES_EQUAL(1.7 * wd, c.c11, 1e-12);
  DOUBLES_EQUAL(0.6 * vxd, c.c21, 1e-12);
  DOUBLES_EQUAL(1.7 * wd * wd + 0.6 * vxd * vxd, sim::excitation(g, vxd, wd), 1e-12);
}

TEST(GainCheck, InternalDynamicsRateMatchesFiniteDifferencesOf33) {
  control::ControllerModel<double> m;
  m.estimates = {0.9, 0.1, 100};
  control::IolGains<double> g;
  g.alpha1 = 2;
  g.alpha2 = 0.3;
  const double vxd = 0.8, vyd = -0.004, wd = 0.01;  // near-straight: the friction's slope matters
  const sim::ZeroDynamicsMap c = sim::zero_dynamics_map(g, vxd, wd);
  auto eta_dot = [&](double eta) {  // (33) without vyd_dot (exogenous for the inner loop)
    const double vx = vxd + c.c11 * eta, w = wd + c.c21 * eta, vy = vyd + eta;
    return -vx * w - model::dissipative_forces(m.vehicle, m.estimates, vx, vy, w).Fy_n / m.vehicle.mass_kg;
  };
  const double h = 1e-7;
  const double fd = (eta_dot(h) - eta_dot(-h)) / (2 * h);
  DOUBLES_EQUAL(fd, sim::internal_dynamics_rate(m, g, vxd, vyd, wd), 1e-5 * std::fabs(fd));
  // Without friction slope (a turn that saturates tanh), the rate is the paper's -phi of (46).
  const double turn = sim::internal_dynamics_rate(m, g, vxd, 0, 1.0);
  DOUBLES_EQUAL(-sim::excitation(g, vxd, 1.0), turn, 1e-9);
}

TEST(GainCheck, StraightLineClosedLoopEigenvalues) {
  // X = t, heading 0, alpha2 = 0: k13 = k23 = 0 (omega_d = 0), so y = (k11 e1 + k12 e2, -k12 e1 + k22 e2) decays at
  // K0's rates; p~x and p~theta at Kp's; the lateral velocity relaxes at the friction's slope
  // dF_y/dvy / m = mu g beta (tanh' = 1 at zero lateral slip); and the lateral error of z is not restored (eigenvalue
  // 0: v_yd = -kp p~y of (15) asks for a lateral velocity no input gives).
  const sim::Scenario sc =
      straight_line("{Kp: [4, 5, 6], K0: [15, 20], alpha1: 2, alpha2: 0, k11: 100, k12: -10, k22: 100}");
  const auto traj = sc.robot.trajectory;
  trajectory::AnyTrajectory<double> any;
  CHECK_TRUE(any.init(traj).ok());
  const std::vector<double> re =
      sorted_real(sim::closed_loop_eigenvalues(sc.controller_model(), sc.robot.controllers.iol, any.sample(2.0)));
  const double friction = -0.9 * 9.81 * 100;
  const double expected[6] = {friction, -20, -15, -6, -4, 0};
  for (int i = 0; i < 6; ++i) DOUBLES_EQUAL(expected[i], re[static_cast<std::size_t>(i)], 1e-3 * (1 + std::fabs(expected[i])));
}

TEST(GainCheck, LateralFeedbackRestoresTheLateralModeOnAStraightLine) {
  // As above, with k_lateral > 0 and the exact point kinematics (so that y of (26) decays exactly, decoupled).
  // On y = 0, vx = v_xd and omega = omega_d = -kp_theta p~_theta - k_lateral v l; p~x decays at -kp_x, and the
  // lateral error l of z, the heading error and the lateral velocity obey (body and world frames agree at theta = 0)
  //   l_dot = v p~_theta + vy + d0 omega,   p~_theta_dot = omega,   vy_dot = -v omega - mu g beta vy,
  // with the friction's slope as above (dF_y/domega = 0 at zero slip). Its three eigenvalues, with -K0's and -kp_x,
  // are the six of the full plant's Jacobian. Without vy this is s^2 + (kp_theta + d0 k v) s + k v^2 (the law's
  // comment).
  const sim::Scenario sc = straight_line(
      "{Kp: [4, 5, 6], K0: [15, 20], alpha1: 2, alpha2: 0, k11: 100, k12: -10, k22: 100, kinematics: exact, "
      "k_lateral: 2.5}");
  trajectory::AnyTrajectory<double> any;
  CHECK_TRUE(any.init(sc.robot.trajectory).ok());
  const std::vector<std::complex<double>> ev =
      sim::closed_loop_eigenvalues(sc.controller_model(), sc.robot.controllers.iol, any.sample(2.0));
  const double v = 1, kth = 6, k = 2.5, d0 = sc.controller_model().vehicle.d0_m, slope = 0.9 * 9.81 * 100;
  const double w_l = -k * v, w_th = -kth;  // omega = w_l l + w_th p~_theta
  Eigen::Matrix3d A;                        // states (l, p~_theta, vy)
  A << d0 * w_l, v + d0 * w_th, 1,  //
      w_l, w_th, 0,                 //
      -v * w_l, -v * w_th, -slope;
  const Eigen::Vector3cd reduced = A.eigenvalues();
  std::vector<std::complex<double>> expected = {-15.0, -20.0, -4.0, reduced[0], reduced[1], reduced[2]};
  CHECK_EQUAL(expected.size(), ev.size());
  for (const std::complex<double>& z : expected) {
    double nearest = 1e300;
    for (const std::complex<double>& e : ev) nearest = std::min(nearest, std::abs(e - z));
    DOUBLES_EQUAL(0.0, nearest, 1e-3 * (1 + std::abs(z)));
  }
  // No marginal mode left: the slowest is near -k v^2 / (kp_theta + d0 k v) = -0.39 1/s.
  for (const std::complex<double>& e : ev) CHECK(e.real() < -0.3);
}

TEST(GainCheck, ExcitationIsFlaggedOnlyWhereTheFrictionDoesNotDampEtaEither) {
  // A straight line with alpha2 = 0: omega_d = 0, so phi of (43) is 0 throughout. With mu_hat = 0.9 the lateral
  // slope of (6) damps eta at a = -mu g beta (tanh' = 1 at zero slip): the report says (43) is short and not
  // flagged. With mu_hat = 0 nothing damps eta (a = -phi = 0): no margin, for the excitation.
  const std::string gains = "{Kp: [4, 4, 4], K0: [15, 15], alpha1: 2, alpha2: 0, k11: 100, k12: -10, k22: 100}";
  const sim::GainReport damped = sim::check_gains(straight_line(gains));
  for (const auto& p : damped.points) {
    DOUBLES_EQUAL(0, p.phi, 1e-12);
    DOUBLES_EQUAL(-0.9 * 9.81 * 100, p.eta_rate, 1e-6 * 0.9 * 9.81 * 100);
  }
  STRCMP_EQUAL("gains: margin", damped.verdict().c_str());
  CHECK_TRUE(damped.text().find("the friction's lateral slope damps eta there (not flagged)") != std::string::npos);

  const sim::GainReport bare = sim::check_gains(straight_line(gains, 500, 0, "0"));
  for (const auto& p : bare.points) DOUBLES_EQUAL(0, p.eta_rate, 1e-12);
  CHECK_FALSE(bare.margin());
  STRCMP_EQUAL("excitation", sim::to_string(bare.stretches.front().reason));
  DOUBLES_EQUAL(0.0, bare.stretches.front().t0_s, 1e-12);
  CHECK_TRUE(bare.text().find("eta is damped by neither (flagged)") != std::string::npos);
}

TEST(GainCheck, SampledLoopFlagsAFastInnerLoopAtALowRate) {
  // K0 = 250 at 100 Hz: T lambda = 2.5, the analytic error dynamics has radius 1.5; the continuous loop is stable.
  const std::string gains = "{Kp: [4, 4, 4], K0: [250, 250], alpha1: 2, alpha2: 0, k11: 100, k12: -10, k22: 100}";
  const sim::GainReport slow = sim::check_gains(straight_line(gains, 100));
  DOUBLES_EQUAL(1.5, slow.inner_radius, 1e-12);
  bool sampled = false, closed = false;
  for (const auto& s : slow.stretches) {
    sampled |= s.reason == sim::GainReason::kSampledLoop;
    closed |= s.reason == sim::GainReason::kClosedLoop;
  }
  CHECK_TRUE(sampled);
  CHECK_FALSE(closed);
  // At 500 Hz (T lambda = 0.5) the same gains keep their margin in the sampled loop.
  const sim::GainReport fast = sim::check_gains(straight_line(gains, 500));
  DOUBLES_EQUAL(0.5, fast.inner_radius, 1e-12);
  for (const auto& s : fast.stretches) CHECK_TRUE(s.reason != sim::GainReason::kSampledLoop);
}

TEST(GainCheck, FigureEightFlagsTheDivergingGainSetsAndPassesThePapers) {
  const sim::GainReport paper =
      sim::check_gains(figure_eight("{Kp: [40, 40, 40], K0: [40, 40], alpha1: 2, alpha2: 0, k11: 100, k12: -10, k22: 100}"));
  STRCMP_EQUAL("gains: margin", paper.verdict().c_str());
  const sim::GainReport a =
      sim::check_gains(figure_eight("{Kp: [40, 40, 40], K0: [40, 40], alpha1: 2, alpha2: 1, k11: 100, k12: -10, k22: 100}"));
  CHECK_FALSE(a.margin());
  STRCMP_EQUAL("closed loop", sim::to_string(a.stretches.front().reason));
  DOUBLES_EQUAL(0.0, a.stretches.front().t0_s, 1e-12);
  const sim::GainReport b =
      sim::check_gains(figure_eight("{Kp: [5, 5, 5], K0: [10, 10], alpha1: 2, alpha2: 0.1, k11: 100, k12: -10, k22: 100}"));
  CHECK_FALSE(b.margin());
  STRCMP_EQUAL("closed loop", sim::to_string(b.stretches.front().reason));
}

TEST(GainCheck, ASlowerFigureEightStillPassesThePapersGains) {
  // X = 5 sin(w t), Y = 2.5 sin(2 w t) with a period of 30 s (the repository's eight takes 20 s): phi of (43) with
  // alpha2 = 0 stays below 0.01 1/s over 2 s around each crossing, where the friction damps eta instead.
  const double w = 2 * M_PI / 30;
  std::string waypoints, sep;
  for (int k = 0; k <= 60; ++k) {
    char buf[80];
    std::snprintf(buf, sizeof buf, "[%d, %.6f, %.6f]", k, 5 * std::sin(w * k), 2.5 * std::sin(2 * w * k));
    waypoints += sep + buf;
    sep = ", ";
  }
  char head[400];
  std::snprintf(head, sizeof head,
                "name: eight30\nduration_s: 60\ninitial_state: {theta_rad: %.9f, vx_mps: %.9f}\n"
                "trajectory: {type: spline, start_velocity_mps: [%.9f, %.9f], waypoints: [",
                std::atan2(5 * w, 5 * w), std::hypot(5 * w, 5 * w), 5 * w, 5 * w);
  const sim::Scenario sc = sim::parse_scenario(
      std::string(head) + waypoints + "]}\nterrain: {type: constant, mu: 0.9, fr: 0.1}\n"
      "controllers: {iol: {Kp: [40, 40, 40], K0: [40, 40], alpha1: 2, alpha2: 0, k11: 100, k12: -10, k22: 100}}\n",
      "eight30.yaml");
  const sim::GainReport r = sim::check_gains(sc);
  double smallest_phi_mean = 1e9;
  for (const auto& p : r.points) smallest_phi_mean = std::min(smallest_phi_mean, p.phi_mean);
  CHECK_TRUE(smallest_phi_mean < 0.01);  // the excitation alone would have flagged it
  STRCMP_EQUAL("gains: margin", r.verdict().c_str());
}

TEST(GainCheck, FigureEightFlaggedSetDivergesWhenRun) {
  // The check's warning is borne out: alpha = (2, 1) with Kp = K0 = 40 I leaves the path within 1.5 s in paper mode.
  const sim::Scenario sc =
      figure_eight("{Kp: [40, 40, 40], K0: [40, 40], alpha1: 2, alpha2: 1, k11: 100, k12: -10, k22: 100}");
  auto ctrl = sim::make_controller(sc, control::ControllerKind::kIol);
  const sim::RunResult r = sim::run_scenario(sc, sim::Mode::kPaper, *ctrl, nullptr);
  CHECK_FALSE(r.completed);
  CHECK_TRUE(r.t_end_s < 1.5);
}
