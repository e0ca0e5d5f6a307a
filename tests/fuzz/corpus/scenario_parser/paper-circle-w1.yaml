# Section 4.1 of the paper: circle of radius 10 m at W_r = 1 rad/s with theta_r = W_r t exactly as
# written (90 degrees off the path's tangent), constant friction known to the controllers.
name: paper-circle-w1
description: "Paper 4.1, circular path, W_r = 1 rad/s (Table 1)"
duration_s: 20
terrain: {type: constant, mu: 0.9, fr: 0.1}
initial_state: {X_m: 10, Y_m: 10, theta_rad: 0, vx_mps: 0, vy_mps: 0, omega_radps: 0}
trajectory: {type: circle, center_m: [0, 0], radius_m: 10, rate_radps: 1, heading: as_written}
estimates: {mu: 0.9, fr: 0.1, beta: 100}
controllers:
  # Section 4.1; the paper's typos read as: K0 is 2x2, k21 = -k12, k22 = k11.
  iol: {Kp: [1, 1, 1], K0: [2, 2], alpha1: 1, alpha2: 0.01, k11: 100, k12: 1, k22: 100, kinematics: paper}
  # The paper runs only its own controller on the circle; the baselines use their Table 2 gains.
  dfl: {Kp: [300, 195], Kv: [100, 65], Ka: [20, 13]}
  backstepping: {k1: 3, k2: 15.8, k3: 7.95, k4: 1, k5: 0.0005, k6: 5, k7: 4.05}
timing: {substep_s: 1.0e-4, rate_hz: 500, actuation_delay_periods: 0}
metrics: {rms_window_s: [0, 20]}
divergence: {max_speed_mps: 100, max_yaw_rate_radps: 100, max_position_error_m: 100}
output: {log_period_s: 0.01}
