// The simulated vehicle: the 6-state dynamics (1), (4)-(7) with terrain-dependent friction, integrated
// with fixed-step classical Runge-Kutta (RK4).
#pragma once

#include <Eigen/Core>

#include "model/rigid_body_dynamics.hpp"
#include "model/vehicle_params.hpp"
#include "model/vehicle_state.hpp"
#include "plant/terrain.hpp"

namespace skid::sim {

using State = model::StateVector<double>;
using Input = Eigen::Vector2d;  ///< (F1 [N], F2 [N m])

class Plant {
 public:
  Plant(const model::VehicleParams<double>& vehicle, double beta, const TerrainMap& terrain)
      : vehicle_(vehicle), beta_(beta), terrain_(terrain) {}

  const model::VehicleParams<double>& vehicle() const { return vehicle_; }
  double beta() const { return beta_; }
  const TerrainMap& terrain() const { return terrain_; }

  /// dx/dt with the friction coefficients of the terrain under the centre of mass.
  State derivative(const State& x, const Input& u) const;
  /// The same from x's state terms (terms_at(x)): what depends on the state alone, for several inputs at one x.
  State derivative(const State& x, const model::StateTerms<double>& terms, const Input& u) const;
  model::StateTerms<double> terms_at(const State& x) const;

  /// One RK4 step of length h_s with u held constant.
  State rk4_step(const State& x, const Input& u, double h_s) const;

  FrictionAt friction_at(const State& x) const { return terrain_.at(x[model::kX], x[model::kY]); }

 private:
  model::VehicleParams<double> vehicle_;
  double beta_;
  TerrainMap terrain_;
};

}  // namespace skid::sim
