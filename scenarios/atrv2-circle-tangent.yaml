# The paper's circle at W_r = 1 rad/s (radius 10 m, 10 m/s at the reference) with the heading along the path
# (theta_r = W_r t + pi/2): far beyond the drives' 3 m/s top speed, so the governor slows the reference time.
name: atrv2-circle-tangent
description: "ATRV-2: the paper's circle at W = 1 with the heading tangent (too fast: the reference time is slowed)"
duration_s: 20
terrain: {type: constant, mu: 0.9, fr: 0.1}
initial_state: {X_m: 10, Y_m: 0, theta_rad: 1.5707963, vx_mps: 0, vy_mps: 0, omega_radps: 0}
trajectory: {type: circle, center_m: [0, 0], radius_m: 10, rate_radps: 1, heading: tangent}
estimates: {mu: 0.9, fr: 0.1, beta: 100}
controllers:
  # Section 4.1's gains; the outer-loop limits at 0.8 (m/s, rad/s) below their default 1: with 1 the circle is
  # followed 0.55 m outside (path RMS), with 0.8 0.13 m.
  iol: {Kp: [1, 1, 1], K0: [2, 2], alpha1: 1, alpha2: 0.01, k11: 100, k12: 1, k22: 100, kinematics: paper,
        correction_limit_mps: 0.8, correction_limit_radps: 0.8}
  dfl: {Kp: [27, 27], Kv: [27, 27], Ka: [9, 9]}
  backstepping: {k1: 3, k2: 15.8, k3: 7.95, k4: 1, k5: 0.0005, k6: 5, k7: 4.05}
timing: {substep_s: 1.0e-4, rate_hz: 500, actuation_delay_periods: 0}
metrics: {rms_window_s: [0, 20], path_window_s: [5, 20]}
divergence: {max_speed_mps: 100, max_yaw_rate_radps: 100, max_position_error_m: 100}
output: {log_period_s: 0.01}
