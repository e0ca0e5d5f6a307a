#include "check/gain_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "check/sample_runs.hpp"
#include "model/friction.hpp"
#include "model/rigid_body_dynamics.hpp"
#include "trajectory/any_trajectory.hpp"

namespace skid::sim {
namespace {

constexpr int kReasons = static_cast<int>(GainReason::kCount);

std::uint32_t bit(GainReason r) { return 1u << static_cast<unsigned>(r); }

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

/// The state at zero tracking error on the reference at t: z = z_r, theta = theta_r, and the body velocity that
/// moves z as z_r_dot with omega = theta_r_dot (the true velocity of z, R*(theta) (vx, vy + d0 omega, omega)).
model::StateVector<double> reference_state(const model::VehicleParams<double>& vp,
                                           const trajectory::ReferenceSample<double>& ref) {
  const double th = ref.p[2], w = ref.dp[2], c = std::cos(th), s = std::sin(th);
  model::StateVector<double> x;
  x[model::kX] = ref.p[0] - vp.d0_m * c;
  x[model::kY] = ref.p[1] - vp.d0_m * s;
  x[model::kTheta] = th;
  x[model::kVx] = c * ref.dp[0] + s * ref.dp[1];
  x[model::kVy] = -s * ref.dp[0] + c * ref.dp[1] - vp.d0_m * w;
  x[model::kOmega] = w;
  return x;
}

/// The law's u at (ref, x), in paper mode (no actuator bounds); an adapting law with its initial estimates, the
/// nominal model's.
Eigen::Vector2d law(const control::IolController<double>& c, const trajectory::ReferenceSample<double>& ref,
                    const model::StateVector<double>& x) {
  return c.evaluate(ref, x, c.initial_state(ref, x), nullptr).u;
}

model::StateVector<double> plant_rate(const control::ControllerModel<double>& m, const model::StateVector<double>& x,
                                      const Eigen::Vector2d& u) {
  return model::state_derivative(m.vehicle, m.estimates, x, u[0], u[1]);
}

/// The nominal plant over one period T with u held (classical RK4 in steps of at most h_max).
model::StateVector<double> plant_over(const control::ControllerModel<double>& m, model::StateVector<double> x,
                                      const Eigen::Vector2d& u, double period_s, double h_max) {
  const int n = std::max(1, static_cast<int>(std::ceil(period_s / h_max - 1e-9)));
  const double h = period_s / n;
  for (int i = 0; i < n; ++i) {
    const model::StateVector<double> k1 = plant_rate(m, x, u);
    const model::StateVector<double> k2 = plant_rate(m, x + h / 2 * k1, u);
    const model::StateVector<double> k3 = plant_rate(m, x + h / 2 * k2, u);
    const model::StateVector<double> k4 = plant_rate(m, x + h * k3, u);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

template <int N, class F>
Eigen::Matrix<double, N, N> jacobian(const Eigen::Matrix<double, N, 1>& x0, double rel_step, const F& f) {
  Eigen::Matrix<double, N, N> J;
  for (int i = 0; i < N; ++i) {
    const double h = rel_step * std::max(1.0, std::fabs(x0[i]));
    Eigen::Matrix<double, N, 1> xp = x0, xm = x0;
    xp[i] += h;
    xm[i] -= h;
    J.col(i) = (f(xp) - f(xm)) / (2 * h);
  }
  return J;
}

// The decompositions run on dynamic-size matrices: one instantiation of each serves every size here (the
// fixed-size ones made this file take minutes to compile); the check runs at start-up, not in a loop.
std::vector<std::complex<double>> eigenvalues(const Eigen::MatrixXd& A) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  std::vector<std::complex<double>> v;
  for (Eigen::Index i = 0; i < A.rows(); ++i) v.push_back(es.eigenvalues()[i]);
  return v;
}

/// Singular values, largest first.
Eigen::VectorXd singular_values(const Eigen::MatrixXd& A) { return Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues(); }

Eigen::VectorXd symmetric_eigenvalues(const Eigen::MatrixXd& A) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues();
}

double max_real_part(const std::vector<std::complex<double>>& ev) {
  double m = -HUGE_VAL;
  for (const auto& z : ev) m = std::max(m, z.real());
  return m;
}

double spectral_radius(const std::vector<std::complex<double>>& ev) {
  double m = 0;
  for (const auto& z : ev) m = std::max(m, std::abs(z));
  return m;
}

/// Means of v over [t_i, t_i + window] (the last window ending at the end), from prefix sums (trapezoids).
std::vector<double> window_means(const std::vector<double>& v, double step_s, double window_s) {
  const std::size_t n = v.size();
  std::vector<double> cum(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) cum[i] = cum[i - 1] + 0.5 * (v[i - 1] + v[i]) * step_s;
  const auto w = static_cast<std::size_t>(std::max(1.0, std::round(window_s / step_s)));
  std::vector<double> m(n, 0.0);
  if (n < 2) {
    if (n == 1) m[0] = v[0];
    return m;
  }
  const std::size_t span = std::min(w, n - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = std::min(i, n - 1 - span);
    m[i] = (cum[a + span] - cum[a]) / (static_cast<double>(span) * step_s);
  }
  return m;
}

double worst_of(const GainPoint& p, GainReason r, const GainReport& rep) {
  switch (r) {
    case GainReason::kGainRank: return p.K_condition;
    case GainReason::kDeterminant: return rep.bracket;
    case GainReason::kExcitation: return -p.phi_mean;  // the smaller the worse
    case GainReason::kInternal: return p.eta_rate_mean;
    case GainReason::kClosedLoop: return p.closed_loop_max_re;
    case GainReason::kSampledLoop: return p.sampled_radius;
    case GainReason::kCount: break;
  }
  return 0;
}

}  // namespace

const char* to_string(GainReason r) {
  switch (r) {
    case GainReason::kGainRank: return "K(t) rank";
    case GainReason::kDeterminant: return "(27)";
    case GainReason::kExcitation: return "excitation";
    case GainReason::kInternal: return "internal dynamics";
    case GainReason::kClosedLoop: return "closed loop";
    case GainReason::kSampledLoop: return "sampled loop";
    case GainReason::kCount: break;
  }
  return "?";
}

double sampled_error_radius(double lambda_per_s, double period_s, int delay_periods) {
  const double c = period_s * lambda_per_s;
  if (delay_periods == 0) return std::fabs(1 - c);
  // z^2 - z + c = 0: z = (1 +- sqrt(1 - 4 c)) / 2.
  const double disc = 1 - 4 * c;
  if (disc >= 0) {
    const double r = std::sqrt(disc);
    return std::max(std::fabs(1 + r), std::fabs(1 - r)) / 2;
  }
  return std::sqrt(c);  // complex pair, |z|^2 = c
}

ZeroDynamicsMap zero_dynamics_map(const control::IolGains<double>& g, double vxd, double wd) {
  // (31)-(32) with (42): k12 k23 - k13 k22 = alpha1 wd (k11 k22 + k12^2) and
  // -(k11 k23 - k13 k21) = alpha2 vxd (k11 k22 + k12^2), so c11 = alpha1 wd, c21 = alpha2 vxd.
  const Eigen::Matrix<double, 2, 3> K = control::iol_output_gain(g, vxd, wd);
  const double det = K(0, 0) * K(1, 1) - K(0, 1) * K(1, 0);
  ZeroDynamicsMap m;
  m.c11 = (K(0, 1) * K(1, 2) - K(0, 2) * K(1, 1)) / det;   // (32)
  m.c21 = -(K(0, 0) * K(1, 2) - K(0, 2) * K(1, 0)) / det;  // (32), as (31) writes it
  return m;
}

double excitation(const control::IolGains<double>& g, double vxd, double wd) {
  return g.alpha1 * wd * wd + g.alpha2 * vxd * vxd;  // eq. (43)
}

double internal_dynamics_rate(const control::ControllerModel<double>& model, const control::IolGains<double>& g,
                              double vxd, double vyd, double wd) {
  const model::VehicleParams<double>& p = model.vehicle;
  const double beta = model.estimates.beta, mu = model.estimates.mu;
  const ZeroDynamicsMap c = zero_dynamics_map(g, vxd, wd);
  // (33): d eta / dt = -(vxd + e1)(wd + e2) - F_y(v) / m - vyd_dot with (e1, e2, e3) = (c11, c21, 1) eta.
  // F_y of (6) depends on vy and omega only: mu m g / (a + b) (b tanh(beta (vy + a w)) + a tanh(beta (vy - b w))).
  const double s1 = 1 / std::cosh(beta * (vyd + p.a_m * wd)), s3 = 1 / std::cosh(beta * (vyd - p.b_m * wd));
  const double k = mu * p.mass_kg * p.gravity_mps2 / (p.a_m + p.b_m) * beta;
  const double dFy_dvy = k * (p.b_m * s1 * s1 + p.a_m * s3 * s3);
  const double dFy_dw = k * p.a_m * p.b_m * (s1 * s1 - s3 * s3);
  const double kinematic = -(c.c11 * wd + c.c21 * vxd);  // = -phi of (43), (46)
  return kinematic - (dFy_dw * c.c21 + dFy_dvy) / p.mass_kg;
}

std::vector<std::complex<double>> closed_loop_eigenvalues(const control::ControllerModel<double>& model,
                                                          const control::IolGains<double>& g,
                                                          const trajectory::ReferenceSample<double>& ref,
                                                          double fd_step) {
  const control::IolController<double> ctrl(model, g);
  const model::StateVector<double> xr = reference_state(model.vehicle, ref);
  // x_dot = f(x, u(ref, x)) of (1), (4)-(7) with (15), (25), linearised at the reference state.
  const Mat6 A = jacobian<6>(xr, fd_step, [&](const Vec6& x) { return Vec6(plant_rate(model, x, law(ctrl, ref, x))); });
  return eigenvalues(A);
}

std::vector<std::complex<double>> sampled_loop_eigenvalues(const control::ControllerModel<double>& model,
                                                           const control::IolGains<double>& g,
                                                           const trajectory::ReferenceSample<double>& ref,
                                                           double period_s, int delay_periods, double fd_step) {
  const control::IolController<double> ctrl(model, g);
  const model::StateVector<double> xr = reference_state(model.vehicle, ref);
  const double h_max = std::min(period_s, 2.5e-4);  // RK4 within the friction's stiffness (beta mu g ~ 1e3 1/s)
  if (delay_periods == 0) {
    // x_k -> x_{k+1}: u(ref(t_k), x_k) held over the period (zero-order hold).
    const Mat6 M = jacobian<6>(
        xr, fd_step, [&](const Vec6& x) { return Vec6(plant_over(model, x, law(ctrl, ref, x), period_s, h_max)); });
    return eigenvalues(M);
  }
  // (x_k, u_{k-1}) -> (x_{k+1}, u_k): the torques computed from x_k act over the next period.
  using Vec8 = Eigen::Matrix<double, 8, 1>;
  Vec8 z0;
  z0 << xr, law(ctrl, ref, xr);
  const Eigen::Matrix<double, 8, 8> M = jacobian<8>(z0, fd_step, [&](const Vec8& z) {
    const Vec6 x = z.head<6>();
    Vec8 out;
    out << plant_over(model, x, z.tail<2>(), period_s, h_max), law(ctrl, ref, x);
    return out;
  });
  return eigenvalues(M);
}

GainReport check_gains(const Scenario& sc, const GainCheckOptions& options) {
  const control::IolGains<double>& g = sc.robot.controllers.iol;
  const control::ControllerModel<double> model = sc.controller_model();
  GainReport r;
  r.scenario = sc.robot.name;
  r.step_s = options.step_s;
  r.window_s = options.window_s;
  r.min_phi_mean = options.min_phi_mean;
  r.duration_s = sc.robot.duration_s;
  r.period_s = 1.0 / sc.robot.timing.rate_hz;
  r.delay_periods = sc.robot.timing.actuation_delay_periods;
  r.det_min = g.det_min;
  r.bracket = g.k11 * g.k22 + g.k12 * g.k12;  // k11 k22 - k12 k21 with k21 = -k12, (27), (42)
  const double m = model.vehicle.mass_kg, J = model.vehicle.inertia_kgm2;
  Eigen::Matrix2d KG;  // K G of (24): G = [1/m 0; 0 1/J; 0 0] of (21)
  KG << g.k11 / m, g.k12 / J, -g.k12 / m, g.k22 / J;
  const Eigen::VectorXd sv_kg = singular_values(KG);
  r.KG_sigma_min = sv_kg[1];
  r.KG_condition = sv_kg[0] / sv_kg[1];
  r.K0_eigenvalues = symmetric_eigenvalues(g.K0);
  r.Kp_eigenvalues = symmetric_eigenvalues(g.Kp);
  const double T = r.period_s;
  auto radius = [&](auto const& ev, int delay) {
    double worst = 0;
    for (int i = 0; i < ev.size(); ++i) worst = std::max(worst, sampled_error_radius(ev[i], T, delay));
    return worst;
  };
  r.inner_radius = radius(r.K0_eigenvalues, 0);
  r.outer_radius = radius(r.Kp_eigenvalues, 0);
  r.inner_radius_delayed = radius(r.K0_eigenvalues, 1);
  r.outer_radius_delayed = radius(r.Kp_eigenvalues, 1);

  const auto traj = std::make_unique<trajectory::AnyTrajectory<double>>();
  if (const config::ConfigError e = traj->init(sc.robot.trajectory); !e.ok())
    throw std::invalid_argument(std::string("check: the scenario's trajectory is invalid: ") + e.field);
  const long long n = std::llround(sc.robot.duration_s / options.step_s);
  std::vector<double> phi, eta;
  for (long long i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) * options.step_s;
    const trajectory::ReferenceSample<double> ref = traj->sample(t);
    const model::StateVector<double> xr = reference_state(model.vehicle, ref);  // the outer loop at zero error
    GainPoint p;
    p.t_s = t;
    const control::OuterLoopOutput<double> ol =
        control::iol_outer_loop(model.vehicle, g.Kp, g.kinematics, ref, xr, {}, g.k_lateral);
    p.vxd_mps = ol.vd[0];
    p.wd_radps = ol.vd[2];
    p.phi = excitation(g, ol.vd[0], ol.vd[2]);
    p.eta_rate = internal_dynamics_rate(model, g, ol.vd[0], ol.vd[1], ol.vd[2]);
    const Eigen::VectorXd sv = singular_values(control::iol_output_gain(g, ol.vd[0], ol.vd[2]));
    p.K_sigma_min = sv[1];
    p.K_condition = sv[0] / sv[1];
    p.closed_loop_max_re = max_real_part(closed_loop_eigenvalues(model, g, ref, options.fd_step));
    p.sampled_radius = spectral_radius(sampled_loop_eigenvalues(model, g, ref, T, r.delay_periods, options.fd_step));
    phi.push_back(p.phi);
    eta.push_back(p.eta_rate);
    r.points.push_back(p);
  }
  const std::vector<double> phi_mean = window_means(phi, options.step_s, options.window_s);
  const std::vector<double> eta_mean = window_means(eta, options.step_s, options.window_s);
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    GainPoint& p = r.points[i];
    p.phi_mean = phi_mean[i];
    p.eta_rate_mean = eta_mean[i];
    if (p.K_condition > options.max_condition) p.reasons |= bit(GainReason::kGainRank);
    if (!(std::fabs(r.bracket) > options.det_margin * g.det_min)) p.reasons |= bit(GainReason::kDeterminant);
    if (p.phi_mean < options.min_phi_mean && p.eta_rate_mean > -options.min_phi_mean)
      p.reasons |= bit(GainReason::kExcitation);
    if (p.eta_rate_mean > 0) p.reasons |= bit(GainReason::kInternal);
    if (!(p.closed_loop_max_re <= options.max_growth_per_s)) p.reasons |= bit(GainReason::kClosedLoop);
    if (!(p.sampled_radius <= std::exp(options.max_growth_per_s * T))) p.reasons |= bit(GainReason::kSampledLoop);
  }
  for (int k = 0; k < kReasons; ++k) {
    const auto reason = static_cast<GainReason>(k);
    for (const auto& [first, last] :
         runs_where(r.points, [&](const GainPoint& p) { return (p.reasons & bit(reason)) != 0; })) {
      GainStretch cur{r.points[first].t_s, r.points[last].t_s, reason, worst_of(r.points[first], reason, r),
                      r.points[first].t_s};
      for (std::size_t i = first; i <= last; ++i) {
        const double w = worst_of(r.points[i], reason, r);
        if (w > cur.worst) {
          cur.worst = w;
          cur.worst_t_s = r.points[i].t_s;
        }
      }
      r.stretches.push_back(cur);
    }
  }
  std::stable_sort(r.stretches.begin(), r.stretches.end(),
                   [](const GainStretch& a, const GainStretch& b) { return a.t0_s < b.t0_s; });
  return r;
}

std::string describe(const GainStretch& s, const GainReport& r) {
  char buf[240];
  switch (s.reason) {
    case GainReason::kGainRank:
      std::snprintf(buf, sizeof buf, "K(t) of (23) nearly rank-deficient (condition %.3g)", s.worst);
      break;
    case GainReason::kDeterminant:
      std::snprintf(buf, sizeof buf, "k11 k22 - k12 k21 = %.3g of (27) within %.0f x det_min = %.3g", r.bracket,
                    GainCheckOptions{}.det_margin, r.det_min);
      break;
    case GainReason::kExcitation:
      std::snprintf(buf, sizeof buf,
                    "phi of (43) not exciting and eta not damped by the friction: mean phi %.3g 1/s over %.3g s "
                    "(alpha1 omega_d^2 + alpha2 v_xd^2)",
                    -s.worst, r.window_s);
      break;
    case GainReason::kInternal:
      std::snprintf(buf, sizeof buf, "internal dynamics eta = e3 grow: mean rate %+.3g 1/s over %.3g s", s.worst,
                    r.window_s);
      break;
    case GainReason::kClosedLoop:
      std::snprintf(buf, sizeof buf,
                    "closed loop linearised along the reference unstable: eigenvalue with real part %+.3g 1/s",
                    s.worst);
      break;
    case GainReason::kSampledLoop:
      std::snprintf(buf, sizeof buf, "sampled loop at %.6g Hz (delay %d) unstable: spectral radius %.4f per period",
                    1 / r.period_s, r.delay_periods, s.worst);
      break;
    case GainReason::kCount:
      buf[0] = '\0';
      break;
  }
  return buf;
}

std::string GainReport::verdict() const {
  if (stretches.empty()) return "gains: margin";
  char buf[48];
  std::snprintf(buf, sizeof buf, "gains: no margin from t = %.2f s: ", stretches.front().t0_s);
  return buf + describe(stretches.front(), *this);
}

std::string GainReport::text() const {
  std::string s;
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "IOL gains along the reference at zero error on the nominal model, every %.3g s; sampled at T = %.6g s, "
                "delay %d period(s)\n",
                step_s, period_s, delay_periods);
  s += buf;
  std::snprintf(buf, sizeof buf,
                "(27): k11 k22 - k12 k21 = %.4g (det_min %.3g); K G of (24): sigma_min %.4g, condition %.4g\n", bracket,
                det_min, KG_sigma_min, KG_condition);
  s += buf;
  if (!points.empty()) {
    const auto by = [&](auto key) {
      return *std::min_element(points.begin(), points.end(),
                               [&](const GainPoint& a, const GainPoint& b) { return key(a) < key(b); });
    };
    const GainPoint kmin = by([](const GainPoint& p) { return p.K_sigma_min; });
    const GainPoint kcond = by([](const GainPoint& p) { return -p.K_condition; });
    const GainPoint pmin = by([](const GainPoint& p) { return p.phi; });
    const GainPoint pmean = by([](const GainPoint& p) { return p.phi_mean; });
    const GainPoint emax = by([](const GainPoint& p) { return -p.eta_rate; });
    const GainPoint emean = by([](const GainPoint& p) { return -p.eta_rate_mean; });
    const GainPoint cl = by([](const GainPoint& p) { return -p.closed_loop_max_re; });
    const GainPoint sl = by([](const GainPoint& p) { return -p.sampled_radius; });
    std::snprintf(buf, sizeof buf, "K(t) of (23): smallest sigma_min %.4g at t = %.2f s, largest condition %.4g at t = %.2f s\n",
                  kmin.K_sigma_min, kmin.t_s, kcond.K_condition, kcond.t_s);
    s += buf;
    std::snprintf(buf, sizeof buf,
                  "phi of (43): min %.4g 1/s at t = %.2f s; smallest mean over %.3g s %.4g 1/s from t = %.2f s\n",
                  pmin.phi, pmin.t_s, window_s, pmean.phi_mean, pmean.t_s);
    s += buf;
    if (pmean.phi_mean < min_phi_mean) {
      // Where (43) is short of min_phi_mean, whether the friction's slope damps eta instead (then not flagged).
      double a_worst = -std::numeric_limits<double>::infinity();
      for (const GainPoint& p : points)
        if (p.phi_mean < min_phi_mean) a_worst = std::max(a_worst, p.eta_rate_mean);
      std::snprintf(buf, sizeof buf,
                    "  where the mean of phi is below %.3g 1/s, the largest mean of a over %.3g s is %+.4g 1/s: %s\n",
                    min_phi_mean, window_s, a_worst,
                    a_worst <= -min_phi_mean ? "the friction's lateral slope damps eta there (not flagged)"
                                             : "eta is damped by neither (flagged)");
      s += buf;
    }
    std::snprintf(buf, sizeof buf,
                  "internal dynamics d eta/dt = a eta: largest a %+.4g 1/s at t = %.2f s; largest mean over %.3g s "
                  "%+.4g 1/s from t = %.2f s\n",
                  emax.eta_rate, emax.t_s, window_s, emean.eta_rate_mean, emean.t_s);
    s += buf;
    std::snprintf(buf, sizeof buf,
                  "closed loop: largest real part of eig A(t) %+.4g 1/s at t = %.2f s; sampled loop: largest spectral "
                  "radius %.6f at t = %.2f s\n",
                  cl.closed_loop_max_re, cl.t_s, sl.sampled_radius, sl.t_s);
    s += buf;
  }
  std::snprintf(buf, sizeof buf,
                "error dynamics e_{k+1} = (I - T K) e_k: inner K0 radius %.4f (one-period delay %.4f), outer Kp "
                "radius %.4f (one-period delay %.4f)\n",
                inner_radius, inner_radius_delayed, outer_radius, outer_radius_delayed);
  s += buf;
  if (!stretches.empty()) {
    s += "\n| from [s] | to [s] | no margin | worst at [s] |\n|---|---|---|---|\n";
    for (const GainStretch& st : stretches) {
      std::snprintf(buf, sizeof buf, "| %.2f | %.2f | %s | %.2f |\n", st.t0_s, st.t1_s, describe(st, *this).c_str(),
                    st.worst_t_s);
      s += buf;
    }
    s += "\n";
  }
  s += verdict() + "\n";
  return s;
}

}  // namespace skid::sim
