// Compiles the IOL controller for the scalar types the firmware uses.
#include "control/iol_controller.hpp"
#include "math/fixed/q31_32.hpp"

namespace skid::control {

template struct IolGains<double>;
template struct IolGains<float>;
template class IolController<double>;
template class IolController<float>;
template struct IolGains<math::fixed::Q31_32>;
template class IolController<math::fixed::Q31_32>;

}  // namespace skid::control
