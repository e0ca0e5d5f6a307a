#include "control/tracking_controller.hpp"

namespace skid::control {

const char* to_string(ControlStatus s) {
  switch (s) {
    case ControlStatus::kOk: return "ok";
    case ControlStatus::kSingularGain: return "singular-gain";
    case ControlStatus::kVelocityFloor: return "velocity-floor";
    case ControlStatus::kNonFinite: return "non-finite";
    case ControlStatus::kSaturated: return "saturated";
  }
  return "unknown";
}

const char* to_string(ControllerKind k) {
  switch (k) {
    case ControllerKind::kIol: return "iol";
    case ControllerKind::kDfl: return "dfl";
    case ControllerKind::kBackstepping: return "backstepping";
  }
  return "unknown";
}

}  // namespace skid::control
