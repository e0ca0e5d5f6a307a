// `skid-sim check`: whether a scenario's reference lies within the vehicle's envelope (docs/envelope.md).
//
// The reference is evaluated in time (s = t) with zero tracking error on the nominal model (4)-(7): the robot's
// heading is theta_r, its yaw rate theta_r_dot, its point z moves as z_r, and the friction is the terrain's under
// the robot (mu, f_r at G). At each sample the check computes
//   - the speed of z against the motors' top speed at the rim, and each side's wheel speed (vx -+ tau omega) / r
//     against the motors' top speed (this is where the yaw rate counts);
//   - the sideways velocity of z in the body frame (a heading that is not the direction of travel asks the
//     robot to slide sideways, which the wheels cannot drive);
//   - the normal acceleration of z's path against mu g;
//   - the F1, F2 of (4) that the motion needs and the four wheel torques of (9), against the allocation's box at
//     those wheel speeds (control/wheel_allocation.hpp with the scenario's motor envelope);
//   - the resistive moment M_r of (7) that the turn has to overcome (the skid-turn moment) against the largest F2
//     the box gives in that direction.
// Stretches where a check fails are reported with the reason and the worst value; the report ends with one line,
// `verdict: feasible` or `verdict: infeasible from t = ... s: <reason>`.
//
// The evaluation is a library function so that tests and `skid-sim run` (a warning before a firmware-mode run)
// use it, and further checks of the same reference (gain conditions, sampled-loop eigenvalues) can be added
// beside it: they evaluate the same ReferencePoint samples.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scenario/scenario.hpp"
#include "trajectory/any_trajectory.hpp"

namespace skid::sim {

/// Why a sample leaves the envelope (bits of ReferencePoint::reasons).
enum class EnvelopeReason : std::uint8_t {
  kSpeed = 0,        ///< the speed of z above the motors' top speed at the rim
  kWheelSpeed,       ///< a side's wheel speed above the motors' top speed (speed plus tau |yaw rate|)
  kSideways,         ///< the reference asks the robot to move sideways (heading off the direction of travel)
  kLateralAccel,     ///< the normal acceleration of the path above mu g
  kSkidMoment,       ///< the skid-turn moment M_r above the largest F2 the drives give
  kYawMoment,        ///< F2 (inertia and skid-turn moment) above what the drives give
  kThrust,           ///< F1 above what the drives give at the wheel speeds
  kCount
};

const char* to_string(EnvelopeReason r);

/// The reference at one instant, as the nominal model at zero tracking error needs it.
struct ReferencePoint {
  double t_s = 0;
  double mu = 0, fr = 0;           ///< terrain under the robot
  double speed_mps = 0;            ///< |z_r_dot|
  double yaw_rate_radps = 0;       ///< theta_r_dot
  double sideways_mps = 0;         ///< velocity of z across the heading
  double lateral_accel_mps2 = 0;   ///< normal acceleration of z's path
  double vx_mps = 0, vy_mps = 0;   ///< body velocity of G
  double wheel_speed_radps[2] = {0, 0};  ///< left, right
  double F1_n = 0, F2_nm = 0;      ///< what (4) needs
  double skid_moment_nm = 0;       ///< M_r of (7) at this motion
  double torque_nm[4] = {0, 0, 0, 0};      ///< (9): the wheel torques of (F1, F2)
  double F1_range_n[2] = {0, 0};   ///< the box's F1 range at F2 = 0
  double F2_range_nm[2] = {0, 0};  ///< the box's F2 range at F1 = 0
  std::uint32_t reasons = 0;       ///< bits 1 << EnvelopeReason
  bool feasible() const { return reasons == 0; }
};

/// A stretch of consecutive samples that leave the envelope for the same reason.
struct EnvelopeStretch {
  double t0_s = 0, t1_s = 0;
  EnvelopeReason reason = EnvelopeReason::kSpeed;
  double worst = 0;  ///< the worst value of the quantity in the stretch
  double limit = 0;  ///< its limit there
  double worst_t_s = 0;
};

struct FeasibilityReport {
  std::string scenario;
  double step_s = 0.01;
  double duration_s = 0;
  std::vector<ReferencePoint> points;
  std::vector<EnvelopeStretch> stretches;  ///< in order of their start (then of the reason)
  bool yaw_priority = true;  ///< the scenario's allocation keeps the yaw moment first (allocation.priority: yaw)
  bool feasible() const { return stretches.empty(); }
  /// Advice for the stretches, or "": where the skid-turn moment alone is beyond the drives and the allocation
  /// keeps the yaw moment first, the robot stops there (docs/envelope.md, section 7).
  std::string advice() const;
  /// The last line: "verdict: feasible" or "verdict: infeasible from t = ... s: <reason>".
  std::string verdict() const;
  /// The table of stretches, the peaks and (with_verdict) the verdict, as `skid-sim check` prints it.
  std::string text(bool with_verdict = true) const;
};

struct CheckOptions {
  double step_s = 0.01;  ///< sampling of the reference [s]
  /// The sideways velocity tolerated before the reference counts as asking for sideways motion [m/s]
  /// (the lateral slip of an ordinary skid turn, |vy + d0 omega| = 0 at zero error, is far below).
  double sideways_tolerance_mps = 0.05;
};

/// The reference of a scenario at zero tracking error at time t (the model and terrain of the scenario; traj is
/// the scenario's trajectory, built once by the caller).
ReferencePoint evaluate_reference(const Scenario& sc, const trajectory::AnyTrajectory<double>& traj, double t_s);

/// The check over [0, duration_s].
FeasibilityReport check_reference(const Scenario& sc, const CheckOptions& options = {});

/// One line describing a stretch's reason with its numbers ("skid-turn moment 905 N m above the 630 N m the
/// drives give (mu = 1.80)").
std::string describe(const EnvelopeStretch& s, const FeasibilityReport& r);

}  // namespace skid::sim
