# command: skid-sim tune scenarios/atrv2-poly.yaml --controller dfl --mode firmware --evals 1000 --seed 1 --w-effort 0 --box controllers.dfl.Kp[0][0]=0.27:2700 --box controllers.dfl.Kp[1][1]=0.27:2700 --box controllers.dfl.Kv[0][0]=0.27:2700 --box controllers.dfl.Kv[1][1]=0.27:2700 --box controllers.dfl.Ka[0][0]=0.09:900 --box controllers.dfl.Ka[1][1]=0.09:900 --allocation thrust --quiet --out scenarios/tuned/atrv2-poly.dfl.yaml
# cost: mean over the scenarios; hand-set 0.0139036, tuned 0.00864178 (929 evaluations, 604 in the global stage)
# allocation.priority: thrust at every point searched (the hand-set gains as the scenarios give them); this file carries it with the gains
# atrv2-poly: RMS |p~_xy| hand-set 0.0139036 m, tuned 0.00824428 m (0.592959 x); cost 0.0139036 -> 0.00864178
# controllers.dfl.Kp[0][0]: 27 -> 2700 in [0.27, 2700] (log)
# controllers.dfl.Kp[1][1]: 27 -> 2649.12 in [0.27, 2700] (log)
# controllers.dfl.Kv[0][0]: 27 -> 384.519 in [0.27, 2700] (log)
# controllers.dfl.Kv[1][1]: 27 -> 771.513 in [0.27, 2700] (log)
# controllers.dfl.Ka[0][0]: 9 -> 17.7516 in [0.09, 900] (log)
# controllers.dfl.Ka[1][1]: 9 -> 198.787 in [0.09, 900] (log)
controllers:
  dfl:
    Kp: [2700, 2649.1177041577857]
    Kv: [384.5191498947236, 771.5134914488891]
    Ka: [17.751642989186966, 198.78672054064032]
    vx_min_mps: 0.05
allocation:
  priority: thrust
  thrust_weight_m2: 0.1
  max_yaw_rate_radps: 3.5
