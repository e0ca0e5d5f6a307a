// Builds the controller a run asks for from the scenario's gains and estimates, in the arithmetic of
// `controllers.scalar` or the one given (host start-up code).
#pragma once

#include <memory>

#include "control/scalar_kind.hpp"
#include "control/tracking_controller.hpp"
#include "scenario/scenario.hpp"

namespace skid::sim {

std::unique_ptr<control::TrackingController<double>> make_controller(const Scenario& sc, control::ControllerKind kind);
std::unique_ptr<control::TrackingController<double>> make_controller(const Scenario& sc, control::ControllerKind kind,
                                                                      control::ScalarKind scalar);

}  // namespace skid::sim
