// Geometric and inertial parameters of the skid-steering vehicle (section 2.1, values of section 4:
// the ATRV-2 robot).
#pragma once

#include "config/param_table.hpp"

namespace skid::model {

template <class S>
struct VehicleParams {
  S a_m = S(0.37);             ///< distance from the centre of mass G to the front axle [m]
  S b_m = S(0.55);             ///< distance from G to the rear axle [m]
  S tau_m = S(0.315);          ///< half track width tau [m] (2 tau = 0.63 m)
  S wheel_radius_m = S(0.2);   ///< wheel radius r [m]
  S mass_kg = S(116.0);        ///< m [kg]
  S inertia_kgm2 = S(20.0);    ///< J about G [kg m^2] (the paper prints kg m^3, a unit typo)
  S d0_m = S(0.18);            ///< abscissa of the point of interest z in the body frame, 0 < d0 < a [m]
  S gravity_mps2 = S(9.81);    ///< g [m/s^2]

  /// The file keys (vehicle.*), units and ranges.
  static constexpr const config::ParamTable& params();
  /// Every value > 0 and 0 < d0 < a (section 2.2).
  config::ConfigError check() const;

  template <class T>
  VehicleParams<T> cast() const {
    return {T(a_m), T(b_m), T(tau_m), T(wheel_radius_m), T(mass_kg), T(inertia_kgm2), T(d0_m), T(gravity_mps2)};
  }
};

/// Coefficients of the friction model (5)-(7). The plant uses the true (terrain) values; each
/// controller holds its own estimates (mu_hat, fr_hat, beta_hat).
template <class S>
struct FrictionCoefficients {
  S mu = S(0.9);      ///< lateral friction coefficient mu [-]
  S fr = S(0.1);      ///< rolling resistance coefficient f_r [-]
  S beta = S(100.0);  ///< steepness of the tanh approximation of sign(.) [s/m]

  /// The file keys (estimates.*), units and ranges.
  static constexpr const config::ParamTable& params();
  /// mu, fr >= 0, beta > 0, all finite.
  config::ConfigError check() const { return config::check_params(*this); }

  template <class T>
  FrictionCoefficients<T> cast() const { return {T(mu), T(fr), T(beta)}; }
};

template <class S>
inline constexpr config::Param kVehicleParams[] = {
    config::number<&VehicleParams<S>::a_m>("a_m", "m", "[0.01, 10]", "distance a from the centre of mass G to the front axle"),
    config::number<&VehicleParams<S>::b_m>("b_m", "m", "[0.01, 10]", "distance b from G to the rear axle"),
    config::number<&VehicleParams<S>::tau_m>("tau_m", "m", "[0.01, 10]", "half track width tau"),
    config::number<&VehicleParams<S>::wheel_radius_m>("wheel_radius_m", "m", "[0.01, 5]", "wheel radius r"),
    config::number<&VehicleParams<S>::mass_kg>("mass_kg", "kg", "[0.1, 1e5]", "mass m"),
    config::number<&VehicleParams<S>::inertia_kgm2>("inertia_kgm2", "kg m^2", "[1e-3, 1e6]", "moment of inertia J about G"),
    config::number<&VehicleParams<S>::d0_m>("d0_m", "m", "[1e-3, 10]",
                                            "abscissa d0 of the point of interest z in the body frame (section 2.2)")
        .with_rule("< a_m (0 < d0_m < a_m, section 2.2)"),
    config::number<&VehicleParams<S>::gravity_mps2>("gravity_mps2", "m/s^2", "[0.1, 100]", "gravitational acceleration g"),
};

template <class S>
inline constexpr config::ParamTable kVehicleParamTable{kVehicleParams<S>};

template <class S>
constexpr const config::ParamTable& VehicleParams<S>::params() {
  return kVehicleParamTable<S>;
}

template <class S>
config::ConfigError VehicleParams<S>::check() const {
  if (const config::ConfigError e = config::check_params(*this); !e.ok()) return e;
  if (!(d0_m < a_m)) return config::rule_violation(params(), "d0_m");
  return {};
}

template <class S>
inline constexpr config::Param kFrictionCoefficientParams[] = {
    config::number<&FrictionCoefficients<S>::mu>("mu", "", "[0, 10]", "lateral friction coefficient mu of (6), (7)"),
    config::number<&FrictionCoefficients<S>::fr>("fr", "", "[0, 10]", "rolling resistance coefficient f_r of (5), (7)"),
    config::number<&FrictionCoefficients<S>::beta>("beta", "s/m", "[1e-3, 1e6]",
                                                   "steepness beta of the tanh that approximates sign() in (5)-(7)"),
};

template <class S>
inline constexpr config::ParamTable kFrictionCoefficientTable{kFrictionCoefficientParams<S>};

template <class S>
constexpr const config::ParamTable& FrictionCoefficients<S>::params() {
  return kFrictionCoefficientTable<S>;
}

}  // namespace skid::model
