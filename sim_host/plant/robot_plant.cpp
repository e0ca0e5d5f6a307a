#include "plant/robot_plant.hpp"

#include "model/friction.hpp"

namespace skid::sim {

std::array<double, 4> RobotPlant::wheel_speeds_radps() const { return wheel_speeds_at(x_); }

std::array<double, 4> RobotPlant::wheel_speeds_at(const State& x) const {
  const auto& p = plant_.vehicle();
  const model::WheelSlip<double> w = model::wheel_slip(p, x[model::kVx], x[model::kVy], x[model::kOmega]);
  const double r = p.wheel_radius_m;
  return {w.vx1 / r, w.vx2 / r, w.vx2 / r, w.vx1 / r};  // wheels 1, 4 on the left; 2, 3 on the right
}

void RobotPlant::update_applied() { applied_at(x_, applied_, applied_u_); }

void RobotPlant::applied_at(const State& x, model::WheelTorques<double>& applied, Input& u) const {
  if (config_.motor.enabled) {
    const std::array<double, 4> speed = wheel_speeds_at(x);
    for (int i = 0; i < 4; ++i) applied.nm[i] = config_.motor.limit(targets_.nm[i], speed[static_cast<std::size_t>(i)]);
  } else {
    applied = targets_;
  }
  const model::SideForces<double> f = model::wheel_torques_to_side_forces(plant_.vehicle(), applied);
  model::side_forces_to_inputs(plant_.vehicle(), f, u[0], u[1]);
}

State RobotPlant::derivative_at(const State& x) const {
  model::WheelTorques<double> applied;
  Input u;
  applied_at(x, applied, u);
  return plant_.derivative(x, u);
}

}  // namespace skid::sim
