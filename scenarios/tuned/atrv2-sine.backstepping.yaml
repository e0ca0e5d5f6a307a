# command: skid-sim tune scenarios/atrv2-sine.yaml --controller backstepping --mode firmware --evals 100 --seed 1 --quiet --out scenarios/tuned/atrv2-sine.backstepping.yaml
# cost: mean over the scenarios; hand-set 0.0895902, tuned 0.0394223 (100 evaluations, 60 in the global stage)
# atrv2-sine: RMS |p~_xy| hand-set 0.0824628 m, tuned 0.0303989 m (0.368638 x); cost 0.0895902 -> 0.0394223
# controllers.backstepping.k1: 3 -> 3.86326 in [0.3, 30] (log)
# controllers.backstepping.k2: 15.8 -> 48.2276 in [1.58, 158] (log)
# controllers.backstepping.k3: 7.95 -> 8.68771 in [0.795, 79.5] (log)
# controllers.backstepping.k4: 1 -> 7.59113 in [0.1, 10] (log)
# controllers.backstepping.k6: 5 -> 7.38848 in [0.5, 50] (log)
controllers:
  backstepping:
    k1: 3.8632631021919814
    k2: 48.227649380135766
    k3: 8.687708339142826
    k4: 7.591134393655237
    k5: 5.0e-04
    k6: 7.388484769365797
    k7: 4.05
    fr_min: 0.005
    fr_max: 1
    mu_min: 0.05
    mu_max: 3
