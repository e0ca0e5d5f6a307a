# command: skid-sim tune scenarios/atrv2-poly.yaml --controller backstepping --mode firmware --evals 1000 --seed 1 --w-effort 0 --box controllers.backstepping.k1=0.3:300 --box controllers.backstepping.k2=1:1000 --box controllers.backstepping.k3=0.5:500 --box controllers.backstepping.k4=0.1:100 --box controllers.backstepping.k6=0.5:500 --box controllers.backstepping.k7=0.001:400 --box controllers.backstepping.k5=0.000001:0.05 --allocation thrust --quiet --out scenarios/tuned/atrv2-poly.backstepping.yaml
# cost: mean over the scenarios; hand-set 0.0118564, tuned 0.0070096 (975 evaluations, 600 in the global stage)
# allocation.priority: thrust at every point searched (the hand-set gains as the scenarios give them); this file carries it with the gains
# atrv2-poly: RMS |p~_xy| hand-set 0.0118564 m, tuned 0.0067471 m (0.569069 x); cost 0.0118564 -> 0.0070096
# controllers.backstepping.k1: 3 -> 80.3198 in [0.3, 300] (log)
# controllers.backstepping.k2: 15.8 -> 32.666 in [1, 1000] (log)
# controllers.backstepping.k3: 7.95 -> 6.40127 in [0.5, 500] (log)
# controllers.backstepping.k4: 1 -> 25.451 in [0.1, 100] (log)
# controllers.backstepping.k6: 5 -> 249.981 in [0.5, 500] (log)
# controllers.backstepping.k7: 4.05 -> 399.999 in [0.001, 400] (log)
# controllers.backstepping.k5: 0.0005 -> 0.00350508 in [1e-06, 0.05] (log)
controllers:
  backstepping:
    k1: 80.31977032031105
    k2: 32.66603742460619
    k3: 6.401266964506719
    k4: 25.45098832732012
    k5: 0.003505079049252854
    k6: 249.98149677949755
    k7: 399.9994300346109
    fr_min: 0.005
    fr_max: 1
    mu_min: 0.05
    mu_max: 3
allocation:
  priority: thrust
  thrust_weight_m2: 0.1
  max_yaw_rate_radps: 3.5
