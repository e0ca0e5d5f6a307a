# Section 4.3 of the paper: sine path with a friction step at X = 10 m (mu 0.9 -> 1.8, f_r 0.1 -> 0.2),
# estimates of the low-friction side in the controllers. Gains of Table 4.
name: paper-sine
description: "Paper 4.3, sine path, friction step at X = 10 m (Tables 4 and 5)"
duration_s: 40
terrain: {type: step, mu: 0.9, fr: 0.1, step_x_m: 10, mu_after: 1.8, fr_after: 0.2}
initial_state: {X_m: 0, Y_m: 0, theta_rad: 0, vx_mps: 1, vy_mps: 0, omega_radps: 0}
trajectory: {type: sine, x0_m: 0, y0_m: 0, vx_mps: 0.5, amplitude_m: 3, w_radps: 0.5, phase_rad: 0}
estimates: {mu: 0.9, fr: 0.1, beta: 100}
controllers:
  # Table 4; k21 = -k12, k22 = k11.
  iol: {Kp: [100, 150, 50], K0: [250, 250], alpha1: 3.6, alpha2: 0, k11: 110, k12: 10, k22: 110, kinematics: paper}
  dfl: {Kp: [250, 250], Kv: [50, 50], Ka: [100, 100]}
  backstepping: {k1: 3, k2: 15.8, k3: 7.95, k4: 1, k5: 0.0005, k6: 5, k7: 4.05}
timing: {substep_s: 1.0e-4, rate_hz: 500, actuation_delay_periods: 0}
metrics: {rms_window_s: [0, 40]}
divergence: {max_speed_mps: 100, max_yaw_rate_radps: 100, max_position_error_m: 100}
output: {log_period_s: 0.01}
