// The three controllers of a robot configuration, built once at start-up without heap memory, in the
// arithmetic the configuration names (control::ControllersConfig::scalar); the firmware runs the one it
// selects (control::ControllersConfig::active or the command line's choice). Float and fixed-point laws run
// behind control::ScalarBoundaryController, so the node always sees a TrackingController<double>.
#pragma once

#include "control/backstepping_controller.hpp"
#include "control/controller_model.hpp"
#include "control/controllers_config.hpp"
#include "control/dfl_controller.hpp"
#include "control/iol_controller.hpp"
#include "control/scalar_boundary_law.hpp"
#include "control/scalar_kind.hpp"
#include "control/tracking_controller.hpp"
#include "math/fixed/q31_32.hpp"

namespace skid::app {

namespace detail {
/// The three laws, each built from (model, its gains), selectable by kind.
template <class Iol, class Dfl, class Backstepping>
struct Laws {
  Laws(const control::ControllerModel<double>& model, const control::ControllersConfig<double>& config)
      : iol(model, config.iol), dfl(model, config.dfl), backstepping(model, config.backstepping) {}

  control::TrackingController<double>& get(control::ControllerKind kind) {
    switch (kind) {
      case control::ControllerKind::kDfl:
        return dfl;
      case control::ControllerKind::kBackstepping:
        return backstepping;
      case control::ControllerKind::kIol:
        break;
    }
    return iol;
  }

  Iol iol;
  Dfl dfl;
  Backstepping backstepping;
};

template <class S>
using BoundaryLaws = Laws<control::ScalarBoundaryLaw<control::IolController<S>>,
                          control::ScalarBoundaryLaw<control::DflController<S>>,
                          control::ScalarBoundaryLaw<control::BacksteppingController<S>>>;
}  // namespace detail

class ControllerSet {
 public:
  ControllerSet(const control::ControllerModel<double>& model, const control::ControllersConfig<double>& config)
      : scalar_(config.scalar), double_(model, config), float_(model, config), fixed_(model, config) {}

  /// The controller `kind` in the configured arithmetic.
  control::TrackingController<double>& get(control::ControllerKind kind) {
    switch (scalar_) {
      case control::ScalarKind::kFloat:
        return float_.get(kind);
      case control::ScalarKind::kFixed:
        return fixed_.get(kind);
      case control::ScalarKind::kDouble:
        break;
    }
    return double_.get(kind);
  }

 private:
  control::ScalarKind scalar_;
  detail::Laws<control::IolController<double>, control::DflController<double>, control::BacksteppingController<double>>
      double_;
  detail::BoundaryLaws<float> float_;
  detail::BoundaryLaws<math::fixed::Q31_32> fixed_;
};

}  // namespace skid::app
