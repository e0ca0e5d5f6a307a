# Robot configuration of the scenario /work/wt/Z/scenarios/paper-poly.yaml, written by skid-sim robot-config.
# skid-fw runs on it; its keys: docs/robot-config.md.
name: paper-poly
duration_s: 17
vehicle:
  a_m: 0.37
  b_m: 0.55
  tau_m: 0.315
  wheel_radius_m: 0.2
  mass_kg: 116
  inertia_kgm2: 20
  d0_m: 0.18
  gravity_mps2: 9.81
estimates:
  mu: 0.9
  fr: 0.1
  beta: 100
motor:
  enabled: true
  rated_torque_nm: 30
  peak_torque_nm: 100
  stall_torque_nm: 200
  no_load_speed_radps: 15
controllers:
  active: iol
  iol:
    Kp: [40, 40, 40]
    K0: [40, 40]
    k11: 100
    k12: -10
    k22: 100
    alpha1: 2
    alpha2: 0
    det_min: 1.0e-09
    kinematics: paper
  dfl:
    Kp: [300, 195]
    Kv: [100, 65]
    Ka: [20, 13]
    vx_min_mps: 0.05
  backstepping:
    k1: 3
    k2: 15.8
    k3: 7.95
    k4: 1
    k5: 5.0e-04
    k6: 5
    k7: 4.05
    fr_min: 0.005
    fr_max: 1
    mu_min: 0.05
    mu_max: 3
trajectory:
  type: polynomial
  x_coeffs: [0, 3]
  y_coeffs: [0, 0.3, 0.3, -0.018]
  heading_horizon_s: 120
timing:
  rate_hz: 500
  actuation_delay_periods: 0
can:
  interface: vcan0
  bitrate_bps: 1000000
  drive_node_ids: [1, 2, 3, 4]
  localization_node_id: 16
  heartbeat_producer_ms: 100
supervisor:
  max_missing_cycles: 3
  feedback_deadline_periods: 0.5
  heartbeat_timeout_ms: 250
  boot_up_timeout_ms: 2000
  sdo_timeout_ms: 100
  enable_timeout_ms: 1000
output:
  log_period_s: 0.01
