# command: skid-sim tune scenarios/example-yard-loop.yaml --controller backstepping --mode firmware --evals 100 --seed 1 --quiet --out scenarios/tuned/example-yard-loop.backstepping.yaml
# cost: mean over the scenarios; hand-set 0.10007, tuned 0.025651 (100 evaluations, 60 in the global stage)
# yard-loop: RMS |p~_xy| hand-set 0.0905372 m, tuned 0.0161073 m (0.177908 x); cost 0.10007 -> 0.025651
# controllers.backstepping.k1: 3 -> 8.116 in [0.3, 30] (log)
# controllers.backstepping.k2: 15.8 -> 36.5962 in [1.58, 158] (log)
# controllers.backstepping.k3: 7.95 -> 6.47177 in [0.795, 79.5] (log)
# controllers.backstepping.k4: 1 -> 8.19562 in [0.1, 10] (log)
# controllers.backstepping.k6: 5 -> 7.46113 in [0.5, 50] (log)
controllers:
  backstepping:
    k1: 8.116003172544968
    k2: 36.59624768563123
    k3: 6.471770238984888
    k4: 8.195618273045776
    k5: 5.0e-04
    k6: 7.461132845440602
    k7: 4.05
    fr_min: 0.005
    fr_max: 1
    mu_min: 0.05
    mu_max: 3
