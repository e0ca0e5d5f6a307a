# Section 4.2 of the paper: polynomial path over terrain whose friction varies smoothly with X (a bump
# around X = 25 m), rough constant estimates in the controllers. Gains of Table 2.
name: paper-poly
description: "Paper 4.2, polynomial path, smooth friction bump (Tables 2 and 3)"
duration_s: 17
terrain: {type: bump, mu: 0.9, fr: 0.1, amplitude_per_m: 0.1, center_x_m: 25, width_per_m2: 0.005}
initial_state: {X_m: 0, Y_m: 0, theta_rad: 0.17, vx_mps: 0.5, vy_mps: 0.5, omega_radps: -2.2}
trajectory: {type: polynomial, x_coeffs: [0, 3], y_coeffs: [0, 0.3, 0.3, -0.018]}
estimates: {mu: 0.9, fr: 0.1, beta: 100}
controllers:
  # Table 2; k21 = -k12 by (42) and k22 = k11 as in section 4.1 (Table 2 does not list k22).
  iol: {Kp: [40, 40, 40], K0: [40, 40], alpha1: 2, alpha2: 0, k11: 100, k12: -10, k22: 100, kinematics: paper}
  dfl: {Kp: [300, 195], Kv: [100, 65], Ka: [20, 13]}
  backstepping: {k1: 3, k2: 15.8, k3: 7.95, k4: 1, k5: 0.0005, k6: 5, k7: 4.05}
timing: {substep_s: 1.0e-4, rate_hz: 500, actuation_delay_periods: 0}
metrics: {rms_window_s: [0, 17]}
divergence: {max_speed_mps: 100, max_yaw_rate_radps: 100, max_position_error_m: 100}
output: {log_period_s: 0.01}
