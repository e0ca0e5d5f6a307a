// The warning the firmware-mode commands (run, sweep, tune) print before they run a scenario whose reference is
// beyond the drives' envelope (docs/envelope.md): a warning, not a refusal.
#pragma once

#include <string>

#include "scenario/scenario.hpp"

namespace skid::sim {

/// "" when the scenario's nominal reference is within the envelope (check_reference), else
/// "warning: NAME: VERDICT (skid-sim check FILE for the table)\n" and the check's advice lines.
std::string envelope_warning(const Scenario& sc, const std::string& file);

}  // namespace skid::sim
