# command: skid-sim tune scenarios/atrv2-sine.yaml --controller backstepping --mode firmware --evals 100 --seed 1 --threads 1 --quiet --out scenarios/tuned/atrv2-sine.backstepping.yaml
# cost: mean over the scenarios; hand-set 0.0895902, tuned 0.0393865 (100 evaluations, 60 in the global stage)
# atrv2-sine: RMS |p~_xy| hand-set 0.0824628 m, tuned 0.0303183 m (0.367661 x); cost 0.0895902 -> 0.0393865
# controllers.backstepping.k1: 3 -> 3.88686 in [0.3, 30] (log)
# controllers.backstepping.k2: 15.8 -> 48.2922 in [1.58, 158] (log)
# controllers.backstepping.k3: 7.95 -> 8.70309 in [0.795, 79.5] (log)
# controllers.backstepping.k4: 1 -> 7.65552 in [0.1, 10] (log)
# controllers.backstepping.k6: 5 -> 7.7588 in [0.5, 50] (log)
controllers:
  backstepping:
    k1: 3.8868597988452978
    k2: 48.292203155623156
    k3: 8.703092691192332
    k4: 7.6555168672734135
    k5: 5.0e-04
    k6: 7.75879524107409
    k7: 4.05
    fr_min: 0.005
    fr_max: 1
    mu_min: 0.05
    mu_max: 3
