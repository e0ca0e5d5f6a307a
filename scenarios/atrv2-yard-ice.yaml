# A waypoint path (clamped cubic spline) on low friction (mu = 0.3, fr = 0.05): wet grass or packed snow.
name: atrv2-yard-ice
description: "ATRV-2: a waypoint (spline) path on low friction, mu = 0.3"
duration_s: 30
terrain: {type: constant, mu: 0.3, fr: 0.05}
initial_state: {vx_mps: 0.5}
trajectory: {type: spline, waypoints: [[0, 0.18, 0], [10, 5, 2], [20, 10, -2], [30, 5, -4]], start_velocity_mps: [0.5, 0]}
estimates: {mu: 0.3, fr: 0.05, beta: 100}
controllers:
  iol: {Kp: [4, 4, 4], K0: [15, 15], alpha1: 2, alpha2: 0, k11: 100, k12: -10, k22: 100, kinematics: paper}
  dfl: {Kp: [27, 27], Kv: [27, 27], Ka: [9, 9]}
  backstepping: {k1: 3, k2: 15.8, k3: 7.95, k4: 1, k5: 0.0005, k6: 5, k7: 4.05}
timing: {substep_s: 1.0e-4, rate_hz: 500, actuation_delay_periods: 0}
metrics: {rms_window_s: [0, 30], path_window_s: [3, 30]}
divergence: {max_speed_mps: 100, max_yaw_rate_radps: 100, max_position_error_m: 100}
output: {log_period_s: 0.01}
