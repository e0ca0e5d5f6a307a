#include "sim/controller_factory.hpp"

#include "control/backstepping_controller.hpp"
#include "control/dfl_controller.hpp"
#include "control/iol_controller.hpp"

namespace skid::sim {

std::unique_ptr<control::TrackingController<double>> make_controller(const Scenario& sc, control::ControllerKind kind) {
  switch (kind) {
    case control::ControllerKind::kIol:
      return std::make_unique<control::IolController<double>>(sc.controller_model(), sc.robot.controllers.iol);
    case control::ControllerKind::kDfl:
      return std::make_unique<control::DflController<double>>(sc.controller_model(), sc.robot.controllers.dfl);
    case control::ControllerKind::kBackstepping:
      return std::make_unique<control::BacksteppingController<double>>(sc.controller_model(), sc.robot.controllers.backstepping);
  }
  return nullptr;
}

}  // namespace skid::sim
