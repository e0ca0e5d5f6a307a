# command: skid-sim tune scenarios/atrv2-yard-ice.yaml --controller iol --mode firmware --evals 100 --seed 1 --quiet --out scenarios/tuned/atrv2-yard-ice.iol.yaml
# cost: mean over the scenarios; hand-set 0.12824, tuned 0.117037 (100 evaluations, 60 in the global stage)
# atrv2-yard-ice: RMS |p~_xy| hand-set 0.124582 m, tuned 0.110703 m (0.888596 x); cost 0.12824 -> 0.117037
# controllers.iol.Kp[0][0]: 4 -> 16.2132 in [0.4, 40] (log)
# controllers.iol.Kp[1][1]: 4 -> 5.41178 in [0.4, 40] (log)
# controllers.iol.Kp[2][2]: 4 -> 11.7732 in [0.4, 40] (log)
# controllers.iol.K0[0][0]: 15 -> 17.4857 in [1.5, 150] (log)
# controllers.iol.K0[1][1]: 15 -> 49.1626 in [1.5, 150] (log)
# controllers.iol.k12: -10 -> -8.39666 in [-100, 100]
# controllers.iol.alpha1: 2 -> 1.86055 in [0.2, 20] (log)
controllers:
  iol:
    Kp: [16.213184552687125, 5.411778751548356, 11.773188764114035]
    K0: [17.485749858807402, 49.1626015621381]
    k11: 100
    k12: -8.396657403878166
    k22: 100
    alpha1: 1.8605509900763224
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
