// Explicit instantiations of the trajectory templates for the scalar types of the core, so that the core
// library compiles (and warns about) every member for double and float.
#include "trajectory/any_trajectory.hpp"
#include "trajectory/circle_trajectory.hpp"
#include "trajectory/heading.hpp"
#include "trajectory/polynomial_trajectory.hpp"
#include "trajectory/sine_trajectory.hpp"
#include "trajectory/spline_trajectory.hpp"
#include "trajectory/trajectory_config.hpp"

namespace skid::trajectory {

#define SKID_INSTANTIATE_TRAJECTORIES(S)                                        \
  template struct CircleConfig<S>;                                              \
  template class CircleTrajectory<S>;                                           \
  template struct PolynomialConfig<S>;                                          \
  template class PolynomialTrajectory<S>;                                       \
  template struct SineConfig<S>;                                                \
  template class SineTrajectory<S>;                                             \
  template struct SplineConfig<S>;                                              \
  template class SplineTrajectory<S>;                                           \
  template struct TrajectoryConfig<S>;                                          \
  template class AnyTrajectory<S>;                                              \
  template class HeadingTable<S, kPolynomialHeadingCells + 1>;                  \
  template TangentHeading<S> tangent_heading<S>(const PathDerivatives<S>&);     \
  template PolynomialValue<S> evaluate_polynomial<S>(const PolynomialCoefficients<S>&, S);

SKID_INSTANTIATE_TRAJECTORIES(double)
SKID_INSTANTIATE_TRAJECTORIES(float)
SKID_INSTANTIATE_TRAJECTORIES(math::fixed::Q31_32)

#undef SKID_INSTANTIATE_TRAJECTORIES

}  // namespace skid::trajectory
