# A figure-eight (Lissajous X = 5 sin(w t), Y = 2.5 sin(2 w t), w = 2 pi / 20 s) through a spline's waypoints,
# three times round, paper mode on constant friction. The heading is the path's tangent, so phi = alpha1 omega_d^2 +
# alpha2 v_xd^2 of (43) is persistently exciting for alpha2 > 0; with alpha2 = 0 it vanishes where the eight's
# curvature changes sign. The path for the gain checks of `skid-sim check` (docs/tuning.md).
name: paper-figure-eight
description: "Figure-eight, 3 loops of 20 s, constant friction (gain checks)"
duration_s: 60
terrain: {type: constant, mu: 0.9, fr: 0.1}
initial_state: {X_m: -0.12727922, Y_m: -0.12727922, theta_rad: 0.78539816, vx_mps: 2.22144147, vy_mps: 0, omega_radps: 0}
trajectory: {type: spline, start_velocity_mps: [1.57079633, 1.57079633], end_velocity_mps: [1.57079633, 1.57079633],
             waypoints: [
               [0, 0.0000, 0.0000], [1, 1.5451, 1.4695], [2, 2.9389, 2.3776], [3, 4.0451, 2.3776], [4, 4.7553, 1.4695],
               [5, 5.0000, 0.0000], [6, 4.7553, -1.4695], [7, 4.0451, -2.3776], [8, 2.9389, -2.3776], [9, 1.5451, -1.4695],
               [10, 0.0000, -0.0000], [11, -1.5451, 1.4695], [12, -2.9389, 2.3776], [13, -4.0451, 2.3776], [14, -4.7553, 1.4695],
               [15, -5.0000, 0.0000], [16, -4.7553, -1.4695], [17, -4.0451, -2.3776], [18, -2.9389, -2.3776], [19, -1.5451, -1.4695],
               [20, -0.0000, -0.0000], [21, 1.5451, 1.4695], [22, 2.9389, 2.3776], [23, 4.0451, 2.3776], [24, 4.7553, 1.4695],
               [25, 5.0000, 0.0000], [26, 4.7553, -1.4695], [27, 4.0451, -2.3776], [28, 2.9389, -2.3776], [29, 1.5451, -1.4695],
               [30, 0.0000, -0.0000], [31, -1.5451, 1.4695], [32, -2.9389, 2.3776], [33, -4.0451, 2.3776], [34, -4.7553, 1.4695],
               [35, -5.0000, 0.0000], [36, -4.7553, -1.4695], [37, -4.0451, -2.3776], [38, -2.9389, -2.3776], [39, -1.5451, -1.4695],
               [40, -0.0000, -0.0000], [41, 1.5451, 1.4695], [42, 2.9389, 2.3776], [43, 4.0451, 2.3776], [44, 4.7553, 1.4695],
               [45, 5.0000, 0.0000], [46, 4.7553, -1.4695], [47, 4.0451, -2.3776], [48, 2.9389, -2.3776], [49, 1.5451, -1.4695],
               [50, 0.0000, -0.0000], [51, -1.5451, 1.4695], [52, -2.9389, 2.3776], [53, -4.0451, 2.3776], [54, -4.7553, 1.4695],
               [55, -5.0000, 0.0000], [56, -4.7553, -1.4695], [57, -4.0451, -2.3776], [58, -2.9389, -2.3776], [59, -1.5451, -1.4695],
               [60, -0.0000, -0.0000]]}
estimates: {mu: 0.9, fr: 0.1, beta: 100}
controllers:
  iol: {Kp: [40, 40, 40], K0: [40, 40], alpha1: 2, alpha2: 0, k11: 100, k12: -10, k22: 100, kinematics: paper}
  dfl: {Kp: [27, 27], Kv: [27, 27], Ka: [9, 9]}
  backstepping: {k1: 3, k2: 15.8, k3: 7.95, k4: 1, k5: 0.0005, k6: 5, k7: 4.05}
timing: {substep_s: 1.0e-4, rate_hz: 500, actuation_delay_periods: 0}
metrics: {rms_window_s: [0, 60]}
divergence: {max_speed_mps: 100, max_yaw_rate_radps: 100, max_position_error_m: 100}
output: {log_period_s: 0.01}
