# command: skid-sim tune scenarios/atrv2-sine.yaml --controller iol --mode firmware --evals 100 --seed 1 --quiet --out scenarios/tuned/atrv2-sine.iol.yaml
# cost: mean over the scenarios; hand-set 0.0980066, tuned 0.0929503 (100 evaluations, 60 in the global stage)
# atrv2-sine: RMS |p~_xy| hand-set 0.0865451 m, tuned 0.0818825 m (0.946125 x); cost 0.0980066 -> 0.0929503
# controllers.iol.Kp[0][0]: 4 -> 4.28076 in [0.4, 40] (log)
# controllers.iol.Kp[1][1]: 4 -> 3.42052 in [0.4, 40] (log)
# controllers.iol.Kp[2][2]: 4 -> 5.20839 in [0.4, 40] (log)
# controllers.iol.K0[0][0]: 15 -> 14.611 in [1.5, 150] (log)
# controllers.iol.K0[1][1]: 15 -> 14.6951 in [1.5, 150] (log)
# controllers.iol.k12: -10 -> -8.46385 in [-100, 100]
# controllers.iol.alpha1: 2 -> 2.11203 in [0.2, 20] (log)
controllers:
  iol:
    Kp: [4.280761629005093, 3.4205195672799467, 5.208391933212889]
    K0: [14.611002016426724, 14.695077614555823]
    k11: 100
    k12: -8.463850814000892
    k22: 100
    alpha1: 2.112034288889319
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
