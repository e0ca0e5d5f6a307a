// Compiles the allocation and the reference time governor for the scalar types of the core.
#include "control/reference_governor.hpp"
#include "control/wheel_allocation.hpp"
#include "math/fixed/q31_32.hpp"

namespace skid::control {

#define SKID_INSTANTIATE_ENVELOPE(S)                                                                              \
  template struct AllocationConfig<S>;                                                                            \
  template Allocation<S> allocate<S>(const model::VehicleParams<S>&, const WheelBounds<S>&, S, S,                 \
                                     const AllocationConfig<S>&);                                                 \
  template WheelBounds<S> wheel_bounds<S>(const model::MotorEnvelope<S>&, const S (&)[4], const S (&)[4]);        \
  template struct GovernorConfig<S>;                                                                              \
  template class ReferenceGovernor<S>;                                                                            \
  template trajectory::ReferenceSample<S> time_scaled<S>(const trajectory::ReferenceSample<S>&, S, S, S);

SKID_INSTANTIATE_ENVELOPE(double)
SKID_INSTANTIATE_ENVELOPE(float)
SKID_INSTANTIATE_ENVELOPE(math::fixed::Q31_32)

#undef SKID_INSTANTIATE_ENVELOPE

}  // namespace skid::control
