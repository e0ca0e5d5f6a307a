#include "plant/robot_plant.hpp"

#include <cassert>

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
    // limit() per wheel, with each side's bounds computed once: its wheels turn alike (1, 4 left; 2, 3 right)
    using Envelope = model::MotorEnvelope<double>;
    const std::array<double, 4> speed = wheel_speeds_at(x);
    const Envelope::Bounds left = config_.motor.bounds(speed[0]);
    const Envelope::Bounds right = config_.motor.bounds(speed[1]);
    applied.nm[0] = Envelope::within(targets_.nm[0], left);
    applied.nm[1] = Envelope::within(targets_.nm[1], right);
    applied.nm[2] = Envelope::within(targets_.nm[2], right);
    applied.nm[3] = Envelope::within(targets_.nm[3], left);
  } else {
    applied = targets_;
  }
  const model::SideForces<double> f = model::wheel_torques_to_side_forces(plant_.vehicle(), applied);
  model::side_forces_to_inputs(plant_.vehicle(), f, u[0], u[1]);
}

State RobotPlant::stage_derivative(const State& x, bool at_state) {
  assert(!at_state || x == x_);  // at_state: the span's first call (Dopri5Integrator::advance)
  if (!at_state) terms_ = plant_.terms_at(x);
  model::WheelTorques<double> applied;
  Input u;
  applied_at(x, applied, u);
  return plant_.derivative(x, terms_, u);
}

}  // namespace skid::sim
