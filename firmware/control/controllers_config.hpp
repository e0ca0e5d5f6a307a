// The controllers of a robot configuration (the file's `controllers` mapping): the gains of all three and
// which one runs.
#pragma once

#include "config/param_table.hpp"
#include "control/backstepping_controller.hpp"
#include "control/dfl_controller.hpp"
#include "control/iol_controller.hpp"
#include "control/tracking_controller.hpp"

namespace skid::control {

template <class S>
struct ControllersConfig {
  ControllerKind active = ControllerKind::kIol;  ///< the controller skid-fw runs (its --controller overrides it)
  IolGains<S> iol{};
  DflGains<S> dfl{};
  BacksteppingGains<S> backstepping{};

  /// The file keys (controllers.*).
  static constexpr const config::ParamTable& params();
  /// Every controller's gains (not only the active one's: a run may switch).
  config::ConfigError check() const { return config::check_params(*this); }

  template <class T>
  ControllersConfig<T> cast() const {
    return {active, iol.template cast<T>(), dfl.template cast<T>(), backstepping.template cast<T>()};
  }
};

template <class S>
inline constexpr config::Param kControllersParams[] = {
    config::choice<&ControllersConfig<S>::active>("active", kControllerNames,
                                                  "the controller the firmware runs (skid-fw --controller overrides it)"),
    config::section<&ControllersConfig<S>::iol>("iol", "the proposed controller, (15) and (20)-(25) with (42)"),
    config::section<&ControllersConfig<S>::dfl>("dfl", "dynamic feedback linearization (docs/baselines.md)"),
    config::section<&ControllersConfig<S>::backstepping>(
        "backstepping", "the substitute adaptive backstepping law (docs/backstepping-substitute.md)"),
};

template <class S>
inline constexpr config::ParamTable kControllersTable{kControllersParams<S>};

template <class S>
constexpr const config::ParamTable& ControllersConfig<S>::params() {
  return kControllersTable<S>;
}

}  // namespace skid::control
