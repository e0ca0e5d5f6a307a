# command: skid-sim tune scenarios/atrv2-poly.yaml --controller backstepping --mode firmware --evals 100 --seed 1 --quiet --out scenarios/tuned/atrv2-poly.backstepping.yaml
# cost: mean over the scenarios; hand-set 0.0196624, tuned 0.017565 (100 evaluations, 60 in the global stage)
# atrv2-poly: RMS |p~_xy| hand-set 0.0118564 m, tuned 0.00969403 m (0.817621 x); cost 0.0196624 -> 0.017565
# controllers.backstepping.k1: 3 -> 6.70501 in [0.3, 30] (log)
# controllers.backstepping.k2: 15.8 -> 26.0642 in [1.58, 158] (log)
# controllers.backstepping.k3: 7.95 -> 7.86972 in [0.795, 79.5] (log)
# controllers.backstepping.k4: 1 -> 9.97748 in [0.1, 10] (log)
# controllers.backstepping.k6: 5 -> 10.5345 in [0.5, 50] (log)
controllers:
  backstepping:
    k1: 6.70501053915052
    k2: 26.064185883647426
    k3: 7.8697191679126535
    k4: 9.977477191521817
    k5: 5.0e-04
    k6: 10.534482119510987
    k7: 4.05
    fr_min: 0.005
    fr_max: 1
    mu_min: 0.05
    mu_max: 3
