# command: skid-sim tune scenarios/atrv2-yard-ice.yaml --controller dfl --mode firmware --evals 100 --seed 1 --quiet --out scenarios/tuned/atrv2-yard-ice.dfl.yaml
# cost: mean over the scenarios; hand-set 0.0332842, tuned 0.0190857 (100 evaluations, 60 in the global stage)
# atrv2-yard-ice: RMS |p~_xy| hand-set 0.0304294 m, tuned 0.0161559 m (0.530931 x); cost 0.0332842 -> 0.0190857
# controllers.dfl.Kp[0][0]: 27 -> 66.4421 in [2.7, 270] (log)
# controllers.dfl.Kp[1][1]: 27 -> 120.615 in [2.7, 270] (log)
# controllers.dfl.Kv[0][0]: 27 -> 21.7038 in [2.7, 270] (log)
# controllers.dfl.Kv[1][1]: 27 -> 66.9775 in [2.7, 270] (log)
# controllers.dfl.Ka[0][0]: 9 -> 11.1415 in [0.9, 90] (log)
# controllers.dfl.Ka[1][1]: 9 -> 7.77764 in [0.9, 90] (log)
controllers:
  dfl:
    Kp: [66.44205214269488, 120.61510926051888]
    Kv: [21.703803772437105, 66.97746446753224]
    Ka: [11.141501986473694, 7.777644381476899]
    vx_min_mps: 0.05
