// Sine reference, a slight generalisation of paper section 4.3 (z_d = (b t, a sin(b t)), a = 3 m, b = 0.5):
//   X_zr(t) = x0 + vx t,   Y_zr(t) = y0 + A sin(w t + phase)   [m]
// The paper's path is x0 = y0 = 0, vx = b = 0.5 m/s, A = a = 3 m, w = b = 0.5 rad/s, phase = 0.
//
// Heading: theta_r = atan2(Ydot, Xdot) with Xdot = vx of constant sign (|vx| >= 1e-3 m/s), so the tangent
// never turns past +-pi/2 from the direction of vx; it is unwrapped relative to atan2(0, vx) (0 or pi),
// which makes it continuous for every t without a table.
#pragma once

#include "config/config_error.hpp"
#include "config/param_table.hpp"
#include "math/rotation.hpp"
#include "math/scalar_math.hpp"
#include "trajectory/heading.hpp"
#include "trajectory/reference_sample.hpp"

namespace skid::trajectory {

using config::ConfigError;

template <class S>
struct SineConfig {
  S x0_m = S(0);          ///< X at t = 0 [m]
  S y0_m = S(0);          ///< Y offset [m]
  S vx_mps = S(0.5);      ///< forward rate of X [m/s], |vx| >= 1e-3 (paper b = 0.5)
  S amplitude_m = S(3);   ///< A [m] (paper a = 3)
  S w_radps = S(0.5);     ///< angular frequency w [rad/s] (paper b = 0.5)
  S phase_rad = S(0);     ///< phase [rad]

  /// The file keys (trajectory.* with type: sine), units and ranges.
  static constexpr const config::ParamTable& params();
  /// Finite values and |vx_mps| >= 1e-3 m/s (the heading needs a moving reference).
  ConfigError check() const;

  template <class T>
  SineConfig<T> cast() const {
    return {T(x0_m), T(y0_m), T(vx_mps), T(amplitude_m), T(w_radps), T(phase_rad)};
  }
};

template <class S>
inline constexpr config::Param kSineParams[] = {
    config::number<&SineConfig<S>::x0_m>("x0_m", "m", "[-1e6, 1e6]", "X at t = 0"),
    config::number<&SineConfig<S>::y0_m>("y0_m", "m", "[-1e6, 1e6]", "Y offset"),
    config::number<&SineConfig<S>::vx_mps>("vx_mps", "m/s", "[-100, 100]", "forward rate of X (paper b)")
        .with_rule("such that |vx_mps| >= 1e-3 m/s (the heading needs a moving reference)"),
    config::number<&SineConfig<S>::amplitude_m>("amplitude_m", "m", "[-1e5, 1e5]", "amplitude A (paper a)"),
    config::number<&SineConfig<S>::w_radps>("w_radps", "rad/s", "[-100, 100]", "angular frequency w (paper b)"),
    config::number<&SineConfig<S>::phase_rad>("phase_rad", "rad", "[-1e3, 1e3]", "phase"),
};

template <class S>
inline constexpr config::ParamTable kSineTable{kSineParams<S>};

template <class S>
constexpr const config::ParamTable& SineConfig<S>::params() {
  return kSineTable<S>;
}

template <class S>
ConfigError SineConfig<S>::check() const {
  if (const ConfigError e = config::check_params(*this); !e.ok()) return e;
  if (!(math::abs(vx_mps) >= min_reference_speed_mps<S>())) return config::rule_violation(params(), "vx_mps");
  return {};
}

template <class S>
class SineTrajectory final : public Trajectory<S> {
 public:
  /// Valid configs are stored; an invalid one leaves the trajectory unchanged.
  ConfigError init(const SineConfig<S>& config) {
    const ConfigError e = config.check();
    if (e.ok()) config_ = config;
    return e;
  }

  const SineConfig<S>& config() const { return config_; }

  ReferenceSample<S> sample(S t_s) const override {
    const S a = config_.amplitude_m;
    const S w = config_.w_radps;
    const S vx = config_.vx_mps;
    const S arg = w * t_s + config_.phase_rad;
    const S c = math::cos(arg);
    const S s = math::sin(arg);
    PathDerivatives<S> d;
    d.dz << vx, a * w * c;
    d.ddz << S(0), -a * w * w * s;
    d.dddz << S(0), -a * w * w * w * c;
    const TangentHeading<S> h = tangent_heading(d);
    const S reference = vx > S(0) ? S(0) : math::pi<S>();  // atan2(0, vx)
    ReferenceSample<S> r;
    r.p << config_.x0_m + vx * t_s, config_.y0_m + a * s, math::unwrap_near(h.theta_raw_rad, reference);
    r.dp << d.dz(0), d.dz(1), h.dtheta_radps;
    r.ddp << d.ddz(0), d.ddz(1), h.ddtheta_radps2;
    r.dddz = d.dddz;
    return r;
  }

 private:
  SineConfig<S> config_{};
};

}  // namespace skid::trajectory
