// Explicit instantiations of the dynamic feedback linearization baseline for the scalar types of the core.
#include "control/dfl_controller.hpp"
#include "math/fixed/q31_32.hpp"

namespace skid::control {

template struct DflGains<double>;
template struct DflGains<float>;
template class DflController<double>;
template class DflController<float>;
template struct DflGains<math::fixed::Q31_32>;
template class DflController<math::fixed::Q31_32>;

}  // namespace skid::control
