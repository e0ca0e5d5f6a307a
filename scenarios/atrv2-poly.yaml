# The paper's polynomial path (section 4.2) slowed to 1 m/s along X so that the ATRV-2's drives (default motor
# envelope, 100 N m per wheel) can follow it, on constant friction. Y(X) is the paper's curve:
# X = 3 t, Y = 0.3 t + 0.3 t^2 - 0.018 t^3 written in X and driven at X = t.
# Gains chosen for the robot (docs/envelope.md): outer loop and error dynamics at about 1-3 rad/s.
name: atrv2-poly
description: "ATRV-2: the paper's polynomial path at 1 m/s on constant friction (within the envelope)"
duration_s: 40
terrain: {type: constant, mu: 0.9, fr: 0.1}
initial_state: {X_m: 0, Y_m: 0, theta_rad: 0.1, vx_mps: 0.5, vy_mps: 0, omega_radps: 0}
trajectory: {type: polynomial, x_coeffs: [0, 1], y_coeffs: [0, 0.1, 0.033333333, -0.00066666667]}
estimates: {mu: 0.9, fr: 0.1, beta: 100}
controllers:
  iol: {Kp: [4, 4, 4], K0: [15, 15], alpha1: 2, alpha2: 0, k11: 100, k12: -10, k22: 100, kinematics: paper}
  dfl: {Kp: [27, 27], Kv: [27, 27], Ka: [9, 9]}
  backstepping: {k1: 3, k2: 15.8, k3: 7.95, k4: 1, k5: 0.0005, k6: 5, k7: 4.05}
timing: {substep_s: 1.0e-4, rate_hz: 500, actuation_delay_periods: 0}
metrics: {rms_window_s: [0, 40], path_window_s: [3, 40]}
divergence: {max_speed_mps: 100, max_yaw_rate_radps: 100, max_position_error_m: 100}
output: {log_period_s: 0.01}
