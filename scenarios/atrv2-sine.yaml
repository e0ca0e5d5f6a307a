# The paper's sine path (section 4.3) with its amplitude lowered from 3 m to 1.5 m so that the turns stay within
# the envelope at 0.5 m/s, over a friction step to wet ground (mu 0.9 -> 0.6 at X = 10 m; on the paper's mu = 1.8
# no skid turn is within 100 N m drives: the resistive moment (7) alone is about 900 N m).
name: atrv2-sine
description: "ATRV-2: the paper's sine path at half the amplitude over a friction step (within the envelope)"
duration_s: 40
terrain: {type: step, mu: 0.9, fr: 0.1, step_x_m: 10, mu_after: 0.6, fr_after: 0.15}
initial_state: {X_m: 0, Y_m: 0, theta_rad: 0.98279, vx_mps: 0.9014, vy_mps: 0, omega_radps: 0}
trajectory: {type: sine, x0_m: 0, y0_m: 0, vx_mps: 0.5, amplitude_m: 1.5, w_radps: 0.5, phase_rad: 0}
estimates: {mu: 0.9, fr: 0.1, beta: 100}
controllers:
  iol: {Kp: [4, 4, 4], K0: [15, 15], alpha1: 2, alpha2: 0, k11: 100, k12: -10, k22: 100, kinematics: paper}
  dfl: {Kp: [27, 27], Kv: [27, 27], Ka: [9, 9]}
  backstepping: {k1: 3, k2: 15.8, k3: 7.95, k4: 1, k5: 0.0005, k6: 5, k7: 4.05}
timing: {substep_s: 1.0e-4, rate_hz: 500, actuation_delay_periods: 0}
metrics: {rms_window_s: [0, 40], path_window_s: [3, 40]}
divergence: {max_speed_mps: 100, max_yaw_rate_radps: 100, max_position_error_m: 100}
output: {log_period_s: 0.01}
