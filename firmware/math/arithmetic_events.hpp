// What the arithmetic of one controller instance ran into: saturations, divisions by zero and domain
// errors of the fixed-point scalar (math/fixed/q31_32.hpp). The scalar's operators are free functions,
// so they report to the *active* event sink: ArithmeticScope<S> makes an instance's own counters active
// for the duration of its step and restores the previous sink afterwards (nesting, and an interrupt
// that opens its own scope, are therefore safe). For floating-point S the scope does nothing and the
// counters stay zero.
#pragma once

#include <cstdint>

namespace skid::math {

struct ArithmeticEvents {
  std::uint32_t saturations = 0;        ///< results (or conversions) beyond the range, clamped to +-max
  std::uint32_t divisions_by_zero = 0;  ///< x / 0: +-max for x != 0, 0 for 0 / 0
  std::uint32_t domain_errors = 0;      ///< sqrt of a negative number (result 0)

  constexpr std::uint32_t total() const { return saturations + divisions_by_zero + domain_errors; }
  constexpr bool operator==(const ArithmeticEvents&) const = default;
};

/// Primary template: scalars without events (double, float). The fixed-point header specializes it.
template <class S>
class ArithmeticScope {
 public:
  explicit ArithmeticScope(ArithmeticEvents& /*sink*/) {}
  ArithmeticScope(const ArithmeticScope&) = delete;
  ArithmeticScope& operator=(const ArithmeticScope&) = delete;
};

}  // namespace skid::math
