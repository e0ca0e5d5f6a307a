// The robot as the bus sees it, minus the bus: the plant, four wheel motors with their torque envelope,
// and the torque targets the drives hold. Integrates one control period at a time with the targets held
// (zero-order hold), the motor envelope applied at every RK4 substep from the current wheel speeds.
// Used by the firmware-mode simulation and by the emulated drives of skid-plant, so that both follow one
// timing contract (docs/timing.md).
#pragma once

#include <array>

#include "model/input_map.hpp"
#include "model/motor_envelope.hpp"
#include "plant/plant.hpp"

namespace skid::sim {

struct RobotPlantConfig {
  double substep_s = 1e-4;                 ///< RK4 substep [s]
  model::MotorEnvelope<double> motor;      ///< applied when motor.enabled
};

class RobotPlant {
 public:
  RobotPlant(const Plant& plant, const RobotPlantConfig& config, const State& x0)
      : plant_(plant), config_(config), x_(x0) {}

  const Plant& plant() const { return plant_; }
  const State& state() const { return x_; }

  /// Torque targets at the wheel shafts [N m], wheel order of eq. (3); held until changed.
  void set_torque_targets(const model::WheelTorques<double>& targets) { targets_ = targets; }
  const model::WheelTorques<double>& torque_targets() const { return targets_; }

  /// Torques the motors delivered in the last substep, and the resulting u = (F1, F2).
  const model::WheelTorques<double>& applied_torques() const { return applied_; }
  const Input& applied_input() const { return applied_u_; }

  /// Wheel angular speeds from the contact-point velocities (3), wheels rolling without longitudinal slip.
  std::array<double, 4> wheel_speeds_radps() const;

  /// Integrates n_substeps substeps. on_substep(t_rel_s, x) is called after each one (for error
  /// accumulation and divergence checks); if it returns false integration stops early and false is returned.
  template <class OnSubstep>
  bool advance(int n_substeps, OnSubstep&& on_substep) {
    for (int i = 0; i < n_substeps; ++i) {
      update_applied();
      x_ = plant_.rk4_step(x_, applied_u_, config_.substep_s);
      if (!on_substep(static_cast<double>(i + 1) * config_.substep_s, x_)) return false;
    }
    return true;
  }

 private:
  void update_applied();

  Plant plant_;
  RobotPlantConfig config_;
  State x_;
  model::WheelTorques<double> targets_{{0, 0, 0, 0}};
  model::WheelTorques<double> applied_{{0, 0, 0, 0}};
  Input applied_u_ = Input::Zero();
};

}  // namespace skid::sim
