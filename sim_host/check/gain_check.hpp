// `skid-sim check`, second part: whether the IOL gains of a scenario have a margin along its reference
// (docs/tuning.md, "Gain checks").
//
// Along the reference at zero tracking error on the nominal model (the controller's vehicle and friction
// estimates), sampled every step_s, the check evaluates
//   - K(t) of (23) with the structure (42): its smallest singular value and condition number (K has full row rank
//     so that y = K e of (22) is an output of all of e's directions the inputs act on), and the constant K G of
//     (24) with the bracket of (27) against controllers.iol.det_min;
//   - phi(t) = alpha1 omega_d^2 + alpha2 v_xd^2 of (43): its minimum, where, and its mean over a sliding window
//     (the persistency of excitation Proposition 1 assumes). A window short of it is flagged only where the
//     internal dynamics below are not damped either: the paper's proof damps eta by phi alone, but the friction's
//     lateral slope in (33) damps it too (about -mu g beta = -880 1/s on a straight stretch, where phi of alpha1
//     omega_d^2 vanishes), and a design that tracks on it has its margin there;
//   - the internal dynamics eta = e3 of (28)-(35) linearised about eta = 0 on the zero-dynamics manifold y = 0:
//     d eta/dt = a(t) eta with a = -phi - (dF_y/de . (c11, c21, 1)) / m, c11 = alpha1 omega_d, c21 = alpha2 v_xd
//     (H^-1 of (31)-(32) with (42)); the paper's -phi of (46) is a without the friction's slope;
//   - the closed loop linearised along the reference (the nominal plant (1), (4)-(7) with the law (15), (25)):
//     the largest real part of the eigenvalues of its Jacobian A(t) (the continuous loop, paper mode) and the
//     spectral radius of the sampled loop's one-period map at T = 1 / timing.rate_hz with the zero-order hold and
//     timing.actuation_delay_periods (firmware mode);
//   - the analytic sampled error dynamics: e_{k+1} = (I - T K) e_k for K = K0 (inner loop, (26)) and K = Kp (outer
//     loop, (18)) and, with a one-period delay, e_{k+1} = e_k - T K e_{k-1} (roots of z^2 - z + T lambda).
// Stretches without margin are reported with the time and the reason; the report ends with one line,
// `gains: margin` or `gains: no margin from t = ... s: <reason>`. The gain checks are the IOL's; the baselines'
// gains are not checked.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/iol_controller.hpp"
#include "scenario/scenario.hpp"
#include "trajectory/reference_sample.hpp"

namespace skid::sim {

/// Why the gains have no margin at a sample (bits of GainPoint::reasons).
enum class GainReason : std::uint8_t {
  kGainRank = 0,      ///< K(t) of (23) nearly rank-deficient (condition above the limit)
  kDeterminant,       ///< the bracket of (27) within the margin of det_min
  kExcitation,        ///< phi of (43) not exciting over the window, and eta not damped by the friction either
  kInternal,          ///< the linearised internal dynamics grow over the window
  kClosedLoop,        ///< the continuous closed loop linearised along the reference is unstable
  kSampledLoop,       ///< the sampled closed loop's one-period map has spectral radius > 1
  kCount
};

const char* to_string(GainReason r);

struct GainCheckOptions {
  double step_s = 0.01;           ///< sampling of the reference [s]
  double window_s = 2.0;          ///< window of the persistency-of-excitation and growth means [s]
  /// Smallest mean of phi over the window [1/s] (a 100 s time constant); a window below it has no margin when
  /// the mean of a(t) over it is above -min_phi_mean too (eta damped at that rate by neither).
  double min_phi_mean = 0.01;
  double max_condition = 1e3;     ///< largest condition number of K(t)
  double det_margin = 10;         ///< the bracket of (27) must exceed det_margin * det_min
  /// The largest growth rate tolerated [1/s]: the closed loop's largest real part, and ln(spectral radius) / T of
  /// the sampled loop, must stay at or below it. The IOL's linearised loop has a marginal mode (eigenvalue 0: the
  /// lateral error of z, docs/tuning.md) that a zero tolerance would flag for every gain.
  double max_growth_per_s = 1e-3;
  double fd_step = 1e-6;          ///< relative finite-difference step of the Jacobians
};

/// The checks at one sample.
struct GainPoint {
  double t_s = 0;
  double vxd_mps = 0, wd_radps = 0;   ///< v_d of (15) at zero error
  double phi = 0;                     ///< (43) [1/s]
  double phi_mean = 0;                ///< mean of phi over [t, t + window] [1/s]
  double eta_rate = 0;                ///< a(t) of the linearised internal dynamics [1/s]
  double eta_rate_mean = 0;           ///< mean of a over [t, t + window] [1/s]
  double K_sigma_min = 0, K_condition = 0;  ///< of K(t), (23)
  double closed_loop_max_re = 0;      ///< largest real part of eig A(t) [1/s]
  double sampled_radius = 0;          ///< spectral radius of the sampled loop's one-period map
  std::uint32_t reasons = 0;          ///< bits 1 << GainReason
};

struct GainStretch {
  double t0_s = 0, t1_s = 0;
  GainReason reason = GainReason::kGainRank;
  double worst = 0;
  double worst_t_s = 0;
};

/// The spectral radius of e_{k+1} = (1 - T lambda) e_k (delay 0) or e_{k+1} = e_k - T lambda e_{k-1} (delay 1):
/// the largest |z| of z - 1 + T lambda = 0, or of z^2 - z + T lambda = 0.
double sampled_error_radius(double lambda_per_s, double period_s, int delay_periods);

/// c11 and c21 of (32) under (42): e1 = c11 eta, e2 = c21 eta on y = 0.
struct ZeroDynamicsMap {
  double c11 = 0, c21 = 0;
};
ZeroDynamicsMap zero_dynamics_map(const control::IolGains<double>& g, double vxd, double wd);

/// phi of (43).
double excitation(const control::IolGains<double>& g, double vxd, double wd);

/// a(t) of d eta/dt = a eta, the internal dynamics (33) linearised at e = 0 on y = 0, at v = v_d (vxd, vyd, wd),
/// with the friction (6) of the model (its slope dF_y/dv by the closed form of tanh's derivative).
double internal_dynamics_rate(const control::ControllerModel<double>& model, const control::IolGains<double>& g,
                              double vxd, double vyd, double wd);

/// The eigenvalues of the continuous closed loop (the nominal plant with the law, paper mode) linearised at the
/// reference state of ref [1/s], by central differences of relative step fd_step.
std::vector<std::complex<double>> closed_loop_eigenvalues(const control::ControllerModel<double>& model,
                                                          const control::IolGains<double>& g,
                                                          const trajectory::ReferenceSample<double>& ref,
                                                          double fd_step = 1e-6);

/// The eigenvalues of the sampled loop's one-period map at the reference state of ref: the state x_k (delay 0) or
/// (x_k, u_{k-1}) (delay 1) to the next, the nominal plant integrated over period_s with u held.
std::vector<std::complex<double>> sampled_loop_eigenvalues(const control::ControllerModel<double>& model,
                                                           const control::IolGains<double>& g,
                                                           const trajectory::ReferenceSample<double>& ref,
                                                           double period_s, int delay_periods,
                                                           double fd_step = 1e-6);

struct GainReport {
  std::string scenario;
  double step_s = 0.01, window_s = 2, duration_s = 0;
  double min_phi_mean = 0.01;  ///< GainCheckOptions::min_phi_mean
  double period_s = 0;       ///< T = 1 / timing.rate_hz
  int delay_periods = 0;     ///< timing.actuation_delay_periods
  std::vector<GainPoint> points;
  std::vector<GainStretch> stretches;  ///< in order of their start
  // Constant quantities of the gains.
  double bracket = 0, det_min = 0;       ///< k11 k22 - k12 k21 of (27), and the configured threshold
  double KG_sigma_min = 0, KG_condition = 0;
  Eigen::Vector2d K0_eigenvalues = Eigen::Vector2d::Zero();
  Eigen::Vector3d Kp_eigenvalues = Eigen::Vector3d::Zero();
  double inner_radius = 0, outer_radius = 0;  ///< sampled_error_radius of the largest eigenvalue of K0, Kp
  double inner_radius_delayed = 0, outer_radius_delayed = 0;
  bool margin() const { return stretches.empty(); }
  /// "gains: margin" or "gains: no margin from t = ... s: <reason>".
  std::string verdict() const;
  std::string text() const;
};

/// The checks over [0, duration_s] with the scenario's IOL gains (controllers.iol) and timing.
GainReport check_gains(const Scenario& sc, const GainCheckOptions& options = {});

std::string describe(const GainStretch& s, const GainReport& r);

}  // namespace skid::sim
