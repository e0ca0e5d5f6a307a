# command: skid-sim tune scenarios/atrv2-yard-ice.yaml --controller iol --mode firmware --evals 100 --seed 1 --quiet --start scenarios/gains/iol-paper-40.yaml --out scenarios/tuned/atrv2-yard-ice.iol.yaml
# cost: mean over the scenarios; hand-set 0.12824, tuned 0.0478502 (100 evaluations, 60 in the global stage)
# start: scenarios/gains/iol-paper-40.yaml, cost 0.138994
# atrv2-yard-ice: RMS |p~_xy| hand-set 0.124582 m, tuned 0.0438341 m (0.35185 x); cost 0.12824 -> 0.0478502
# controllers.iol.Kp[0][0]: 4 -> 35.9086 in [0.4, 400] (log); start 40
# controllers.iol.Kp[1][1]: 4 -> 28.5485 in [0.4, 400] (log); start 40
# controllers.iol.Kp[2][2]: 4 -> 0.890797 in [0.4, 400] (log); start 40
# controllers.iol.K0[0][0]: 15 -> 272.569 in [1.5, 400] (log); start 40
# controllers.iol.K0[1][1]: 15 -> 18.5896 in [1.5, 400] (log); start 40
# controllers.iol.k12: -10 -> -3.06681 in [-100, 100]; start -10
# controllers.iol.alpha1: 2 -> 1.48158 in [0.2, 20] (log); start 2
# controllers.iol.k_lateral: 0 -> 2.61761 in [0, 10]; start 0
controllers:
  iol:
    Kp: [35.908559636985004, 28.54846842714395, 0.8907972334948335]
    K0: [272.5685363644031, 18.589608673926037]
    k11: 100
    k12: -3.066807942962541
    k22: 100
    alpha1: 1.481580457958547
    alpha2: 0
    det_min: 1.0e-09
    k_lateral: 2.6176071902069094
    kinematics: paper
    correction_limit_mps: 1
    correction_limit_radps: 1
    gamma_fr: 0
    gamma_mu: 0
    fr_min: 0.005
    fr_max: 1
    mu_min: 0.05
    mu_max: 3
