# command: skid-sim tune scenarios/atrv2-sine.yaml --controller iol --mode firmware --evals 100 --seed 1 --threads 1 --quiet --out scenarios/tuned/atrv2-sine.iol.yaml
# cost: mean over the scenarios; hand-set 0.0980066, tuned 0.0931581 (100 evaluations, 60 in the global stage)
# atrv2-sine: RMS |p~_xy| hand-set 0.0865451 m, tuned 0.0820603 m (0.948179 x); cost 0.0980066 -> 0.0931581
# controllers.iol.Kp[0][0]: 4 -> 4.06353 in [0.4, 40] (log)
# controllers.iol.Kp[1][1]: 4 -> 3.36033 in [0.4, 40] (log)
# controllers.iol.Kp[2][2]: 4 -> 5.1953 in [0.4, 40] (log)
# controllers.iol.K0[0][0]: 15 -> 15.0789 in [1.5, 150] (log)
# controllers.iol.K0[1][1]: 15 -> 15.0793 in [1.5, 150] (log)
# controllers.iol.k12: -10 -> -10.9951 in [-100, 100]
# controllers.iol.alpha1: 2 -> 2.10109 in [0.2, 20] (log)
controllers:
  iol:
    Kp: [4.063527407687075, 3.3603282418419287, 5.19529925983799]
    K0: [15.078909208833167, 15.0792507373729]
    k11: 100
    k12: -10.995063567949344
    k22: 100
    alpha1: 2.101086013231893
    alpha2: 0
    det_min: 1.0e-09
    kinematics: paper
    correction_limit_mps: 1
    correction_limit_radps: 1
