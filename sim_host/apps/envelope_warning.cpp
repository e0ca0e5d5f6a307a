#include "apps/envelope_warning.hpp"

#include "check/reference_check.hpp"

namespace skid::sim {

std::string envelope_warning(const Scenario& sc, const std::string& file) {
  const FeasibilityReport check = check_reference(sc);
  if (check.feasible()) return "";
  return "warning: " + std::string(sc.robot.name) + ": " + check.verdict() + " (skid-sim check " + file +
         " for the table)\n" + check.advice();
}

}  // namespace skid::sim
