// Circular reference of paper section 4.1: z_r(t) = (xc + rc cos(Wr t), yc + rc sin(Wr t)) [m].
//
// Heading. The paper writes theta_r = Wr t (CircleHeading::kAsWritten, the default for the paper scenarios).
// That is the angle of the radius vector, 90 degrees off the direction of travel: the tangent of the circle
// is at Wr t + pi/2 for Wr > 0. CircleHeading::kTangent gives the tangent heading atan2(Ydot, Xdot) in its
// continuous form Wr t + sign(Wr) pi/2 (exact for any t, no table needed).
#pragma once

#include <cstdint>

#include "config/config_error.hpp"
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
  S xc_m = S(0);       ///< centre X [m], finite
  S yc_m = S(0);       ///< centre Y [m], finite
  S rc_m = S(10);      ///< radius r_c [m], > 0
  S wr_radps = S(1);   ///< angular rate W_r [rad/s], finite (paper: 1, 2, 3); kTangent: rc |Wr| >= 1e-3 m/s
  CircleHeading heading = CircleHeading::kAsWritten;

  ConfigError check() const {
    if (!math::isfinite(xc_m)) return {"xc_m", "a finite number [m]"};
    if (!math::isfinite(yc_m)) return {"yc_m", "a finite number [m]"};
    if (!(rc_m > S(0)) || !math::isfinite(rc_m)) return {"rc_m", "> 0 [m], finite"};
    if (!math::isfinite(wr_radps)) return {"wr_radps", "a finite number [rad/s]"};
    if (heading != CircleHeading::kAsWritten && heading != CircleHeading::kTangent) {
      return {"heading", "as_written or tangent"};
    }
    if (heading == CircleHeading::kTangent && !(rc_m * math::abs(wr_radps) >= min_reference_speed_mps<S>())) {
      return {"wr_radps", "rc_m * |wr_radps| >= 1e-3 m/s with heading = tangent (heading undefined at rest)"};
    }
    return {};
  }

  template <class T>
  CircleConfig<T> cast() const {
    return {T(xc_m), T(yc_m), T(rc_m), T(wr_radps), heading};
  }
};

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
    const S rc = config_.rc_m;
    const S w = config_.wr_radps;
    const S c = math::cos(w * t_s);
    const S s = math::sin(w * t_s);
    ReferenceSample<S> r;
    // Section 4.1 and its time derivatives.
    r.p << config_.xc_m + rc * c, config_.yc_m + rc * s, S(0);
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
