#include "plant/plant.hpp"

#include "model/rigid_body_dynamics.hpp"

namespace skid::sim {

model::StateTerms<double> Plant::terms_at(const State& x) const {
  const FrictionAt f = friction_at(x);
  const model::FrictionCoefficients<double> c{f.mu, f.fr, beta_};
  return model::state_terms(vehicle_, c, x);
}

State Plant::derivative(const State& x, const model::StateTerms<double>& terms, const Input& u) const {
  return model::state_derivative(vehicle_, terms, x, u[0], u[1]);
}

State Plant::derivative(const State& x, const Input& u) const { return derivative(x, terms_at(x), u); }

State Plant::rk4_step(const State& x, const Input& u, double h) const {
  const State k1 = derivative(x, u);
  const State k2 = derivative(x + 0.5 * h * k1, u);
  const State k3 = derivative(x + 0.5 * h * k2, u);
  const State k4 = derivative(x + h * k3, u);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace skid::sim
