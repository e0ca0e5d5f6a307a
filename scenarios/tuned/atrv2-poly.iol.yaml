# command: skid-sim tune scenarios/atrv2-poly.yaml --controller iol --mode firmware --evals 150 --seed 1 --quiet --out scenarios/tuned/atrv2-poly.iol.yaml
# cost: mean over the scenarios; hand-set 0.0783874, tuned 0.0233954 (150 evaluations, 91 in the global stage)
# atrv2-poly: RMS |p~_xy| hand-set 0.0716915 m, tuned 0.0158598 m (0.221223 x); cost 0.0783874 -> 0.0233954
# controllers.iol.Kp[0][0]: 4 -> 4.96218 in [0.4, 40] (log)
# controllers.iol.Kp[1][1]: 4 -> 0.962513 in [0.4, 40] (log)
# controllers.iol.Kp[2][2]: 4 -> 38.3752 in [0.4, 40] (log)
# controllers.iol.K0[0][0]: 15 -> 24.9853 in [1.5, 150] (log)
# controllers.iol.K0[1][1]: 15 -> 58.8137 in [1.5, 150] (log)
# controllers.iol.k12: -10 -> -40.9375 in [-100, 100]
# controllers.iol.alpha1: 2 -> 0.737408 in [0.2, 20] (log)
controllers:
  iol:
    Kp: [4.962177486421438, 0.9625132427239628, 38.37523687644512]
    K0: [24.985260627054753, 58.81369214947646]
    k11: 100
    k12: -40.93748493949242
    k22: 100
    alpha1: 0.7374080789230214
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
