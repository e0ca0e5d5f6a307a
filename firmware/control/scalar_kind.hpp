// The arithmetic a controller computes in (the file's `controllers.scalar`): double, float or the Q31.32
// fixed point (docs/fixed-point.md). The caller (the control node, the simulator's plant) stays in double;
// a float or fixed controller runs behind control::ScalarBoundaryController.
#pragma once

#include <cstdint>

namespace skid::control {

enum class ScalarKind : std::uint8_t { kDouble = 0, kFloat, kFixed };

/// The names as files and command lines write them, indexed by ScalarKind.
inline constexpr const char* kScalarNames[] = {"double", "float", "fixed"};

}  // namespace skid::control
