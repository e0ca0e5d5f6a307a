# command: skid-sim tune scenarios/atrv2-yard-ice.yaml --controller backstepping --mode firmware --evals 100 --seed 1 --quiet --out scenarios/tuned/atrv2-yard-ice.backstepping.yaml
# cost: mean over the scenarios; hand-set 0.0382008, tuned 0.0211324 (100 evaluations, 60 in the global stage)
# atrv2-yard-ice: RMS |p~_xy| hand-set 0.0329924 m, tuned 0.0159806 m (0.484372 x); cost 0.0382008 -> 0.0211324
# controllers.backstepping.k1: 3 -> 1.17906 in [0.3, 30] (log)
# controllers.backstepping.k2: 15.8 -> 35.2511 in [1.58, 158] (log)
# controllers.backstepping.k3: 7.95 -> 6.64644 in [0.795, 79.5] (log)
# controllers.backstepping.k4: 1 -> 0.551359 in [0.1, 10] (log)
# controllers.backstepping.k6: 5 -> 4.72829 in [0.5, 50] (log)
controllers:
  backstepping:
    k1: 1.1790597061378452
    k2: 35.251115365309424
    k3: 6.646443714908782
    k4: 0.5513590231147554
    k5: 5.0e-04
    k6: 4.7282899031362176
    k7: 4.05
    fr_min: 0.005
    fr_max: 1
    mu_min: 0.05
    mu_max: 3
