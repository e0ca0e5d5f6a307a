#include "plant/robot_plant.hpp"

#include "model/friction.hpp"

namespace skid::sim {

std::array<double, 4> RobotPlant::wheel_speeds_radps() const {
  const auto& p = plant_.vehicle();
  const model::WheelSlip<double> w = model::wheel_slip(p, x_[model::kVx], x_[model::kVy], x_[model::kOmega]);
  const double r = p.wheel_radius_m;
  return {w.vx1 / r, w.vx2 / r, w.vx2 / r, w.vx1 / r};  // wheels 1, 4 on the left; 2, 3 on the right
}

void RobotPlant::update_applied() {
  if (config_.motor.enabled) {
    const std::array<double, 4> speed = wheel_speeds_radps();
    for (int i = 0; i < 4; ++i) applied_.nm[i] = config_.motor.limit(targets_.nm[i], speed[static_cast<std::size_t>(i)]);
  } else {
    applied_ = targets_;
  }
  const model::SideForces<double> f = model::wheel_torques_to_side_forces(plant_.vehicle(), applied_);
  model::side_forces_to_inputs(plant_.vehicle(), f, applied_u_[0], applied_u_[1]);
}

}  // namespace skid::sim
