// The range analysis of docs/fixed-point.md, checked: over the operating envelope stated there (section
// "Envelope"), every named intermediate of the IOL, DFL and backstepping laws stays within its documented
// bound (evaluated in double at the envelope's corners and inside it), and the Q31.32 controllers then
// count no saturation and agree with double to the rounding of the format; the IOL with its lateral feedback too
// (k_lateral, outside the table's analysis). Driven beyond the envelope until a signal leaves the format's range,
// each controller reports the saturation.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include <Eigen/Core>

#include "control/backstepping_controller.hpp"
#include "control/dfl_controller.hpp"
#include "control/iol_controller.hpp"
#include "math/fixed/q31_32.hpp"
#include "model/rigid_body_dynamics.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;
using control::ControlOutput;
using control::ControlStatus;
using Q = math::fixed::Q31_32;

namespace {

// --- The envelope (docs/fixed-point.md, "Envelope") ----------------------------------------------------------
constexpr double kPositionMax_m = 1e4;     // |X|, |Y|, |X_r|, |Y_r|
constexpr double kHeadingMax_rad = 100;    // |theta|, unwrapped (16 turns)
constexpr double kPoseErrorMax = 0.5;      // |p_tilde| per component [m, m, rad]
constexpr double kSpeedMax_mps = 3;        // |vx|, |vy|, |z_r_dot| per component
constexpr double kYawRateMax_radps = 4;    // |omega|, |theta_r_dot|
constexpr double kRefAccelMax = 10;        // |z_r_ddot| per component [m/s^2]
constexpr double kRefYawAccelMax = 40;     // |theta_r_ddot| [rad/s^2]
constexpr double kRefJerkMax = 100;        // |z_r_dddot| per component [m/s^3]
constexpr double kXiMax = 50;              // DFL |xi| [m/s^2]

/// Deterministic uniform source; corner() puts a value at -max, +max or inside with equal probability.
class Sampler {
 public:
  double uniform(double lo, double hi) {
    s_ = s_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(s_ >> 11) * 0x1.0p-53;
  }
  double corner(double lo, double hi) {
    const double r = uniform(0, 3);
    return r < 1 ? lo : (r < 2 ? hi : uniform(lo, hi));
  }
  double sym(double max) { return corner(-max, max); }

 private:
  std::uint64_t s_ = 12345;
};

/// Largest |value| seen per signal, checked against its documented bound.
struct Signal {
  const char* name;
  double bound;  ///< docs/fixed-point.md
  double edge = 0.25;  ///< the sweep must reach this fraction of the bound (0: the bound is not tight)
  double seen = 0;
  void take(double v) { seen = std::max(seen, std::fabs(v)); }
  template <class M>
  void take_all(const M& m) {
    for (int i = 0; i < m.size(); ++i) take(m.data()[i]);
  }
};

void report_and_check(Signal* s, int n) {
  int outside = 0, short_of_edge = 0;
  for (int i = 0; i < n; ++i) {
    std::printf("\n  %-28s max %10.4g  bound %10.4g", s[i].name, s[i].seen, s[i].bound);
    outside += s[i].seen <= s[i].bound ? 0 : 1;
    short_of_edge += s[i].seen >= s[i].edge * s[i].bound ? 0 : 1;  // the sweep reaches the edge of the range
  }
  LONGS_EQUAL(0, outside);
  LONGS_EQUAL(0, short_of_edge);
}

struct Case {
  control::ControllerModel<double> model;
  trajectory::ReferenceSample<double> ref;
  model::StateVector<double> x;
};

Case sample_case(Sampler& r) {
  Case c;
  c.model.estimates = {r.corner(0.1, 2.0), r.corner(0.0, 1.0), r.corner(1.0, 1000.0)};  // mu, fr, beta
  c.x << r.sym(kPositionMax_m), r.sym(kPositionMax_m), r.sym(kHeadingMax_rad), r.sym(kSpeedMax_mps),
      r.sym(kSpeedMax_mps), r.sym(kYawRateMax_radps);
  const Eigen::Vector3d p_tilde(r.sym(kPoseErrorMax), r.sym(kPoseErrorMax), r.sym(kPoseErrorMax));
  c.ref.p = model::point_pose(c.model.vehicle, c.x) - p_tilde;
  c.ref.dp << r.sym(kSpeedMax_mps), r.sym(kSpeedMax_mps), r.sym(kYawRateMax_radps);
  c.ref.ddp << r.sym(kRefAccelMax), r.sym(kRefAccelMax), r.sym(kRefYawAccelMax);
  c.ref.dddz << r.sym(kRefJerkMax), r.sym(kRefJerkMax);
  return c;
}

template <int N>
Eigen::Matrix<Q, N, 1> fx(const Eigen::Matrix<double, N, 1>& v) { return v.template cast<Q>(); }

trajectory::ReferenceSample<Q> fx(const trajectory::ReferenceSample<double>& r) {
  return {fx(r.p), fx(r.dp), fx(r.ddp), fx(r.dddz)};
}

/// The accuracy check (about 80 evaluations of the double law per sample, for the sensitivities) runs on
/// every sample on x86-64 and on every 8th elsewhere (aarch64 runs these tests under qemu-user).
#if defined(__x86_64__)
constexpr int kAccuracyEvery = 1;
#else
constexpr int kAccuracyEvery = 8;
#endif
int g_sample = 0;

using XcD = control::TrackingController<double>::State;

double& input_at(Case& c, XcD& xc, int j) {
  if (j < 3) return c.ref.p[j];
  if (j < 6) return c.ref.dp[j - 3];
  if (j < 9) return c.ref.ddp[j - 6];
  if (j < 11) return c.ref.dddz[j - 9];
  if (j < 17) return c.x[j - 11];
  if (j < 17 + control::kMaxControllerStates) return xc[j - 17];
  // The model's parameters are rounded to the format too.
  model::VehicleParams<double>& v = c.model.vehicle;
  model::FrictionCoefficients<double>& e = c.model.estimates;
  double* const params[] = {&v.a_m, &v.b_m, &v.tau_m, &v.mass_kg, &v.inertia_kgm2, &v.d0_m, &v.gravity_mps2,
                            &e.mu, &e.fr, &e.beta};
  return *params[j - 17 - control::kMaxControllerStates];
}
constexpr int kInputs = 17 + control::kMaxControllerStates + 10;

/// First-order effect on u of rounding the inputs to Q31.32 (half an LSB each), by central differences of
/// the double law: sum_j |du/d in_j| 2^-33.
// The gains are rounded too: the entries of each gain set, by index (nullptr past the last).
double* gain_at(control::IolGains<double>& g, int j) {
  double* const p[] = {&g.Kp(0, 0), &g.Kp(1, 1), &g.Kp(2, 2), &g.K0(0, 0), &g.K0(1, 1), &g.k11, &g.k12, &g.k22,
                       &g.alpha1, &g.alpha2, &g.k_lateral};
  return j < 11 ? p[j] : nullptr;
}
double* gain_at(control::DflGains<double>& g, int j) {
  double* const p[] = {&g.Kp(0, 0), &g.Kp(1, 1), &g.Kv(0, 0), &g.Kv(1, 1), &g.Ka(0, 0), &g.Ka(1, 1), &g.vx_min_mps};
  return j < 7 ? p[j] : nullptr;
}
double* gain_at(control::BacksteppingGains<double>& g, int j) {
  double* const p[] = {&g.k1, &g.k2, &g.k3, &g.k4, &g.k5, &g.k6, &g.k7};
  return j < 7 ? p[j] : nullptr;
}

template <class CD>
Eigen::Vector2d input_rounding_effect(const CD& cd, const Case& c, const XcD& xc) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int j = 0;; ++j) {
    auto gp = cd.gains(), gm = cd.gains();
    double* const vp = gain_at(gp, j);
    if (vp == nullptr) break;
    const double h = 1e-7 * std::max(1.0, std::fabs(*vp));
    *vp += h;
    *gain_at(gm, j) -= h;
    const CD dp(c.model, gp), dm(c.model, gm);
    const Eigen::Vector2d du = (dp.evaluate(c.ref, c.x, xc, nullptr).u - dm.evaluate(c.ref, c.x, xc, nullptr).u) / (2 * h);
    sum += du.cwiseAbs() * std::ldexp(1.0, -33);
  }
  for (int j = 0; j < kInputs; ++j) {
    Case cp = c, cm = c;
    XcD xp = xc, xm = xc;
    const double h = 1e-7 * std::max(1.0, std::fabs(input_at(cp, xp, j)));
    input_at(cp, xp, j) += h;
    input_at(cm, xm, j) -= h;
    const CD dp(cp.model, cd.gains()), dm(cm.model, cd.gains());
    const Eigen::Vector2d du = (dp.evaluate(cp.ref, cp.x, xp, nullptr).u - dm.evaluate(cm.ref, cm.x, xm, nullptr).u) / (2 * h);
    sum += du.cwiseAbs() * std::ldexp(1.0, -33);
  }
  return sum;
}

/// The fixed-point evaluation at the same point: no events, and u within the format's rounding of double:
/// |u_fixed - u_double| <= 4 du_in + internal + 1e-9 |u| + 1e-6 (docs/fixed-point.md, "Accuracy"), internal: the
/// rounding of the law's own intermediates where it is amplified (IOL: (K G)^-1 and det(K G)).
template <class CQ, class CD>
void check_fixed_agrees(const CQ& cq, const CD& cd, const Case& c, const XcD& xc, double& worst_ratio,
                        double internal = 0) {
  const ControlOutput<double> d = cd.evaluate(c.ref, c.x, xc, nullptr);
  const ControlOutput<Q> q = cq.evaluate_counted(fx(c.ref), fx(c.x), fx(xc), nullptr);
  if (q.status == ControlStatus::kSaturated) FAIL("saturation inside the envelope");
  if (g_sample++ % kAccuracyEvery != 0) return;
  const Eigen::Vector2d du_in = input_rounding_effect(cd, c, xc);
  for (int j = 0; j < 2; ++j) {
    const double tol = 4 * du_in[j] + internal + 1e-9 * std::fabs(d.u[j]) + 1e-6;
    const double ratio = std::fabs(static_cast<double>(q.u[j]) - d.u[j]) / tol;
    worst_ratio = std::max(worst_ratio, ratio);
  }
}

constexpr int kSamples = 40000;

/// One sample of the IOL over the envelope: the named intermediates into s (nullptr: not recorded), the Q31.32
/// law against double into worst; k_lateral drawn in [0, k_lateral_max] when that is positive, else 0. Returns the
/// largest |u| of the double law.
double iol_sample(Sampler& r, double k_lateral_max, Signal* s, double& worst) {
  const Case c = sample_case(r);
  control::IolGains<double> g;  // envelope of the gains: docs/fixed-point.md
  g.Kp = Eigen::Vector3d(r.corner(1, 50), r.corner(1, 50), r.corner(1, 50)).asDiagonal();
  g.K0 = Eigen::Vector2d(r.corner(1, 50), r.corner(1, 50)).asDiagonal();
  g.k11 = r.corner(10, 200);
  g.k22 = r.corner(10, 200);
  g.k12 = r.sym(50);
  g.alpha1 = r.corner(0, 2);
  g.alpha2 = r.corner(0, 2);
  g.kinematics = r.uniform(0, 1) < 0.5 ? control::PointKinematics::kPaper : control::PointKinematics::kExact;
  if (k_lateral_max > 0) g.k_lateral = r.corner(0, k_lateral_max);
  const model::VehicleParams<double>& vp = c.model.vehicle;
  const auto ol = control::iol_outer_loop(vp, g.Kp, g.kinematics, c.ref, c.x, {}, g.k_lateral);
  const double vx = c.x[3], vy = c.x[4], w = c.x[5];
  const Eigen::Vector3d e(vx - ol.vd[0], w - ol.vd[2], vy - ol.vd[1]);
  const auto fr = model::dissipative_forces(vp, c.model.estimates, vx, vy, w);
  const double m = vp.mass_kg, J = vp.inertia_kgm2;
  const Eigen::Vector3d f(vy * w - fr.Rx_n / m - ol.vd_dot[0], -fr.Mr_nm / J - ol.vd_dot[2],
                          -vx * w - fr.Fy_n / m - ol.vd_dot[1]);
  const auto K = control::iol_output_gain(g, ol.vd[0], ol.vd[2]);
  const auto K_dot = control::iol_output_gain_rate(g, ol.vd_dot[0], ol.vd_dot[2]);
  const Eigen::Vector2d y = K * e;
  const double bracket = g.k11 * g.k22 + g.k12 * g.k12;
  Eigen::Matrix2d kg_inv;
  kg_inv << g.k22 * m, -g.k12 * m, g.k12 * J, g.k11 * J;
  kg_inv /= bracket;
  control::IolController<double> cd(c.model, g);
  control::IolController<Q> cq(c.model.cast<Q>(), g.cast<Q>());
  const auto u = cd.evaluate(c.ref, c.x, control::TrackingController<double>::State::Zero(), nullptr).u;
  if (s != nullptr) {
    s[0].take_all(model::point_pose(vp, c.x).head<2>());
    s[1].take_all(ol.p_tilde);
    s[2].take_all(Eigen::Vector3d(c.ref.dp - g.Kp * ol.p_tilde));
    s[3].take_all(ol.vd);
    s[4].take_all(ol.vd_dot);
    s[5].take_all(e);
    s[6].take(fr.Rx_n), s[6].take(fr.Fy_n), s[6].take(fr.Mr_nm);
    s[7].take_all(f);
    s[8].take_all(K);
    s[9].take_all(K_dot);
    s[10].take_all(y);
    s[11].take_all(Eigen::Vector2d(K * f));
    s[12].take_all(Eigen::Vector2d(K_dot * e));
    s[13].take_all(Eigen::Vector2d(g.K0 * y));
    s[14].take(bracket);
    s[15].take_all(kg_inv);
    s[16].take_all(u);
  }
  // The entries of (K G)^-1 are rounded (2^-33) before and after the division by det(K G), then multiply
  // w = -K f - K_dot e - K0 y; det(K G) itself is rounded and divides u.
  const Eigen::Vector2d w_sum = -K * f - K_dot * e - g.K0 * y;
  const double det_kg = bracket / (m * J);
  const double internal = std::ldexp(1.0, -33) * (4 * w_sum.cwiseAbs().sum() * (1 + 1 / det_kg) +
                                                   4 * u.cwiseAbs().maxCoeff() / det_kg);
  check_fixed_agrees(cq, cd, c, control::TrackingController<double>::State::Zero(), worst, internal);
  return u.cwiseAbs().maxCoeff();
}

}  // namespace

TEST_GROUP(FixedPointRange){};

TEST(FixedPointRange, IolIntermediatesStayWithinTheirBounds) {
  Signal s[] = {{"p(x) = point pose", 1.0001e4},   {"p_tilde", 0.5 + 1e-9},    {"rhs = dp - Kp p_tilde", 29 + 1e-6},
                {"v_d", 45},                       {"v_d_dot", 800},           {"e", 48},
                {"friction Rx, Fy, Mr", 2277},     {"f", 840},                 {"K (k13, k23)", 2.09e4},
                {"K_dot", 3.64e5},                 {"y = K e", 1.02e6},        {"K f", 1.76e7},
                {"K_dot e", 1.75e7},               {"K0 y", 5.1e7},            {"bracket k11 k22 + k12^2", 4.25e4},
                {"(K G)^-1 entries", 11.61},       {"u = (F1, F2)", 1.0e9, 0}};
  Sampler r;
  double worst = 0;
  for (int n = 0; n < kSamples; ++n) iol_sample(r, 0, s, worst);
  report_and_check(s, static_cast<int>(sizeof s / sizeof s[0]));
  std::printf("\n  IOL fixed vs double: worst |du| / tolerance = %.3g", worst);
  CHECK(worst <= 1.0);
}

// The lateral feedback (k_lateral in [0, 10] 1/m^2, the tuner's default box) outside the table's analysis
// (docs/fixed-point.md): the Q31.32 law does not saturate over the envelope and agrees with double.
TEST(FixedPointRange, IolWithLateralFeedbackAgreesWithDoubleWithoutSaturation) {
  Sampler r;
  double worst = 0, u_max = 0;
  for (int n = 0; n < kSamples; ++n) u_max = std::max(u_max, iol_sample(r, 10, nullptr, worst));
  std::printf("\n  IOL with k_lateral: largest |u| %.3g (2^31 = %.3g); fixed vs double: worst |du| / tolerance = %.3g",
              u_max, std::ldexp(1.0, 31), worst);
  CHECK(u_max < std::ldexp(1.0, 31));
  CHECK(worst <= 1.0);
}

TEST(FixedPointRange, DflIntermediatesStayWithinTheirBounds) {
  Signal s[] = {{"e = z_d - z", 0.5 + 1e-9}, {"e_dot", 6 + 1e-9},   {"e_ddot", 61.5},  {"v (z''' demand)", 11625},
                {"b = R^T v", 16440},        {"vx omega^2", 48},     {"a1", 16490},     {"u2 (b2 - 2 xi w) / vx", 1.68e6, 0.2},
                {"u = (F1, F2)", 4.0e7, 0.2}};
  Sampler r;
  double worst = 0;
  for (int n = 0; n < kSamples; ++n) {
    const Case c = sample_case(r);
    control::DflGains<double> g;
    g.Ka = control::diagonal2(r.corner(1, 150), r.corner(1, 150));
    g.Kv = control::diagonal2(r.corner(1, 300), r.corner(1, 300));
    g.Kp = control::diagonal2(r.corner(1, 1000), r.corner(1, 1000));
    g.vx_min_mps = r.corner(0.01, 0.5);
    const double xi = r.sym(kXiMax);
    const model::VehicleParams<double>& vp = c.model.vehicle;
    const auto err = control::dfl_output_error(vp, c.ref, c.x, xi);
    const Eigen::Vector2d v = c.ref.dddz + g.Ka * err.e_ddot + g.Kv * err.e_dot + g.Kp * err.e;
    const Eigen::Vector2d b = math::rotation(c.x[2]).transpose() * v;
    const double vx = c.x[3], w = c.x[5];
    const double vx_div = std::fabs(vx) < g.vx_min_mps ? (vx >= 0 ? g.vx_min_mps : -g.vx_min_mps) : vx;
    control::DflController<double> cd(c.model, g);
    control::DflController<Q> cq(c.model.cast<Q>(), g.cast<Q>());
    control::TrackingController<double>::State xc = control::TrackingController<double>::State::Zero();
    xc[0] = xi;
    s[0].take_all(err.e);
    s[1].take_all(err.e_dot);
    s[2].take_all(err.e_ddot);
    s[3].take_all(v);
    s[4].take_all(b);
    s[5].take(vx * w * w);
    s[6].take(b[0] + vx * w * w);
    s[7].take((b[1] - 2 * xi * w) / vx_div);
    s[8].take_all(cd.evaluate(c.ref, c.x, xc, nullptr).u);
    check_fixed_agrees(cq, cd, c, xc, worst);
  }
  report_and_check(s, static_cast<int>(sizeof s / sizeof s[0]));
  std::printf("\n  DFL fixed vs double: worst |du| / tolerance = %.3g", worst);
  CHECK(worst <= 1.0);
}

TEST(FixedPointRange, BacksteppingIntermediatesStayWithinTheirBounds) {
  Signal s[] = {{"ex, ey", 0.7072},   {"v_r", 4.243},     {"v_r_dot", 31.2},      {"v_c", 18.4},
                {"omega_c", 516},     {"v_c_dot", 270},   {"omega_c_dot", 1.01e4}, {"regressors phi", 1138.4},
                {"u = (F1, F2)", 8.6e5}};
  Sampler r;
  double worst = 0;
  for (int n = 0; n < kSamples; ++n) {
    const Case c = sample_case(r);
    control::BacksteppingGains<double> g;
    g.k1 = r.corner(0.1, 20);
    g.k2 = r.corner(0.1, 100);
    g.k3 = r.corner(0.1, 50);
    g.k4 = r.corner(0.1, 50);
    g.k6 = r.corner(0.1, 50);
    g.k5 = r.corner(0, 1);
    g.k7 = r.corner(0, 10);
    const model::VehicleParams<double>& vp = c.model.vehicle;
    const auto k = control::backstepping_kinematics(vp, g, c.ref, c.x);
    const auto phi = control::split_friction_regressors(
        vp, model::friction_regressors(model::wheel_slip(vp, c.x[3], c.x[4], c.x[5]), c.model.estimates.beta));
    control::BacksteppingController<double> cd(c.model, g);
    control::BacksteppingController<Q> cq(c.model.cast<Q>(), g.cast<Q>());
    control::TrackingController<double>::State xc = control::TrackingController<double>::State::Zero();
    xc[control::kBacksteppingFrHat] = r.corner(g.fr_min, g.fr_max);
    xc[control::kBacksteppingMuHat] = r.corner(g.mu_min, g.mu_max);
    s[0].take(k.ex), s[0].take(k.ey);
    s[1].take(k.v_r);
    s[2].take(k.v_r_dot);
    s[3].take(k.v_c);
    s[4].take(k.omega_c);
    s[5].take(k.v_c_dot);
    s[6].take(k.omega_c_dot);
    s[7].take(phi.phi_x), s[7].take(phi.phi_y), s[7].take(phi.phi_Mmu), s[7].take(phi.phi_Mf);
    s[8].take_all(cd.evaluate(c.ref, c.x, xc, nullptr).u);
    check_fixed_agrees(cq, cd, c, xc, worst);
  }
  report_and_check(s, static_cast<int>(sizeof s / sizeof s[0]));
  std::printf("\n  backstepping fixed vs double: worst |du| / tolerance = %.3g", worst);
  CHECK(worst <= 1.0);
}

// Beyond the envelope: each law driven until one of its intermediates leaves the format reports it.
namespace {

template <class C>
ControlStatus fixed_status(const C& cq, const Case& c, const control::TrackingController<double>::State& xc) {
  return cq.evaluate_counted(fx(c.ref), fx(c.x), fx(xc), nullptr).status;
}

Case nominal_case() {
  Case c;
  c.x << 10, -5, 0.3, 2, 0.1, 1;
  c.ref.p = model::point_pose(c.model.vehicle, c.x) - Eigen::Vector3d(0.1, -0.1, 0.05);
  c.ref.dp << 2, 0.5, 1;
  c.ref.ddp << 1, -1, 0.5;
  c.ref.dddz << 2, 3;
  return c;
}

}  // namespace

TEST(FixedPointRange, IolWithOuterLoopLimitsStaysWithinTheRange) {
  // Firmware mode with motor limits (docs/envelope.md): the smooth limit of Kp p~ and its derivative in (15) are
  // new intermediates. Over the same envelope of states and gains: |sigma| < L, no arithmetic event, and the fixed
  // point's u within the format's rounding of double's (relative 1e-6 of the largest input, plus 1e-6).
  Signal s[] = {{"sigma(Kp p~) position part", 1.0}, {"sigma(Kp p~) heading part", 1.0}, {"sigma_dot", 1000, 0}};
  Sampler r;
  control::Actuation<double> act;
  act.bounded = true;
  for (int n = 0; n < kSamples / 8; ++n) {
    const Case c = sample_case(r);
    control::IolGains<double> g;
    g.Kp = Eigen::Vector3d(r.corner(1, 50), r.corner(1, 50), r.corner(1, 50)).asDiagonal();
    g.K0 = Eigen::Vector2d(r.corner(1, 50), r.corner(1, 50)).asDiagonal();
    g.k11 = r.corner(10, 200);
    g.k22 = r.corner(10, 200);
    g.k12 = r.sym(50);
    const model::VehicleParams<double>& vp = c.model.vehicle;
    const math::Vec3<double> p_tilde = model::point_pose(vp, c.x) - c.ref.p;
    const math::Vec3<double> cc = g.Kp * p_tilde;
    const math::Mat3<double> Rs = math::rotation_star(c.x[2]);
    const math::Vec3<double> p_tilde_dot = Rs * math::Vec3<double>(c.x[3], c.x[4], c.x[5]) - c.ref.dp;
    const math::Vec3<double> cc_dot = g.Kp * p_tilde_dot;
    Eigen::Vector2d sxy, sxy_dot;
    control::smooth_saturation<double, 2>(cc.head<2>(), cc_dot.head<2>(), g.correction_limit_mps, sxy, sxy_dot);
    Eigen::Matrix<double, 1, 1> sth, sth_dot;
    control::smooth_saturation<double, 1>(cc.tail<1>(), cc_dot.tail<1>(), g.correction_limit_radps, sth, sth_dot);
    s[0].take(sxy.norm());
    s[1].take(sth[0]);
    s[2].take_all(sxy_dot);
    s[2].take(sth_dot[0]);
    control::IolController<double> cd(c.model, g);
    control::IolController<Q> cq(c.model.cast<Q>(), g.cast<Q>());
    const XcD xc = XcD::Zero();
    const ControlOutput<double> d = cd.evaluate_actuated(c.ref, c.x, xc, nullptr, act);
    const ControlOutput<Q> q = cq.evaluate_counted(fx(c.ref), fx(c.x), fx(xc), nullptr, act.cast<Q>());
    if (q.status == ControlStatus::kSaturated) FAIL("saturation inside the envelope with the outer-loop limits");
    if (d.status != ControlStatus::kOk) continue;
    for (int j = 0; j < 2; ++j)
      CHECK(std::fabs(static_cast<double>(q.u[j]) - d.u[j]) <= 1e-6 * (1 + d.u.cwiseAbs().maxCoeff()) + 1e-6);
  }
  report_and_check(s, static_cast<int>(sizeof s / sizeof s[0]));
}

TEST(FixedPointRange, IolReportsSaturationBeyondTheRange) {
  const control::IolGains<double> g;
  control::IolController<Q> cq(control::ControllerModel<double>{}.cast<Q>(), g.cast<Q>());
  const auto zero = control::TrackingController<double>::State::Zero();
  Case c = nominal_case();
  CHECK(fixed_status(cq, c, zero) == ControlStatus::kOk);
  LONGS_EQUAL(0, cq.arithmetic_events().total());
  c.ref.p[0] -= 3e9;  // Kp p_tilde beyond 2^31 (and p_tilde itself)
  CHECK(fixed_status(cq, c, zero) == ControlStatus::kSaturated);
  const std::uint32_t n = cq.arithmetic_events().saturations;
  CHECK(n > 0);
  c = nominal_case();
  c.ref.ddp[2] = 1e9;  // omega_d_dot: K_dot e and K f beyond the range
  CHECK(fixed_status(cq, c, zero) == ControlStatus::kSaturated);
  CHECK(cq.arithmetic_events().saturations > n);
  control::IolGains<double> big = g;  // bracket k11 k22 + k12^2 = 2.5e9
  big.k11 = big.k22 = 5e4;
  control::IolController<Q> cq_big(control::ControllerModel<double>{}.cast<Q>(), big.cast<Q>());
  CHECK(fixed_status(cq_big, nominal_case(), zero) == ControlStatus::kSaturated);
}

TEST(FixedPointRange, DflReportsSaturationBeyondTheRange) {
  control::DflGains<double> g = control::dfl_gains_polynomial_path<double>();
  auto xc = control::TrackingController<double>::State::Zero().eval();
  Case c = nominal_case();
  control::DflController<Q> cq(control::ControllerModel<double>{}.cast<Q>(), g.cast<Q>());
  CHECK(fixed_status(cq, c, xc) == ControlStatus::kOk);
  // u2 = (b2 - 2 xi omega) / vx with vx below a floor of 1e-9 m/s: beyond 2^31.
  g.vx_min_mps = 1e-9;
  control::DflController<Q> tiny_floor(control::ControllerModel<double>{}.cast<Q>(), g.cast<Q>());
  c.x[3] = 0;
  CHECK(fixed_status(tiny_floor, c, xc) == ControlStatus::kSaturated);
  CHECK(tiny_floor.arithmetic_events().saturations > 0);
  xc[0] = 3e9;  // an integrator state beyond the format
  CHECK(fixed_status(cq, nominal_case(), xc) == ControlStatus::kSaturated);
}

TEST(FixedPointRange, BacksteppingReportsSaturationBeyondTheRange) {
  control::BacksteppingGains<double> g;
  control::BacksteppingController<Q> cq(control::ControllerModel<double>{}.cast<Q>(), g.cast<Q>());
  const auto xc = cq.initial_state({}, {});
  auto xcd = control::TrackingController<double>::State::Zero().eval();
  for (int i = 0; i < 4; ++i) xcd[i] = static_cast<double>(xc[i]);
  Case c = nominal_case();
  CHECK(fixed_status(cq, c, xcd) == ControlStatus::kOk);
  g.k2 = 1e-12;  // sin(eth) / ky beyond the range
  control::BacksteppingController<Q> tiny_ky(control::ControllerModel<double>{}.cast<Q>(), g.cast<Q>());
  c.ref.p[2] += 0.4;
  CHECK(fixed_status(tiny_ky, c, xcd) == ControlStatus::kSaturated);
}
