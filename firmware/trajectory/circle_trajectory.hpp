// Circular reference of paper section 4.1: z_r(t) = (xc + rc cos(Wr t), yc + rc sin(Wr t)) [m].
//
// Heading. The paper writes theta_r = Wr t (CircleHeading::kAsWritten, the default for the paper scenarios).
// That is the angle of the radius vector, 90 degrees off the direction of travel: the tangent of the circle
// is at Wr t + pi/2 for Wr > 0. CircleHeading::kTangent gives the tangent heading atan2(Ydot, Xdot) in its
// continuous form Wr t + sign(Wr) pi/2 (exact for any t, no table needed).
#pragma once

#include <array>
#include <cstdint>

#include "config/config_error.hpp"
#include "config/param_table.hpp"
#include "math/rotation.hpp"
#include "math/scalar_math.hpp"
#include "trajectory/heading.hpp"
#include "trajectory/reference_sample.hpp"

namespace skid::trajectory {

using config::ConfigError;

enum class CircleHeading : std::uint8_t {
  kAsWritten = 0,  ///< theta_r = Wr t, as paper 4.1 writes it
  kTangent = 1,    ///< theta_r = atan2(Ydot, Xdot) = Wr t + sign(Wr) pi/2, continuous
};

template <class S>
struct CircleConfig {
  std::array<S, 2> center_m{S(0), S(0)};  ///< centre (x_c, y_c) [m]
  S radius_m = S(10);                     ///< r_c [m], > 0
  S rate_radps = S(1);                    ///< angular rate W_r [rad/s] (paper: 1, 2, 3)
  CircleHeading heading = CircleHeading::kAsWritten;

  /// The file keys (trajectory.* with type: circle), units and ranges.
  static constexpr const config::ParamTable& params();
  /// The table's ranges; with the tangent heading the reference must move: radius_m |rate_radps| >= 1e-3 m/s.
  ConfigError check() const;

  template <class T>
  CircleConfig<T> cast() const {
    return {{T(center_m[0]), T(center_m[1])}, T(radius_m), T(rate_radps), heading};
  }
};

inline constexpr const char* kCircleHeadingNames[] = {"as_written", "tangent"};

template <class S>
inline constexpr config::Param kCircleParams[] = {
    config::list<&CircleConfig<S>::center_m>("center_m", "m", "[-1e6, 1e6]", "centre [x_c, y_c] of the circle", 2, 2),
    config::number<&CircleConfig<S>::radius_m>("radius_m", "m", "(0, 1e5]", "radius r_c"),
    config::number<&CircleConfig<S>::rate_radps>("rate_radps", "rad/s", "[-100, 100]", "angular rate W_r (paper: 1, 2, 3)")
        .with_rule("such that radius_m * |rate_radps| >= 1e-3 m/s with heading: tangent (the heading is undefined at rest)"),
    config::choice<&CircleConfig<S>::heading>(
        "heading", kCircleHeadingNames,
        "theta_r = W_r t as paper 4.1 writes it (as_written), or the tangent W_r t + sign(W_r) pi/2"),
};

template <class S>
inline constexpr config::ParamTable kCircleTable{kCircleParams<S>};

template <class S>
constexpr const config::ParamTable& CircleConfig<S>::params() {
  return kCircleTable<S>;
}

template <class S>
ConfigError CircleConfig<S>::check() const {
  if (const ConfigError e = config::check_params(*this); !e.ok()) return e;
  if (heading == CircleHeading::kTangent && !(radius_m * math::abs(rate_radps) >= min_reference_speed_mps<S>()))
    return config::rule_violation(params(), "rate_radps");
  return {};
}

template <class S>
class CircleTrajectory final : public Trajectory<S> {
 public:
  /// Valid configs are stored; an invalid one leaves the trajectory unchanged.
  ConfigError init(const CircleConfig<S>& config) {
    const ConfigError e = config.check();
    if (e.ok()) config_ = config;
    return e;
  }

  const CircleConfig<S>& config() const { return config_; }

  ReferenceSample<S> sample(S t_s) const override {
    const S rc = config_.radius_m;
    const S w = config_.rate_radps;
    const S c = math::cos(w * t_s);
    const S s = math::sin(w * t_s);
    ReferenceSample<S> r;
    // Section 4.1 and its time derivatives.
    r.p << config_.center_m[0] + rc * c, config_.center_m[1] + rc * s, S(0);
    r.dp << -rc * w * s, rc * w * c, w;
    r.ddp << -rc * w * w * c, -rc * w * w * s, S(0);
    r.dddz << rc * w * w * w * s, -rc * w * w * w * c;
    if (config_.heading == CircleHeading::kAsWritten) {
      r.p(2) = w * t_s;  // theta_r = W_r t (section 4.1)
    } else {
      const S quarter = math::pi<S>() / S(2);
      r.p(2) = w * t_s + (w >= S(0) ? quarter : -quarter);  // atan2(Ydot, Xdot), unwrapped
    }
    return r;
  }

 private:
  CircleConfig<S> config_{};
};

}  // namespace skid::trajectory
