// Running one scenario with one controller in one of the two timings:
// - paper mode: the controller is evaluated at every RK4 stage and its internal state is integrated
//   with the plant's, as in the paper's simulations; no actuator limits;
// - firmware mode: the firmware's control node (firmware/app ControlNode) and the emulated robot
//   (sim_host/emu RobotEmulator: CiA 402 drives, localization node, plant with the motor envelope) on
//   an in-memory CAN bus with a lock-step clock, in one thread: the same frames, the same loop
//   (app::run_lockstep) and the same timing contract as skid-fw + skid-plant over vcan (docs/timing.md,
//   docs/hil.md). The controller sees the state as decoded from the localization frames and its
//   torques go through the INTEGER16 target RPDO. RMS and divergence use the plant's true state at
//   substep resolution; the peaks are of the commanded u.
#pragma once

#include <cstdint>
#include <string>

#include "control/tracking_controller.hpp"
#include "model/input_map.hpp"
#include "plant/plant.hpp"
#include "scenario/scenario.hpp"

namespace skid::sim {

/// One logged instant: what the controller saw and did, and the plant's truth.
struct RunSample {
  double t_s = 0;
  // controller side
  trajectory::ReferenceSample<double> ref;
  State measured;                          ///< state the controller was given
  control::ControlOutput<double> control;  ///< its output and diagnostics
  model::WheelTorques<double> torque_command{{0, 0, 0, 0}};  ///< wheel torques sent to the drives [N m]
  // plant side
  State truth;
  Eigen::Vector3d p_tilde = Eigen::Vector3d::Zero();  ///< true pose error (8) [m, m, rad]
  model::WheelTorques<double> torque_applied{{0, 0, 0, 0}};  ///< delivered by the motors [N m]
  Input u_applied = Input::Zero();                            ///< resulting (F1, F2)
  FrictionAt friction{0, 0};                                  ///< mu, f_r under the vehicle
  // the envelope (docs/envelope.md): firmware mode's governor and allocation; paper mode: s = t, u as asked
  double s_s = 0;                                   ///< reference time of ref [s]
  double sdot = 1;                                  ///< its rate
  Input u_achieved = Input::Zero();                 ///< (F1, F2) the allocation gave
  control::LimitFlags limits;                       ///< directions the allocation could not follow
  double path_distance_m = 0;                       ///< distance from z to the reference path (plant truth)
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_sample(const RunSample& s) = 0;
  /// Firmware mode: a logged instant of the plant whose control cycle did not run (its period ended without
  /// complete feedback, or a stop had begun): only the plant's half of s (t_s, truth, ..., path_distance_m) is
  /// set. skid-plant logs every plant sample; so does the in-process run, through this.
  virtual void on_plant_only(const RunSample& /*s*/) {}
};

struct RunResult {
  bool completed = false;       ///< false: stopped by divergence
  double t_end_s = 0;
  std::string failure;          ///< when and why, if not completed
  double rms[3] = {0, 0, 0};    ///< RMS of p_tilde_x, p_tilde_y, p_tilde_theta over the window
  double rms_window_covered_s = 0;
  double peak_abs_F1_n = 0;      ///< largest |F1| the robot was given (firmware mode: as allocated) [N]
  double peak_abs_F2_nm = 0;     ///< largest |F2| likewise [N m]
  double peak_demand_F1_n = 0;   ///< largest |F1| the controller asked for (paper mode: the same) [N]
  double peak_demand_F2_nm = 0;  ///< largest |F2| it asked for [N m]
  std::uint64_t status_counts[control::kControlStatusCount] = {};  ///< by control::ControlStatus
  // Firmware mode (docs/envelope.md); in paper mode s_end = t_end and the rest zero.
  double s_end_s = 0;                ///< reference time reached at the end of the run [s]
  double lag_end_s = 0;              ///< time lag t - s at the end [s]
  double max_lag_s = 0;              ///< largest t - s during the run [s]
  double saturated_s = 0;            ///< time during which the allocation limited u [s]
  double path_rms_m = 0;             ///< RMS distance from z to the reference path over metrics.path_window_s
  double max_path_distance_m = 0;    ///< largest such distance in that window
  double max_abs_omega_radps = 0;    ///< largest |omega| after t = 0
  double max_wheel_speed_radps = 0;  ///< largest |wheel speed| after t = 0
  double peak_torque_nm = 0;         ///< largest |torque| a motor delivered
};

/// Runs with the given controller (already constructed from the scenario's gains).
RunResult run_scenario(const Scenario& sc, Mode mode, control::TrackingController<double>& controller,
                       RunObserver* observer);

}  // namespace skid::sim
