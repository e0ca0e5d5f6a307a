#include "control/tracking_controller.hpp"

#include <cstddef>
#include <cstring>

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
  const auto i = static_cast<std::size_t>(k);
  return i < sizeof kControllerNames / sizeof kControllerNames[0] ? kControllerNames[i] : "unknown";
}

bool parse_controller_kind(const char* name, ControllerKind& kind) {
  for (std::size_t i = 0; i < sizeof kControllerNames / sizeof kControllerNames[0]; ++i) {
    if (name != nullptr && std::strcmp(name, kControllerNames[i]) == 0) {
      kind = static_cast<ControllerKind>(i);
      return true;
    }
  }
  return false;
}

}  // namespace skid::control
