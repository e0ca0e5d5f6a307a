# command: skid-sim tune scenarios/atrv2-sine.yaml --controller dfl --mode firmware --evals 100 --seed 1 --threads 1 --quiet --out scenarios/tuned/atrv2-sine.dfl.yaml
# cost: mean over the scenarios; hand-set 0.140192, tuned 0.0598642 (100 evaluations, 60 in the global stage)
# atrv2-sine: RMS |p~_xy| hand-set 0.131616 m, tuned 0.0492056 m (0.373858 x); cost 0.140192 -> 0.0598642
# controllers.dfl.Kp[0][0]: 27 -> 84.8943 in [2.7, 270] (log)
# controllers.dfl.Kp[1][1]: 27 -> 131.059 in [2.7, 270] (log)
# controllers.dfl.Kv[0][0]: 27 -> 33.9763 in [2.7, 270] (log)
# controllers.dfl.Kv[1][1]: 27 -> 63.4197 in [2.7, 270] (log)
# controllers.dfl.Ka[0][0]: 9 -> 6.0877 in [0.9, 90] (log)
# controllers.dfl.Ka[1][1]: 9 -> 9.2533 in [0.9, 90] (log)
controllers:
  dfl:
    Kp: [84.89433427071143, 131.059202369736]
    Kv: [33.97634483689121, 63.41965615958655]
    Ka: [6.087703971668929, 9.253296501580524]
    vx_min_mps: 0.05
