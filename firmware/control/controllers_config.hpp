// The controllers of a robot configuration (the file's `controllers` mapping): the gains of all three and
// which one runs.
#pragma once

#include "config/param_table.hpp"
#include "control/backstepping_controller.hpp"
#include "control/dfl_controller.hpp"
#include "control/iol_controller.hpp"
#include "control/scalar_kind.hpp"
#include "control/tracking_controller.hpp"

namespace skid::control {

template <class S>
struct ControllersConfig {
  ControllerKind active = ControllerKind::kIol;  ///< the controller skid-fw runs (its --controller overrides it)
  ScalarKind scalar = ScalarKind::kDouble;       ///< the arithmetic the controller computes in
  IolGains<S> iol{};
  DflGains<S> dfl{};
  BacksteppingGains<S> backstepping{};

  /// The file keys (controllers.*).
  static constexpr const config::ParamTable& params();
  /// Every controller's gains (not only the active one's: a run may switch).
  config::ConfigError check() const { return config::check_params(*this); }

  template <class T>
  ControllersConfig<T> cast() const {
    return {active, scalar, iol.template cast<T>(), dfl.template cast<T>(), backstepping.template cast<T>()};
  }
};

template <class S>
inline constexpr config::Param kControllersParams[] = {
    config::choice<&ControllersConfig<S>::active>("active", kControllerNames,
                                                  "the controller the firmware runs (skid-fw --controller overrides it)"),
    config::choice<&ControllersConfig<S>::scalar>(
        "scalar", kScalarNames,
        "the controller's arithmetic: double, float, or the Q31.32 fixed point of FPU-less targets "
        "(docs/fixed-point.md); the plant, the bus codecs and the node stay in double"),
    // The sections are named as the controllers are (kControllerNames).
    config::section<&ControllersConfig<S>::iol>(kControllerNames[static_cast<int>(ControllerKind::kIol)],
                                                "the proposed controller, (15) and (20)-(25) with (42)"),
    config::section<&ControllersConfig<S>::dfl>(kControllerNames[static_cast<int>(ControllerKind::kDfl)],
                                                "dynamic feedback linearization (docs/baselines.md)"),
    config::section<&ControllersConfig<S>::backstepping>(
        kControllerNames[static_cast<int>(ControllerKind::kBackstepping)],
        "the substitute adaptive backstepping law (docs/backstepping-substitute.md)"),
};

template <class S>
inline constexpr config::ParamTable kControllersTable{kControllersParams<S>};

template <class S>
constexpr const config::ParamTable& ControllersConfig<S>::params() {
  return kControllersTable<S>;
}

}  // namespace skid::control
