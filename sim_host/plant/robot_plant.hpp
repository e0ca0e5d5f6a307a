// The robot as the bus sees it, minus the bus: the plant, four wheel motors with their torque envelope,
// and the torque targets the drives hold. Integrates one control period at a time with the targets held
// (zero-order hold): with rk4, the motor envelope applied at every RK4 substep from the current wheel speeds;
// with dopri5, the envelope evaluated at every stage from that stage's wheel speeds (plant_integrator.hpp).
// Used by the firmware-mode simulation and by the emulated drives of skid-plant, so that both follow one
// timing contract (docs/timing.md).
#pragma once

#include <array>
#include <cmath>
#include <type_traits>

#include "model/input_map.hpp"
#include "model/motor_envelope.hpp"
#include "plant/dopri5_integrator.hpp"
#include "plant/plant.hpp"
#include "plant/plant_integrator.hpp"

namespace skid::sim {

struct RobotPlantConfig {
  double substep_s = 1e-4;                 ///< RK4 substep [s]
  model::MotorEnvelope<double> motor;      ///< applied when motor.enabled
  PlantIntegrator integrator = PlantIntegrator::kRk4;  ///< of advance_period()
  AdaptiveTolerance tolerance{};           ///< dopri5's error control
};

class RobotPlant {
 public:
  RobotPlant(const Plant& plant, const RobotPlantConfig& config, const State& x0)
      : plant_(plant), config_(config), x_(x0), dopri5_(config.tolerance) {}

  const Plant& plant() const { return plant_; }
  const State& state() const { return x_; }

  /// Torque targets at the wheel shafts [N m], wheel order of eq. (3); held until changed.
  void set_torque_targets(const model::WheelTorques<double>& targets) { targets_ = targets; }
  const model::WheelTorques<double>& torque_targets() const { return targets_; }

  /// Torques the motors delivered in the last substep, and the resulting u = (F1, F2).
  /// dopri5: what they deliver at the end of the last period.
  const model::WheelTorques<double>& applied_torques() const { return applied_; }
  const Input& applied_input() const { return applied_u_; }

  /// Wheel angular speeds from the contact-point velocities (3), wheels rolling without longitudinal slip.
  std::array<double, 4> wheel_speeds_radps() const;

  /// Integrates n_substeps RK4 substeps. on_substep(t_rel_s, x) is called after each one (for error
  /// accumulation and divergence checks); if it returns false integration stops early and false is returned.
  template <class OnSubstep>
  bool advance(int n_substeps, OnSubstep&& on_substep) {
    terms_of_state_ = false;
    for (int i = 0; i < n_substeps; ++i) {
      update_applied();
      x_ = plant_.rk4_step(x_, applied_u_, config_.substep_s);
      if (!on_substep(static_cast<double>(i + 1) * config_.substep_s, x_)) return false;
    }
    return true;
  }

  /// Integrates one span of period_s (a control period) with the configured integrator: rk4 in substeps of
  /// substep_s (period_s a whole multiple of it), dopri5 in adaptive steps ending exactly at period_s.
  /// on_step(t_rel_s, h_s, x) is called after each (sub)step with state() == x; false stops early and returns false.
  template <class OnStep>
  bool advance_period(double period_s, OnStep&& on_step) {
    if (config_.integrator == PlantIntegrator::kRk4) {
      const int n = static_cast<int>(std::llround(period_s / config_.substep_s));
      return advance(n, [&](double t_rel_s, const State& x) { return on_step(t_rel_s, config_.substep_s, x); });
    }
    using F = std::remove_reference_t<OnStep>;
    struct Ctx {
      RobotPlant* self;
      F* f;
    } ctx{this, &on_step};
    // The span's first derivative is at x_, where the previous span's last one was (Dopri5Integrator::advance):
    // the inputs are new, the state terms are those.
    struct Rhs {
      RobotPlant* self;
      bool at_state;  ///< the next call is at x_, whose state terms are in terms_
    } rhs{this, terms_of_state_};
    const bool ok = dopri5_.advance(
        [](void* p, const State& x, State& dxdt) {
          Rhs& r = *static_cast<Rhs*>(p);
          dxdt = r.self->stage_derivative(x, r.at_state);
          r.at_state = false;
        },
        &rhs, x_, period_s,
        [](void* p, double t_rel_s, double h_s, const State& x) {
          Ctx& c = *static_cast<Ctx*>(p);
          c.self->x_ = x;
          return (*c.f)(t_rel_s, h_s, x);
        },
        &ctx);
    terms_of_state_ = true;
    update_applied();
    return ok;
  }

  /// The counters of dopri5 (zero with rk4).
  const AdaptiveStats& integration_stats() const { return dopri5_.stats(); }

 private:
  void update_applied();
  /// The torques the motors deliver at x's wheel speeds for the held targets, and the resulting u.
  void applied_at(const State& x, model::WheelTorques<double>& applied, Input& u) const;
  std::array<double, 4> wheel_speeds_at(const State& x) const;
  /// dx/dt at a stage state x of dopri5 with the motors' torques at x's wheel speeds (the envelope applied to the
  /// held targets); x's state terms are kept in terms_, or taken from there when at_state (x is x_).
  State stage_derivative(const State& x, bool at_state);

  Plant plant_;
  RobotPlantConfig config_;
  State x_;
  model::WheelTorques<double> targets_{{0, 0, 0, 0}};
  model::WheelTorques<double> applied_{{0, 0, 0, 0}};
  Input applied_u_ = Input::Zero();
  Dopri5Integrator dopri5_;
  model::StateTerms<double> terms_{};  ///< of the last stage_derivative()
  bool terms_of_state_ = false;        ///< terms_ are x_'s (after a dopri5 span)
};

}  // namespace skid::sim
