// Text of the supervisor's fault records, made at the edge (the core keeps numbers only, app/fault.hpp): the
// names of the codes, reactions and states, and one line per record that names the node, the object, the
// code and the cycle, e.g. "EMCY (node 3) code 0x2310, error register 0x01 at cycle 412: quick stop".
// skid-fw prints it, skid-sim and skid-plant reuse it; tests assert on the codes, not on this text.
#pragma once

#include <string>

#include "app/control_node.hpp"
#include "app/fault.hpp"
#include "app/supervisor.hpp"

namespace skid::fault_text {

const char* to_string(app::FaultCode code);
const char* to_string(app::Reaction reaction);
const char* to_string(app::SupervisorState state);
const char* to_string(app::StopCause cause);

/// "what (node N): detail at cycle k", without the reaction.
std::string describe(const app::FaultRecord& r);
/// describe() and ": <reaction>".
std::string describe_with_reaction(const app::FaultRecord& r);
/// Why the node failed: its first fault described (for kConfigInvalid with the key and the allowed range);
/// "" when there was none.
std::string failure_reason(const app::ControlNode& node);

}  // namespace skid::fault_text
