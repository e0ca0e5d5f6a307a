#include "check/reference_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "check/sample_runs.hpp"
#include "control/wheel_allocation.hpp"
#include "model/friction.hpp"
#include "model/input_map.hpp"
#include "trajectory/any_trajectory.hpp"

namespace skid::sim {
namespace {

constexpr int kReasons = static_cast<int>(EnvelopeReason::kCount);

std::uint32_t bit(EnvelopeReason r) { return 1u << static_cast<unsigned>(r); }

/// The drives' box at the wheel speeds: the envelope within 0x6072 (as the firmware's allocation sees it).
control::WheelBounds<double> box_at(const Scenario& sc, double left_radps, double right_radps) {
  const model::MotorEnvelope<double>& m = sc.robot.motor;
  const double cap_nm = static_cast<double>(m.max_torque_permille()) * 1e-3 * m.rated_torque_nm;
  const double speed[4] = {left_radps, right_radps, right_radps, left_radps};
  const double cap[4] = {cap_nm, cap_nm, cap_nm, cap_nm};
  return control::wheel_bounds(m, speed, cap);
}

struct Quantity {
  double value, limit;
};

/// The quantity a reason compares and its limit at one point.
Quantity quantity(const Scenario& sc, const ReferencePoint& p, EnvelopeReason r) {
  const double top = sc.robot.motor.top_speed_radps();
  switch (r) {
    case EnvelopeReason::kSpeed:
      return {p.speed_mps, top * sc.robot.vehicle.wheel_radius_m};
    case EnvelopeReason::kWheelSpeed:
      return {std::max(std::fabs(p.wheel_speed_radps[0]), std::fabs(p.wheel_speed_radps[1])), top};
    case EnvelopeReason::kSideways:
      return {std::fabs(p.sideways_mps), CheckOptions{}.sideways_tolerance_mps};
    case EnvelopeReason::kLateralAccel:
      return {std::fabs(p.lateral_accel_mps2), p.mu * sc.robot.vehicle.gravity_mps2};
    case EnvelopeReason::kSkidMoment:
      return {std::fabs(p.skid_moment_nm), p.skid_moment_nm >= 0 ? p.F2_range_nm[1] : -p.F2_range_nm[0]};
    case EnvelopeReason::kYawMoment:
      return {std::fabs(p.F2_nm), p.F2_nm >= 0 ? p.F2_range_nm[1] : -p.F2_range_nm[0]};
    case EnvelopeReason::kThrust:
      return {std::fabs(p.F1_n), p.F1_n >= 0 ? p.F1_range_n[1] : -p.F1_range_n[0]};
    case EnvelopeReason::kCount:
      break;
  }
  return {0, 0};
}

}  // namespace

const char* to_string(EnvelopeReason r) {
  switch (r) {
    case EnvelopeReason::kSpeed: return "speed";
    case EnvelopeReason::kWheelSpeed: return "wheel speed";
    case EnvelopeReason::kSideways: return "sideways motion";
    case EnvelopeReason::kLateralAccel: return "lateral acceleration";
    case EnvelopeReason::kSkidMoment: return "skid-turn moment";
    case EnvelopeReason::kYawMoment: return "yaw moment F2";
    case EnvelopeReason::kThrust: return "thrust F1";
    case EnvelopeReason::kCount: break;
  }
  return "?";
}

ReferencePoint evaluate_reference(const Scenario& sc, const trajectory::AnyTrajectory<double>& traj, double t_s) {
  const model::VehicleParams<double>& vp = sc.robot.vehicle;
  const trajectory::ReferenceSample<double> ref = traj.sample(t_s);
  ReferencePoint p;
  p.t_s = t_s;
  const double th = ref.p[2], w = ref.dp[2], w_dot = ref.ddp[2];
  const double c = std::cos(th), s = std::sin(th);
  // Body-frame velocity of z and the derivative of its first component: (u, v) = R^T z_dot,
  // d/dt (u, v) = R^T z_ddot + omega (v, -u).
  const double u = c * ref.dp[0] + s * ref.dp[1], v = -s * ref.dp[0] + c * ref.dp[1];
  const double u_dot = c * ref.ddp[0] + s * ref.ddp[1] + w * v;
  p.speed_mps = std::hypot(ref.dp[0], ref.dp[1]);
  p.yaw_rate_radps = w;
  p.sideways_mps = v;
  p.lateral_accel_mps2 =
      p.speed_mps > 1e-9 ? (ref.dp[0] * ref.ddp[1] - ref.dp[1] * ref.ddp[0]) / p.speed_mps : 0.0;
  // G: z = G + d0 (cos, sin); its body velocity (vx, vy) = (u, v - d0 omega).
  p.vx_mps = u;
  p.vy_mps = v - vp.d0_m * w;
  const double vx_dot = u_dot;
  const double X = ref.p[0] - vp.d0_m * c, Y = ref.p[1] - vp.d0_m * s;
  const FrictionAt f = sc.terrain.at(X, Y);
  p.mu = f.mu;
  p.fr = f.fr;
  const model::DissipativeForces<double> d =
      model::dissipative_forces(vp, model::FrictionCoefficients<double>{f.mu, f.fr, sc.plant.beta}, p.vx_mps,
                                p.vy_mps, w);
  // (4): F1 = m (vx_dot - vy omega) + R_x, F2 = J omega_dot + M_r.
  p.F1_n = vp.mass_kg * (vx_dot - p.vy_mps * w) + d.Rx_n;
  p.F2_nm = vp.inertia_kgm2 * w_dot + d.Mr_nm;
  p.skid_moment_nm = d.Mr_nm;
  const model::WheelSlip<double> slip = model::wheel_slip(vp, p.vx_mps, p.vy_mps, w);
  p.wheel_speed_radps[0] = slip.vx1 / vp.wheel_radius_m;
  p.wheel_speed_radps[1] = slip.vx2 / vp.wheel_radius_m;
  const model::WheelTorques<double> tq =
      model::side_forces_to_wheel_torques(vp, model::inputs_to_side_forces(vp, p.F1_n, p.F2_nm));  // (9)
  for (int k = 0; k < 4; ++k) p.torque_nm[k] = tq.nm[k];

  const control::WheelBounds<double> b = box_at(sc, p.wheel_speed_radps[0], p.wheel_speed_radps[1]);
  const control::SideForceBox<double> box = control::side_force_box(vp, b);
  p.F1_range_n[0] = 2 * (box.left_lo + box.right_lo);
  p.F1_range_n[1] = 2 * (box.left_hi + box.right_hi);
  p.F2_range_nm[0] = 2 * vp.tau_m * (box.right_lo - box.left_hi);
  p.F2_range_nm[1] = 2 * vp.tau_m * (box.right_hi - box.left_lo);
  const control::Allocation<double> a =
      control::allocate(vp, b, p.F1_n, p.F2_nm, control::AllocationConfig<double>{});

  const model::MotorEnvelope<double>& m = sc.robot.motor;
  const CheckOptions opt;
  if (m.enabled) {
    if (p.speed_mps > m.top_speed_radps() * vp.wheel_radius_m) p.reasons |= bit(EnvelopeReason::kSpeed);
    if (std::max(std::fabs(p.wheel_speed_radps[0]), std::fabs(p.wheel_speed_radps[1])) > m.top_speed_radps())
      p.reasons |= bit(EnvelopeReason::kWheelSpeed);
  }
  if (std::fabs(p.sideways_mps) > opt.sideways_tolerance_mps) p.reasons |= bit(EnvelopeReason::kSideways);
  if (std::fabs(p.lateral_accel_mps2) > f.mu * vp.gravity_mps2) p.reasons |= bit(EnvelopeReason::kLateralAccel);
  const Quantity skid = quantity(sc, p, EnvelopeReason::kSkidMoment);
  if (skid.value > skid.limit) p.reasons |= bit(EnvelopeReason::kSkidMoment);
  else if (a.limits.F2()) p.reasons |= bit(EnvelopeReason::kYawMoment);
  if (a.limits.F1()) p.reasons |= bit(EnvelopeReason::kThrust);
  return p;
}

FeasibilityReport check_reference(const Scenario& sc, const CheckOptions& options) {
  FeasibilityReport r;
  r.scenario = sc.robot.name;
  r.yaw_priority = sc.robot.allocation.priority == control::AllocationPriority::kYaw;
  r.step_s = options.step_s;
  r.duration_s = sc.robot.duration_s;
  const long long n = std::llround(sc.robot.duration_s / options.step_s);
  r.points.reserve(static_cast<std::size_t>(n + 1));
  const auto traj = std::make_unique<trajectory::AnyTrajectory<double>>();
  if (const config::ConfigError e = traj->init(sc.robot.trajectory); !e.ok())
    throw std::invalid_argument(std::string("check: the scenario's trajectory is invalid: ") + e.field);
  for (long long i = 0; i <= n; ++i)
    r.points.push_back(evaluate_reference(sc, *traj, static_cast<double>(i) * options.step_s));
  // Stretches per reason, merged in start order.
  for (int k = 0; k < kReasons; ++k) {
    const auto reason = static_cast<EnvelopeReason>(k);
    for (const auto& [first, last] :
         runs_where(r.points, [&](const ReferencePoint& p) { return (p.reasons & bit(reason)) != 0; })) {
      const ReferencePoint& p0 = r.points[first];
      const Quantity q0 = quantity(sc, p0, reason);
      EnvelopeStretch cur{p0.t_s, r.points[last].t_s, reason, q0.value, q0.limit, p0.t_s};
      for (std::size_t i = first; i <= last; ++i) {
        const Quantity q = quantity(sc, r.points[i], reason);
        if (q.value - q.limit > cur.worst - cur.limit) {
          cur.worst = q.value;
          cur.limit = q.limit;
          cur.worst_t_s = r.points[i].t_s;
        }
      }
      r.stretches.push_back(cur);
    }
  }
  std::stable_sort(r.stretches.begin(), r.stretches.end(),
                   [](const EnvelopeStretch& a, const EnvelopeStretch& b) { return a.t0_s < b.t0_s; });
  return r;
}

std::string describe(const EnvelopeStretch& s, const FeasibilityReport& r) {
  char buf[200];
  const ReferencePoint* at = nullptr;
  for (const ReferencePoint& p : r.points)
    if (p.t_s == s.worst_t_s) at = &p;
  const double mu = at != nullptr ? at->mu : 0.0;
  switch (s.reason) {
    case EnvelopeReason::kSpeed:
      std::snprintf(buf, sizeof buf, "speed %.2f m/s above the motors' top speed %.2f m/s", s.worst, s.limit);
      break;
    case EnvelopeReason::kWheelSpeed:
      std::snprintf(buf, sizeof buf, "wheel speed %.2f rad/s above the motors' top speed %.2f rad/s (yaw rate %.2f rad/s)",
                    s.worst, s.limit, at != nullptr ? at->yaw_rate_radps : 0.0);
      break;
    case EnvelopeReason::kSideways:
      std::snprintf(buf, sizeof buf,
                    "sideways motion: z moves %.2f m/s across the reference heading (a skid-steered robot cannot)",
                    s.worst);
      break;
    case EnvelopeReason::kLateralAccel:
      std::snprintf(buf, sizeof buf, "lateral acceleration %.2f m/s^2 above mu g = %.2f m/s^2", s.worst, s.limit);
      break;
    case EnvelopeReason::kSkidMoment:
      std::snprintf(buf, sizeof buf, "skid-turn moment %.0f N m above the %.0f N m the drives give (mu = %.2f)",
                    s.worst, s.limit, mu);
      break;
    case EnvelopeReason::kYawMoment:
      std::snprintf(buf, sizeof buf, "yaw moment |F2| %.0f N m above the %.0f N m the drives give", s.worst, s.limit);
      break;
    case EnvelopeReason::kThrust:
      // The allocation's F1 range shrinks with the yaw moment it gives first: the limit quoted is the range at
      // F2 = 0, which a thrust beside a large yaw moment can stay below and still not be available.
      std::snprintf(buf, sizeof buf,
                    "thrust |F1| %.0f N not available beside the yaw moment asked (the drives give %.0f N at F2 = 0 "
                    "at that speed)",
                    s.worst, s.limit);
      break;
    case EnvelopeReason::kCount:
      buf[0] = '\0';
      break;
  }
  return buf;
}

std::string FeasibilityReport::verdict() const {
  if (stretches.empty()) return "verdict: feasible";
  char buf[48];
  std::snprintf(buf, sizeof buf, "verdict: infeasible from t = %.2f s: ", stretches.front().t0_s);
  return buf + describe(stretches.front(), *this);
}

std::string FeasibilityReport::advice() const {
  if (!yaw_priority) return "";
  for (const EnvelopeStretch& st : stretches)
    if (st.reason == EnvelopeReason::kSkidMoment) {
      char buf[320];
      std::snprintf(buf, sizeof buf,
                    "advice: from t = %.2f s the drives' whole yaw moment cannot skid-turn the robot at the reference's "
                    "rate; with the yaw moment first (allocation.priority: yaw) F1 gets nothing there and the robot "
                    "stops. allocation.priority: thrust keeps the speed and turns less (docs/envelope.md).\n",
                    st.t0_s);
      return buf;
    }
  return "";
}

std::string FeasibilityReport::text(bool with_verdict) const {
  std::string s;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%s: the reference at zero tracking error on the nominal model, terrain under the robot, every %.3g s "
                "over [0, %.6g] s\n",
                scenario.c_str(), step_s, duration_s);
  s += buf;
  double peak[7] = {0, 0, 0, 0, 0, 0, 0};
  for (const ReferencePoint& p : points) {
    peak[0] = std::max(peak[0], p.speed_mps);
    peak[1] = std::max(peak[1], std::fabs(p.yaw_rate_radps));
    peak[2] = std::max(peak[2], std::fabs(p.lateral_accel_mps2));
    peak[3] = std::max(peak[3], std::fabs(p.F1_n));
    peak[4] = std::max(peak[4], std::fabs(p.F2_nm));
    peak[5] = std::max(peak[5], std::fabs(p.skid_moment_nm));
    for (double t : p.torque_nm) peak[6] = std::max(peak[6], std::fabs(t));
  }
  std::snprintf(buf, sizeof buf,
                "peaks: speed %.2f m/s, yaw rate %.2f rad/s, lateral acceleration %.2f m/s^2, |F1| %.0f N, |F2| %.0f "
                "N m, skid-turn moment %.0f N m, wheel torque %.1f N m\n",
                peak[0], peak[1], peak[2], peak[3], peak[4], peak[5], peak[6]);
  s += buf;
  if (!stretches.empty()) {
    s += "\n| from [s] | to [s] | leaves the envelope by | worst at [s] |\n|---|---|---|---|\n";
    for (const EnvelopeStretch& st : stretches) {
      std::snprintf(buf, sizeof buf, "| %.2f | %.2f | %s | %.2f |\n", st.t0_s, st.t1_s, describe(st, *this).c_str(),
                    st.worst_t_s);
      s += buf;
    }
    s += "\n";
    if (const std::string a = advice(); !a.empty()) s += a + "\n";
  }
  if (with_verdict) s += verdict() + "\n";
  return s;
}

}  // namespace skid::sim
