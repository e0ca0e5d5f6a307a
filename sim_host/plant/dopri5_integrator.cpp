#include "plant/dopri5_integrator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

namespace skid::sim {
namespace {

namespace odeint = boost::numeric::odeint;
using Vec = std::array<double, 6>;

/// odeint's ErrorChecker concept with one absolute tolerance per component: the largest ratio of the local error
/// estimate to abs_tol[i] + rel_tol |x_i| (> 1: reject). A non-finite estimate counts as too large.
class ComponentErrorChecker {
 public:
  using value_type = double;
  using algebra_type = odeint::array_algebra;  // what odeint picks for std::array
  using operations_type = odeint::default_operations;

  explicit ComponentErrorChecker(const AdaptiveTolerance& tol) : tol_(tol) {}

  template <class StateT, class DerivT, class ErrT, class TimeT>
  double error(algebra_type& /*algebra*/, const StateT& x_old, const DerivT& /*dxdt_old*/, ErrT& x_err,
               TimeT /*dt*/) const {
    double worst = 0;
    for (std::size_t i = 0; i < x_err.size(); ++i) {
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

using Stepper = odeint::runge_kutta_dopri5<Vec>;
using Controlled = odeint::controlled_runge_kutta<Stepper, ComponentErrorChecker>;

Vec to_vec(const State& x) { return {x[0], x[1], x[2], x[3], x[4], x[5]}; }

}  // namespace

bool Dopri5Integrator::advance(Rhs f, void* f_ctx, State& x, double span_s, OnStep on_step, void* step_ctx) {
  Controlled controlled{ComponentErrorChecker(tol_), odeint::default_step_adjuster<double, double>(), Stepper()};
  auto system = [&](const Vec& xv, Vec& dv, double /*t: autonomous within the span*/) {
    ++stats_.rhs_evals;
    State d;
    f(f_ctx, Eigen::Map<const State>(xv.data()), d);
    for (std::size_t i = 0; i < 6; ++i) dv[i] = d[static_cast<Eigen::Index>(i)];
  };

  ++stats_.periods;
  if (!(dt_ > 0)) dt_ = span_s;
  Vec xv = to_vec(x), dxdt{}, x_new{}, dxdt_new{};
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
      x = Eigen::Map<const State>(xv.data());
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
    x = Eigen::Map<const State>(xv.data());
    if (!on_step(step_ctx, t, h, x)) return false;
  }
  return true;
}

}  // namespace skid::sim
