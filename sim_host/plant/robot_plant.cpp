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
    // limit() per wheel is the clamp into bounds() at its speed; the wheels of a side share it (1, 4 left; 2, 3
    // right), so each side's bounds are computed once
    const std::array<double, 4> speed = wheel_speeds_at(x);
    const model::MotorEnvelope<double>::Bounds left = config_.motor.bounds(speed[0]);
    const model::MotorEnvelope<double>::Bounds right = config_.motor.bounds(speed[1]);
    applied.nm[0] = math::clamp(targets_.nm[0], left.lo_nm, left.hi_nm);
    applied.nm[1] = math::clamp(targets_.nm[1], right.lo_nm, right.hi_nm);
    applied.nm[2] = math::clamp(targets_.nm[2], right.lo_nm, right.hi_nm);
    applied.nm[3] = math::clamp(targets_.nm[3], left.lo_nm, left.hi_nm);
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
