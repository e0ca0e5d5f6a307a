// A controller law of scalar S that owns its instance behind the double interface: the law `Law`
// (e.g. IolController<math::fixed::Q31_32>) is built from the double-precision model and gains converted to S,
// and ScalarBoundaryController<S> converts at the boundary. The law is a base so that it is constructed before
// the adapter that refers to it (base-from-member).
#pragma once

#include "control/controller_model.hpp"
#include "control/scalar_boundary_controller.hpp"

namespace skid::control {

namespace detail {
template <class Law>
struct LawHolder {
  Law law;
};
}  // namespace detail

template <class Law>
class ScalarBoundaryLaw : private detail::LawHolder<Law>, public ScalarBoundaryController<typename Law::Scalar> {
 public:
  using S = typename Law::Scalar;

  /// `gains` in double (the file's values), converted to S here (start-up: conversion saturation is counted in
  /// the law's events like any other).
  template <class Gains>
  ScalarBoundaryLaw(const ControllerModel<double>& model, const Gains& gains)
      : detail::LawHolder<Law>{Law(model.template cast<S>(), gains.template cast<S>())},
        ScalarBoundaryController<S>(this->detail::LawHolder<Law>::law) {}

  ScalarBoundaryLaw(const ScalarBoundaryLaw&) = delete;
  ScalarBoundaryLaw& operator=(const ScalarBoundaryLaw&) = delete;

  const Law& law() const { return this->detail::LawHolder<Law>::law; }
};

}  // namespace skid::control
