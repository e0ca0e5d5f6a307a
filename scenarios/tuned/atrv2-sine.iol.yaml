# command: skid-sim tune scenarios/atrv2-sine.yaml --controller iol --mode firmware --evals 100 --seed 1 --quiet --start scenarios/gains/iol-paper-40.yaml --out scenarios/tuned/atrv2-sine.iol.yaml
# cost: mean over the scenarios; hand-set 0.0980066, tuned 0.0678727 (100 evaluations, 60 in the global stage)
# start: scenarios/gains/iol-paper-40.yaml, cost 0.125949
# atrv2-sine: RMS |p~_xy| hand-set 0.0865451 m, tuned 0.0505295 m (0.583852 x); cost 0.0980066 -> 0.0678727
# controllers.iol.Kp[0][0]: 4 -> 34.7131 in [0.4, 400] (log); start 40
# controllers.iol.Kp[1][1]: 4 -> 18.1276 in [0.4, 400] (log); start 40
# controllers.iol.Kp[2][2]: 4 -> 2.0659 in [0.4, 400] (log); start 40
# controllers.iol.K0[0][0]: 15 -> 301.585 in [1.5, 400] (log); start 40
# controllers.iol.K0[1][1]: 15 -> 32.8511 in [1.5, 400] (log); start 40
# controllers.iol.k12: -10 -> -23.3759 in [-100, 100]; start -10
# controllers.iol.alpha1: 2 -> 2.10632 in [0.2, 20] (log); start 2
# controllers.iol.k_lateral: 0 -> 7.60863 in [0, 10]; start 0
controllers:
  iol:
    Kp: [34.71309704248108, 18.127641002487945, 2.065896580936982]
    K0: [301.5847609074295, 32.85109160160691]
    k11: 100
    k12: -23.375943651655177
    k22: 100
    alpha1: 2.106317237505017
    alpha2: 0
    det_min: 1.0e-09
    k_lateral: 7.60862803383308
    kinematics: paper
    correction_limit_mps: 1
    correction_limit_radps: 1
    gamma_fr: 0
    gamma_mu: 0
    fr_min: 0.005
    fr_max: 1
    mu_min: 0.05
    mu_max: 3
