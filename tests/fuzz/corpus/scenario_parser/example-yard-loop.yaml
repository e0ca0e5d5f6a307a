# A user path: clamped cubic spline through waypoints over a friction grid (docs/scenario-format.md).
name: yard-loop
duration_s: 30
terrain: {type: grid, x0_m: 0, y0_m: -5, dx_m: 5, dy_m: 5, nx: 3, ny: 3,
          mu_values: [0.9, 0.9, 0.6, 0.9, 0.7, 0.5, 0.9, 0.9, 0.9], fr_values: [0.1, 0.1, 0.15, 0.1, 0.12, 0.2, 0.1, 0.1, 0.1]}
initial_state: {vx_mps: 0.5}
trajectory: {type: spline, waypoints: [[0, 0.18, 0], [10, 5, 2], [20, 10, -2], [30, 5, -4]], start_velocity_mps: [0.5, 0]}
controllers:
  iol: {Kp: [40, 40, 40], K0: [40, 40], alpha1: 2, alpha2: 0, k11: 100, k12: -10, k22: 100}
