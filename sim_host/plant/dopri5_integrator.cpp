#include "plant/dopri5_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/numeric/odeint/algebra/vector_space_algebra.hpp>
#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

namespace skid::sim {
namespace {

namespace odeint = boost::numeric::odeint;

/// odeint's ErrorChecker concept with one absolute tolerance per component: the largest ratio of the local error
/// estimate to abs_tol[i] + rel_tol |x_i| (> 1: reject). A non-finite estimate counts as too large.
class ComponentErrorChecker {
 public:
  using value_type = double;
  using algebra_type = odeint::vector_space_algebra;
  using operations_type = odeint::default_operations;

  explicit ComponentErrorChecker(const AdaptiveTolerance& tol) : tol_(tol) {}

  template <class StateT, class DerivT, class ErrT, class TimeT>
  double error(algebra_type& /*algebra*/, const StateT& x_old, const DerivT& /*dxdt_old*/, ErrT& x_err,
               TimeT /*dt*/) const {
    double worst = 0;
    for (Eigen::Index i = 0; i < x_err.size(); ++i) {
      const double scale = tol_.abs_tol[i] + tol_.rel_tol * std::fabs(x_old[i]);
      const double r = std::fabs(x_err[i]) / scale;
      if (!(r <= std::numeric_limits<double>::max())) return std::numeric_limits<double>::infinity();
      worst = std::max(worst, r);
    }
    return worst;
  }

 private:
  AdaptiveTolerance tol_;
};

// The state is the Eigen vector itself, so that the right-hand side reads and writes odeint's buffers directly;
// vector_space_algebra forms the stage sums as Eigen expressions, element by element in the order odeint's
// operations write them (the same values as its array algebra gave: the integration did not change by a bit).
using Stepper = odeint::runge_kutta_dopri5<State, double, State, double, odeint::vector_space_algebra>;
using Controlled = odeint::controlled_runge_kutta<Stepper, ComponentErrorChecker>;

}  // namespace

bool Dopri5Integrator::advance(Rhs f, void* f_ctx, State& x, double span_s, OnStep on_step, void* step_ctx) {
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
  // odeint copies the stepper in; its stage buffers are not initialized before the first step writes them
  Controlled controlled{ComponentErrorChecker(tol_), odeint::default_step_adjuster<double, double>(), Stepper()};
#pragma GCC diagnostic pop
  auto system = [&](const State& xv, State& dv, double /*t: autonomous within the span*/) {
    ++stats_.rhs_evals;
    f(f_ctx, xv, dv);
  };

  ++stats_.periods;
  if (!(dt_ > 0)) dt_ = span_s;
  State xv = x, dxdt, x_new, dxdt_new;
  system(xv, dxdt, 0.0);  // the span's inputs are new: the derivative at its start is not the last one's
  double t = 0;
  while (t < span_s) {
    const double rest = span_s - t;
    // equal steps of at most the proposal over the rest of the span; the last one ends at span_s exactly
    const double n = std::ceil(rest / dt_ * (1 - 1e-12));
    const bool last = n <= 1;
    const double h = last ? rest : rest / n;
    double h_next = h, t_step = t;
    bool accepted = controlled.try_step(system, xv, dxdt, t_step, x_new, dxdt_new, h_next) == odeint::success;
    if (!accepted && h_next < kMinStepS) {
      // the error cannot be met at any step size worth taking (a discontinuity, or a non-finite state): take the
      // smallest step and let the caller's checks judge the state
      const double h_min = std::min(kMinStepS, rest);
      controlled.stepper().do_step(system, xv, dxdt, t, x_new, dxdt_new, h_min);
      ++stats_.forced;
      ++stats_.accepted;
      t = h_min >= rest ? span_s : t + h_min;
      dt_ = kMinStepS;
      xv = x_new;
      dxdt = dxdt_new;
      x = xv;
      if (!on_step(step_ctx, t, h_min, x)) return false;
      continue;
    }
    if (!accepted) {
      ++stats_.rejected;
      dt_ = h_next;
      continue;
    }
    ++stats_.accepted;
    t = last ? span_s : t + h;
    // A step shortened to fit the span says nothing against a longer proposal, unless its error was too
    // close to the tolerance for the controller to grow it.
    dt_ = h_next > h ? std::max(dt_, h_next) : std::min(dt_, h_next);
    dt_ = std::min(dt_, span_s);
    xv = x_new;
    dxdt = dxdt_new;
    x = xv;
    if (!on_step(step_ctx, t, h, x)) return false;
  }
  return true;
}

}  // namespace skid::sim
