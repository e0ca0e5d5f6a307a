# command: skid-sim tune scenarios/atrv2-poly.yaml out/tune-near/poly-y01.yaml out/tune-near/poly-near.yaml --joint ratio-mean --controller backstepping --mode firmware --evals 1000 --seed 1 --w-effort 0 --box controllers.backstepping.k1=0.3:300 --box controllers.backstepping.k2=1:1000 --box controllers.backstepping.k3=0.5:500 --box controllers.backstepping.k4=0.1:100 --box controllers.backstepping.k6=0.5:500 --box controllers.backstepping.k7=0.001:400 --box controllers.backstepping.k5=0.000001:0.05 --allocation thrust --quiet --out scenarios/tuned/atrv2-poly.backstepping.yaml
# cost: mean ratio to each scenario's own gains, none above 1 over the scenarios; hand-set 1, tuned 0.770534 (919 evaluations, 600 in the global stage)
# allocation.priority: thrust at every point searched (the hand-set gains as the scenarios give them); this file carries it with the gains
# atrv2-poly: RMS |p~_xy| hand-set 0.0118564 m, tuned 0.0068152 m (0.574813 x); cost 0.0118564 -> 0.0070527; own gains RMS 0.0118564 m, cost 0.0118564
# poly-y01: RMS |p~_xy| hand-set 0.0161405 m, tuned 0.0140597 m (0.871081 x); cost 0.0163255 -> 0.0144972; own gains RMS 0.0161405 m, cost 0.0163255
# poly-near: RMS |p~_xy| hand-set 0.0214081 m, tuned 0.0173378 m (0.80987 x); cost 0.0215931 -> 0.0178953; own gains RMS 0.0214081 m, cost 0.0215931
# controllers.backstepping.k1: 3 -> 103.921 in [0.3, 300] (log)
# controllers.backstepping.k2: 15.8 -> 86.885 in [1, 1000] (log)
# controllers.backstepping.k3: 7.95 -> 33.4519 in [0.5, 500] (log)
# controllers.backstepping.k4: 1 -> 23.8815 in [0.1, 100] (log)
# controllers.backstepping.k6: 5 -> 9.58416 in [0.5, 500] (log)
# controllers.backstepping.k7: 4.05 -> 0.00111789 in [0.001, 400] (log)
# controllers.backstepping.k5: 0.0005 -> 1.61349e-05 in [1e-06, 0.05] (log)
controllers:
  backstepping:
    k1: 103.92115582735859
    k2: 86.8850315562303
    k3: 33.45188999635901
    k4: 23.8815204100161
    k5: 1.613489779051053e-05
    k6: 9.584158507895662
    k7: 0.001117892952887035
    fr_min: 0.005
    fr_max: 1
    mu_min: 0.05
    mu_max: 3
allocation:
  priority: thrust
  thrust_weight_m2: 0.1
  max_yaw_rate_radps: 3.5
