// The three controllers of a robot configuration, built once at start-up without heap memory; the firmware
// runs the one it selects (control::ControllersConfig::active or the command line's choice).
#pragma once

#include "control/backstepping_controller.hpp"
#include "control/controller_model.hpp"
#include "control/controllers_config.hpp"
#include "control/dfl_controller.hpp"
#include "control/iol_controller.hpp"
#include "control/tracking_controller.hpp"

namespace skid::app {

class ControllerSet {
 public:
  ControllerSet(const control::ControllerModel<double>& model, const control::ControllersConfig<double>& config)
      : iol_(model, config.iol), dfl_(model, config.dfl), backstepping_(model, config.backstepping) {}

  control::TrackingController<double>& get(control::ControllerKind kind) {
    switch (kind) {
      case control::ControllerKind::kDfl:
        return dfl_;
      case control::ControllerKind::kBackstepping:
        return backstepping_;
      case control::ControllerKind::kIol:
        break;
    }
    return iol_;
  }

 private:
  control::IolController<double> iol_;
  control::DflController<double> dfl_;
  control::BacksteppingController<double> backstepping_;
};

}  // namespace skid::app
