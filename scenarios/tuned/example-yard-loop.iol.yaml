# command: skid-sim tune scenarios/example-yard-loop.yaml --controller iol --mode firmware --evals 150 --seed 1 --quiet --out scenarios/tuned/example-yard-loop.iol.yaml
# cost: mean over the scenarios; hand-set 0.164369, tuned 0.0352245 (150 evaluations, 90 in the global stage)
# yard-loop: RMS |p~_xy| hand-set 0.151309 m, tuned 0.0260571 m (0.172211 x); cost 0.164369 -> 0.0352245
# controllers.iol.Kp[0][0]: 40 -> 36.0784 in [4, 400] (log)
# controllers.iol.Kp[1][1]: 40 -> 19.7699 in [4, 400] (log)
# controllers.iol.Kp[2][2]: 40 -> 4 in [4, 400] (log)
# controllers.iol.K0[0][0]: 40 -> 36.0336 in [4, 400] (log)
# controllers.iol.K0[1][1]: 40 -> 20.8104 in [4, 400] (log)
# controllers.iol.k12: -10 -> 53.3351 in [-100, 100]
# controllers.iol.alpha1: 2 -> 3.02971 in [0.2, 20] (log)
# controllers.iol.k_lateral: 0 -> 10 in [0, 10]
controllers:
  iol:
    Kp: [36.07839703545489, 19.76991864907004, 4]
    K0: [36.03362730074745, 20.8103997305339]
    k11: 100
    k12: 53.33511431611808
    k22: 100
    alpha1: 3.029709965239221
    alpha2: 0
    det_min: 1.0e-09
    k_lateral: 10
    kinematics: paper
    correction_limit_mps: 1
    correction_limit_radps: 1
    gamma_fr: 0
    gamma_mu: 0
    fr_min: 0.005
    fr_max: 1
    mu_min: 0.05
    mu_max: 3
