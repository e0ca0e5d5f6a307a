#include "sim/controller_factory.hpp"

#include "control/backstepping_controller.hpp"
#include "control/dfl_controller.hpp"
#include "control/iol_controller.hpp"
#include "control/scalar_boundary_law.hpp"
#include "math/fixed/q31_32.hpp"

namespace skid::sim {

namespace {

/// The law `kind` in scalar S: double directly, float and fixed point behind the double boundary.
template <class S>
std::unique_ptr<control::TrackingController<double>> make_in(const Scenario& sc, control::ControllerKind kind) {
  const control::ControllerModel<double> model = sc.controller_model();
  const auto& c = sc.robot.controllers;
  if constexpr (std::is_same_v<S, double>) {
    switch (kind) {
      case control::ControllerKind::kIol:
        return std::make_unique<control::IolController<double>>(model, c.iol);
      case control::ControllerKind::kDfl:
        return std::make_unique<control::DflController<double>>(model, c.dfl);
      case control::ControllerKind::kBackstepping:
        return std::make_unique<control::BacksteppingController<double>>(model, c.backstepping);
    }
  } else {
    switch (kind) {
      case control::ControllerKind::kIol:
        return std::make_unique<control::ScalarBoundaryLaw<control::IolController<S>>>(model, c.iol);
      case control::ControllerKind::kDfl:
        return std::make_unique<control::ScalarBoundaryLaw<control::DflController<S>>>(model, c.dfl);
      case control::ControllerKind::kBackstepping:
        return std::make_unique<control::ScalarBoundaryLaw<control::BacksteppingController<S>>>(model,
                                                                                                c.backstepping);
    }
  }
  return nullptr;
}

}  // namespace

std::unique_ptr<control::TrackingController<double>> make_controller(const Scenario& sc, control::ControllerKind kind) {
  return make_controller(sc, kind, sc.robot.controllers.scalar);
}

std::unique_ptr<control::TrackingController<double>> make_controller(const Scenario& sc, control::ControllerKind kind,
                                                                      control::ScalarKind scalar) {
  switch (scalar) {
    case control::ScalarKind::kFloat:
      return make_in<float>(sc, kind);
    case control::ScalarKind::kFixed:
      return make_in<math::fixed::Q31_32>(sc, kind);
    case control::ScalarKind::kDouble:
      break;
  }
  return make_in<double>(sc, kind);
}

}  // namespace skid::sim
