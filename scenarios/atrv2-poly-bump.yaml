# The slowed polynomial path of atrv2-poly (Y(X) of the paper's curve, X = t) over the friction bump of section 4.2
# (mu between 0.35 and 1.45), over 50 s: the paper's path slowed three times (its 17 s run reaches X = 51 m).
# Near X = 35 the bump's mu reaches 1.45 and for about 12 s (t = 30.5 - 42.9 s, skid-sim check) turning at the
# reference's yaw rate needs more skid moment than the drives give; after it the reference is feasible again, so
# a robot that fell behind can catch up. Gains chosen for the robot (docs/envelope.md).
name: atrv2-poly-bump
description: "ATRV-2: the slowed polynomial path over the paper's friction bump (a stretch the drives cannot follow in time)"
duration_s: 50
terrain: {type: bump, mu: 0.9, fr: 0.1, amplitude_per_m: 0.1, center_x_m: 25, width_per_m2: 0.005}
initial_state: {X_m: 0, Y_m: 0, theta_rad: 0.1, vx_mps: 0.5, vy_mps: 0, omega_radps: 0}
trajectory: {type: polynomial, x_coeffs: [0, 1], y_coeffs: [0, 0.1, 0.033333333, -0.00066666667]}
estimates: {mu: 0.9, fr: 0.1, beta: 100}
controllers:
  iol: {Kp: [4, 4, 4], K0: [15, 15], alpha1: 2, alpha2: 0, k11: 100, k12: -10, k22: 100, kinematics: paper}
  dfl: {Kp: [27, 27], Kv: [27, 27], Ka: [9, 9]}
  backstepping: {k1: 3, k2: 15.8, k3: 7.95, k4: 1, k5: 0.0005, k6: 5, k7: 4.05}
timing: {substep_s: 1.0e-4, rate_hz: 500, actuation_delay_periods: 0}
metrics: {rms_window_s: [0, 50], path_window_s: [3, 50]}
divergence: {max_speed_mps: 100, max_yaw_rate_radps: 100, max_position_error_m: 100}
output: {log_period_s: 0.01}
