# The slowed polynomial path of atrv2-poly (Y(X) of the paper's curve, X = t) over the friction bump of section 4.2
# (mu between 0.35 and 1.45), over 50 s: the paper's path slowed three times (its 17 s run reaches X = 51 m).
# Near X = 35 the bump's mu reaches 1.45 and for about 12 s (t = 30.5 - 42.9 s, skid-sim check) turning at the
# reference's yaw rate needs more skid moment than the drives give, even with no thrust at all; after it the
# reference is feasible again, so a robot that fell behind can catch up.
# On this ground the robot keeps its thrust first (allocation.priority: thrust): with the yaw moment first the
# drives' whole moment goes into a turn the wheels' lateral grip does not let happen and the robot stops
# (docs/envelope.md, section 7). The gains are tuned for this ground in firmware mode with that allocation
# (skid-sim tune, commands in docs/envelope.md); atrv2-poly has the robot gains these started from.
name: atrv2-poly-bump
description: "ATRV-2: the slowed polynomial path over the paper's friction bump (a stretch the drives cannot follow in time)"
duration_s: 50
terrain: {type: bump, mu: 0.9, fr: 0.1, amplitude_per_m: 0.1, center_x_m: 25, width_per_m2: 0.005}
initial_state: {X_m: 0, Y_m: 0, theta_rad: 0.1, vx_mps: 0.5, vy_mps: 0, omega_radps: 0}
trajectory: {type: polynomial, x_coeffs: [0, 1], y_coeffs: [0, 0.1, 0.033333333, -0.00066666667]}
estimates: {mu: 0.9, fr: 0.1, beta: 100}
controllers:
  iol: {Kp: [6.779, 0.1069, 189.9], K0: [7.895, 450], alpha1: 3.064, alpha2: 0.1364, k11: 100, k12: 17.08, k22: 100,
        kinematics: paper, correction_limit_mps: 3, correction_limit_radps: 0.2271}
  dfl: {Kp: [73.87, 77.54], Kv: [518.5, 18.73], Ka: [18.89, 19.88]}
  backstepping: {k1: 0.4102, k2: 30.53, k3: 38.21, k4: 34.51, k5: 0.0005, k6: 0.3928, k7: 4.05}
allocation: {priority: thrust}
timing: {substep_s: 1.0e-4, rate_hz: 500, actuation_delay_periods: 0}
metrics: {rms_window_s: [0, 50], path_window_s: [3, 50]}
divergence: {max_speed_mps: 100, max_yaw_rate_radps: 100, max_position_error_m: 100}
output: {log_period_s: 0.01}
