// Polynomial reference: X_zr(t) = sum_k cx_k t^k, Y_zr(t) = sum_k cy_k t^k, k = 0..7 [m, t in s].
// Default coefficients: the path of paper section 4.2, X = 3 t, Y = -0.018 t^3 + 0.3 t^2 + 0.3 t.
//
// Heading: theta_r = atan2(Ydot, Xdot) (section 4.2), unwrapped through a HeadingTable over
// [0, heading_horizon_s] with kPolynomialHeadingCells cells (heading.hpp). check() walks that span densely and
// rejects a path whose speed falls below 1e-3 m/s or whose heading turns by more than pi/2 within one cell
// (cell = heading_horizon_s / kPolynomialHeadingCells). Beyond the horizon the heading is unwrapped relative
// to the last entry: it stays continuous while it remains within pi of the heading at the horizon, and the
// speed is not checked there; choose heading_horizon_s >= the run's duration.
#pragma once

#include <array>
#include <cstddef>

#include "config/config_error.hpp"
#include "config/param_table.hpp"
#include "math/rotation.hpp"
#include "math/scalar_math.hpp"
#include "trajectory/heading.hpp"
#include "trajectory/reference_sample.hpp"

namespace skid::trajectory {

using config::ConfigError;

inline constexpr int kMaxPolynomialDegree = 7;
inline constexpr int kPolynomialCoefficients = kMaxPolynomialDegree + 1;
inline constexpr int kPolynomialHeadingCells = 1024;

template <class S>
using PolynomialCoefficients = std::array<S, static_cast<std::size_t>(kPolynomialCoefficients)>;

/// Value and first three derivatives of sum_k c_k t^k, by Horner's scheme on the Taylor coefficients.
template <class S>
struct PolynomialValue {
  S f, df, ddf, dddf;
};

template <class S>
PolynomialValue<S> evaluate_polynomial(const PolynomialCoefficients<S>& c, S t) {
  // After the loop: f = P(t), d1 = P'(t), d2 = P''(t)/2, d3 = P'''(t)/6.
  S f = S(0), d1 = S(0), d2 = S(0), d3 = S(0);
  for (int k = kMaxPolynomialDegree; k >= 0; --k) {
    d3 = d3 * t + d2;
    d2 = d2 * t + d1;
    d1 = d1 * t + f;
    f = f * t + c[static_cast<std::size_t>(k)];
  }
  return {f, d1, S(2) * d2, S(6) * d3};
}

/// P(t) and P'(t) alone: the first two of evaluate_polynomial()'s recurrences, so the same f and df to the bit.
template <class S>
struct PolynomialSlope {
  S f, df;
};

template <class S>
PolynomialSlope<S> evaluate_polynomial_slope(const PolynomialCoefficients<S>& c, S t) {
  S f = S(0), d1 = S(0);
  for (int k = kMaxPolynomialDegree; k >= 0; --k) {
    d1 = d1 * t + f;
    f = f * t + c[static_cast<std::size_t>(k)];
  }
  return {f, d1};
}

template <class S>
struct PolynomialConfig {
  /// cx_k [m/s^k]; default X = 3 t (section 4.2).
  PolynomialCoefficients<S> x_coeffs{S(0), S(3), S(0), S(0), S(0), S(0), S(0), S(0)};
  /// cy_k [m/s^k]; default Y = 0.3 t + 0.3 t^2 - 0.018 t^3 (section 4.2).
  PolynomialCoefficients<S> y_coeffs{S(0), S(0.3), S(0.3), S(-0.018), S(0), S(0), S(0), S(0)};
  /// Span [0, heading_horizon_s] of the heading table and of the speed/turn-rate check [s], > 0, finite.
  S heading_horizon_s = S(120);

  PathDerivatives<S> derivatives(S t_s) const {
    const PolynomialValue<S> x = evaluate_polynomial(x_coeffs, t_s);
    const PolynomialValue<S> y = evaluate_polynomial(y_coeffs, t_s);
    PathDerivatives<S> d;
    d.dz << x.df, y.df;
    d.ddz << x.ddf, y.ddf;
    d.dddz << x.dddf, y.dddf;
    return d;
  }

  S cell_s() const { return heading_horizon_s / static_cast<S>(kPolynomialHeadingCells); }

  /// The file keys (trajectory.* with type: polynomial), units and ranges.
  static constexpr const config::ParamTable& params();

  /// Walks [0, heading_horizon_s] and calls sink(theta) at every cell boundary (k = 0..cells).
  template <class Sink>
  HeadingWalkResult<S> walk(Sink&& sink) const {
    const PathDerivatives<S> d0 = derivatives(S(0));
    const S theta0 = math::atan2(d0.dz(1), d0.dz(0));
    return walk_heading<S>([this](S t) { return derivatives(t); }, S(0), cell_s(), kPolynomialHeadingCells, theta0,
                           true, sink);
  }

  /// The table's ranges, then the walk over [0, heading_horizon_s]: speed >= 1e-3 m/s, bounded turn per cell.
  ConfigError check() const;

  template <class T>
  PolynomialConfig<T> cast() const {
    PolynomialConfig<T> o;
    for (std::size_t k = 0; k < x_coeffs.size(); ++k) {
      o.x_coeffs[k] = T(x_coeffs[k]);
      o.y_coeffs[k] = T(y_coeffs[k]);
    }
    o.heading_horizon_s = T(heading_horizon_s);
    return o;
  }
};

template <class S>
inline constexpr config::Param kPolynomialParams[] = {
    config::list<&PolynomialConfig<S>::x_coeffs>("x_coeffs", "m/s^k", "[-1e6, 1e6]",
                                                 "c0, c1, ... of X_zr(t) = sum_k c_k t^k (up to degree 7)", 1,
                                                 kPolynomialCoefficients)
        .with_rule("such that the reference speed stays finite and >= 1e-3 m/s on [0, heading_horizon_s] (with y_coeffs)"),
    config::list<&PolynomialConfig<S>::y_coeffs>("y_coeffs", "m/s^k", "[-1e6, 1e6]", "c0, c1, ... of Y_zr(t)", 1,
                                                 kPolynomialCoefficients),
    config::number<&PolynomialConfig<S>::heading_horizon_s>(
        "heading_horizon_s", "s", "(0, 1e5]", "span [0, horizon] of the heading table and of the speed check")
        .with_default_text("120, at least duration_s + 1")
        .with_rule(">= duration_s, and small enough that |theta_r_dot| * heading_horizon_s / 1024 <= pi/2"),
};

template <class S>
inline constexpr config::ParamTable kPolynomialTable{kPolynomialParams<S>};

template <class S>
constexpr const config::ParamTable& PolynomialConfig<S>::params() {
  return kPolynomialTable<S>;
}

template <class S>
ConfigError PolynomialConfig<S>::check() const {
  if (const ConfigError e = config::check_params(*this); !e.ok()) return e;
  const HeadingWalkResult<S> r = walk([](S) {});
  switch (r.status) {
    case HeadingWalkStatus::kOk:
      break;
    case HeadingWalkStatus::kTooSlow:
    case HeadingWalkStatus::kNotFinite:
      return config::rule_violation(params(), "x_coeffs");
    case HeadingWalkStatus::kTurnsTooFast:
      return config::rule_violation(params(), "heading_horizon_s");
  }
  return {};
}

template <class S>
class PolynomialTrajectory final : public Trajectory<S> {
 public:
  /// Builds the trajectory with the default (paper 4.2) configuration.
  PolynomialTrajectory() { (void)init(PolynomialConfig<S>{}); }

  /// Valid configs are stored and the heading table rebuilt; an invalid one leaves the trajectory unchanged.
  ConfigError init(const PolynomialConfig<S>& config) {
    const ConfigError e = config.check();
    if (!e.ok()) return e;
    config_ = config;
    table_.clear();
    (void)config_.walk([this](S theta) { table_.push(theta); });
    cell_s_ = config_.cell_s();
    return e;
  }

  const PolynomialConfig<S>& config() const { return config_; }

  /// sample(t_s).p to the bit: P and P' without the higher derivatives, the heading's atan2 and its unwrapping
  /// as sample() does them.
  Eigen::Matrix<S, 3, 1> pose(S t_s) const override {
    const PolynomialSlope<S> x = evaluate_polynomial_slope(config_.x_coeffs, t_s);
    const PolynomialSlope<S> y = evaluate_polynomial_slope(config_.y_coeffs, t_s);
    return {x.f, y.f, table_.unwrap(heading_index(t_s), math::atan2(y.df, x.df))};
  }

  ReferenceSample<S> sample(S t_s) const override {
    const PolynomialValue<S> x = evaluate_polynomial(config_.x_coeffs, t_s);
    const PolynomialValue<S> y = evaluate_polynomial(config_.y_coeffs, t_s);
    PathDerivatives<S> d;
    d.dz << x.df, y.df;
    d.ddz << x.ddf, y.ddf;
    d.dddz << x.dddf, y.dddf;
    const TangentHeading<S> h = tangent_heading(d);
    ReferenceSample<S> r;
    r.p << x.f, y.f, table_.unwrap(heading_index(t_s), h.theta_raw_rad);
    r.dp << x.df, y.df, h.dtheta_radps;
    r.ddp << x.ddf, y.ddf, h.ddtheta_radps2;
    r.dddz = d.dddz;
    return r;
  }

 private:
  /// The nearest table entry; t < 0 maps to entry 0, t beyond the horizon to the last entry.
  int heading_index(S t_s) const { return nearest_cell_boundary(t_s / cell_s_, kPolynomialHeadingCells); }

  PolynomialConfig<S> config_{};
  HeadingTable<S, kPolynomialHeadingCells + 1> table_{};
  S cell_s_ = S(1);
};

}  // namespace skid::trajectory
