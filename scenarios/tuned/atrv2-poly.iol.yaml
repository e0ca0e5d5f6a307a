# command: skid-sim tune scenarios/atrv2-poly.yaml --controller iol --mode firmware --evals 150 --seed 1 --quiet --start scenarios/gains/iol-paper-40.yaml --out scenarios/tuned/atrv2-poly.iol.yaml
# cost: mean over the scenarios; hand-set 0.0783874, tuned 0.023138 (150 evaluations, 95 in the global stage)
# start: scenarios/gains/iol-paper-40.yaml, cost 0.0287741
# atrv2-poly: RMS |p~_xy| hand-set 0.0716915 m, tuned 0.015498 m (0.216176 x); cost 0.0783874 -> 0.023138
# controllers.iol.Kp[0][0]: 4 -> 6.47602 in [0.4, 400] (log); start 40
# controllers.iol.Kp[1][1]: 4 -> 6.51314 in [0.4, 400] (log); start 40
# controllers.iol.Kp[2][2]: 4 -> 59.2666 in [0.4, 400] (log); start 40
# controllers.iol.K0[0][0]: 15 -> 16.7849 in [1.5, 400] (log); start 40
# controllers.iol.K0[1][1]: 15 -> 24.3958 in [1.5, 400] (log); start 40
# controllers.iol.k12: -10 -> -72.9366 in [-100, 100]; start -10
# controllers.iol.alpha1: 2 -> 0.281898 in [0.2, 20] (log); start 2
controllers:
  iol:
    Kp: [6.476017848435249, 6.5131354772654575, 59.2666290811833]
    K0: [16.784932597388178, 24.395805563950248]
    k11: 100
    k12: -72.93657232614433
    k22: 100
    alpha1: 0.2818977612163235
    alpha2: 0
    det_min: 1.0e-09
    kinematics: paper
    correction_limit_mps: 1
    correction_limit_radps: 1
    gamma_fr: 0
    gamma_mu: 0
    fr_min: 0.005
    fr_max: 1
    mu_min: 0.05
    mu_max: 3
