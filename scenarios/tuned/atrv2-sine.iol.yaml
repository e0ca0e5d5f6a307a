# command: skid-sim tune scenarios/atrv2-sine.yaml --controller iol --mode firmware --evals 100 --seed 1 --quiet --start scenarios/gains/iol-paper-40.yaml --out scenarios/tuned/atrv2-sine.iol.yaml
# cost: mean over the scenarios; hand-set 0.0980066, tuned 0.0927531 (100 evaluations, 60 in the global stage)
# start: scenarios/gains/iol-paper-40.yaml, cost 0.125949
# atrv2-sine: RMS |p~_xy| hand-set 0.0865451 m, tuned 0.081844 m (0.945679 x); cost 0.0980066 -> 0.0927531
# controllers.iol.Kp[0][0]: 4 -> 4.01358 in [0.4, 400] (log); start 40
# controllers.iol.Kp[1][1]: 4 -> 3.28325 in [0.4, 400] (log); start 40
# controllers.iol.Kp[2][2]: 4 -> 5.94927 in [0.4, 400] (log); start 40
# controllers.iol.K0[0][0]: 15 -> 14.3713 in [1.5, 400] (log); start 40
# controllers.iol.K0[1][1]: 15 -> 12.8876 in [1.5, 400] (log); start 40
# controllers.iol.k12: -10 -> -9.42782 in [-100, 100]; start -10
# controllers.iol.alpha1: 2 -> 1.95779 in [0.2, 20] (log); start 2
controllers:
  iol:
    Kp: [4.013579713679432, 3.2832464705318074, 5.9492713421929455]
    K0: [14.371319021045602, 12.887565840619116]
    k11: 100
    k12: -9.427820754743465
    k22: 100
    alpha1: 1.9577948729751797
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
