# command: skid-sim tune scenarios/atrv2-yard-ice.yaml --controller iol --mode firmware --evals 100 --seed 1 --quiet --start scenarios/gains/iol-paper-40.yaml --out scenarios/tuned/atrv2-yard-ice.iol.yaml
# cost: mean over the scenarios; hand-set 0.12824, tuned 0.111806 (100 evaluations, 60 in the global stage)
# start: scenarios/gains/iol-paper-40.yaml, cost 0.138994
# atrv2-yard-ice: RMS |p~_xy| hand-set 0.124582 m, tuned 0.108112 m (0.867799 x); cost 0.12824 -> 0.111806
# controllers.iol.Kp[0][0]: 4 -> 3.43735 in [0.4, 400] (log); start 40
# controllers.iol.Kp[1][1]: 4 -> 1.51616 in [0.4, 400] (log); start 40
# controllers.iol.Kp[2][2]: 4 -> 4.09425 in [0.4, 400] (log); start 40
# controllers.iol.K0[0][0]: 15 -> 14.6727 in [1.5, 400] (log); start 40
# controllers.iol.K0[1][1]: 15 -> 15.0036 in [1.5, 400] (log); start 40
# controllers.iol.k12: -10 -> -9.92405 in [-100, 100]; start -10
# controllers.iol.alpha1: 2 -> 1.82391 in [0.2, 20] (log); start 2
controllers:
  iol:
    Kp: [3.4373517426090285, 1.5161622590185688, 4.094250240260303]
    K0: [14.672675421038283, 15.003638493745807]
    k11: 100
    k12: -9.924048322309304
    k22: 100
    alpha1: 1.8239065084825503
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
