# command: skid-sim tune scenarios/atrv2-poly.yaml --controller iol --mode firmware --evals 150 --seed 1 --quiet --start scenarios/gains/iol-paper-40.yaml --out scenarios/tuned/atrv2-poly.iol.yaml
# cost: mean over the scenarios; hand-set 0.0783874, tuned 0.0167214 (150 evaluations, 90 in the global stage)
# start: scenarios/gains/iol-paper-40.yaml, cost 0.0287741
# atrv2-poly: RMS |p~_xy| hand-set 0.0716915 m, tuned 0.00924257 m (0.128921 x); cost 0.0783874 -> 0.0167214
# controllers.iol.Kp[0][0]: 4 -> 8.79344 in [0.4, 400] (log); start 40
# controllers.iol.Kp[1][1]: 4 -> 12.3307 in [0.4, 400] (log); start 40
# controllers.iol.Kp[2][2]: 4 -> 2.47451 in [0.4, 400] (log); start 40
# controllers.iol.K0[0][0]: 15 -> 14.8184 in [1.5, 400] (log); start 40
# controllers.iol.K0[1][1]: 15 -> 38.1232 in [1.5, 400] (log); start 40
# controllers.iol.k12: -10 -> -12.5698 in [-100, 100]; start -10
# controllers.iol.alpha1: 2 -> 0.6352 in [0.2, 20] (log); start 2
# controllers.iol.k_lateral: 0 -> 6.65953 in [0, 10]; start 0
controllers:
  iol:
    Kp: [8.79343879332367, 12.330660677816368, 2.474512336734685]
    K0: [14.818365493634321, 38.12323647881663]
    k11: 100
    k12: -12.56983725399435
    k22: 100
    alpha1: 0.6351999622880623
    alpha2: 0
    det_min: 1.0e-09
    k_lateral: 6.659529925992796
    kinematics: paper
    correction_limit_mps: 1
    correction_limit_radps: 1
    gamma_fr: 0
    gamma_mu: 0
    fr_min: 0.005
    fr_max: 1
    mu_min: 0.05
    mu_max: 3
