# command: skid-sim tune scenarios/atrv2-sine.yaml --controller dfl --mode firmware --evals 100 --seed 1 --quiet --start scenarios/gains/dfl-paper-tables.yaml --out scenarios/tuned/atrv2-sine.dfl.yaml
# cost: mean over the scenarios; hand-set 0.140192, tuned 0.0465135 (100 evaluations, 60 in the global stage)
# start: scenarios/gains/dfl-paper-tables.yaml, cost 0.0485627
# atrv2-sine: RMS |p~_xy| hand-set 0.131616 m, tuned 0.0371252 m (0.282072 x); cost 0.140192 -> 0.0465135
# controllers.dfl.Kp[0][0]: 27 -> 307.695 in [2.7, 3000] (log); start 300
# controllers.dfl.Kp[1][1]: 27 -> 199.469 in [2.7, 1950] (log); start 195
# controllers.dfl.Kv[0][0]: 27 -> 134.51 in [2.7, 1000] (log); start 100
# controllers.dfl.Kv[1][1]: 27 -> 68.6721 in [2.7, 650] (log); start 65
# controllers.dfl.Ka[0][0]: 9 -> 18.3458 in [0.9, 200] (log); start 20
# controllers.dfl.Ka[1][1]: 9 -> 12.6923 in [0.9, 130] (log); start 13
controllers:
  dfl:
    Kp: [307.6949712095821, 199.46876392194523]
    Kv: [134.51026655763232, 68.67210555882953]
    Ka: [18.345832708282476, 12.692289688278793]
    vx_min_mps: 0.05
