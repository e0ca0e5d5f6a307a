// Explicit instantiations of the substitute backstepping controller (backstepping_controller.hpp).
#include "control/backstepping_controller.hpp"

namespace skid::control {

template struct BacksteppingGains<double>;
template struct BacksteppingGains<float>;
template class BacksteppingController<double>;
template class BacksteppingController<float>;
template struct BacksteppingGains<math::fixed::Q31_32>;
template class BacksteppingController<math::fixed::Q31_32>;

}  // namespace skid::control
