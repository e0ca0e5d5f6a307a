# command: skid-sim tune scenarios/atrv2-sine.yaml --controller dfl --mode firmware --evals 100 --seed 1 --quiet --out scenarios/tuned/atrv2-sine.dfl.yaml
# cost: mean over the scenarios; hand-set 0.140192, tuned 0.0569502 (100 evaluations, 60 in the global stage)
# atrv2-sine: RMS |p~_xy| hand-set 0.131616 m, tuned 0.0468289 m (0.3558 x); cost 0.140192 -> 0.0569502
# controllers.dfl.Kp[0][0]: 27 -> 90.2873 in [2.7, 270] (log)
# controllers.dfl.Kp[1][1]: 27 -> 141.473 in [2.7, 270] (log)
# controllers.dfl.Kv[0][0]: 27 -> 40.3015 in [2.7, 270] (log)
# controllers.dfl.Kv[1][1]: 27 -> 67.662 in [2.7, 270] (log)
# controllers.dfl.Ka[0][0]: 9 -> 5.8864 in [0.9, 90] (log)
# controllers.dfl.Ka[1][1]: 9 -> 10.762 in [0.9, 90] (log)
controllers:
  dfl:
    Kp: [90.28729041241454, 141.47348008817994]
    Kv: [40.30152188371135, 67.66199943738567]
    Ka: [5.886403633802692, 10.761998909842472]
    vx_min_mps: 0.05
