# command: skid-sim tune scenarios/atrv2-poly.yaml --controller dfl --mode firmware --evals 100 --seed 1 --quiet --start scenarios/gains/dfl-paper-tables.yaml --out scenarios/tuned/atrv2-poly.dfl.yaml
# cost: mean over the scenarios; hand-set 0.0204731, tuned 0.016866 (100 evaluations, 60 in the global stage)
# start: scenarios/gains/dfl-paper-tables.yaml, cost 0.017158
# atrv2-poly: RMS |p~_xy| hand-set 0.0139036 m, tuned 0.0102894 m (0.740052 x); cost 0.0204731 -> 0.016866
# controllers.dfl.Kp[0][0]: 27 -> 292.431 in [2.7, 3000] (log); start 300
# controllers.dfl.Kp[1][1]: 27 -> 189.12 in [2.7, 1950] (log); start 195
# controllers.dfl.Kv[0][0]: 27 -> 100.118 in [2.7, 1000] (log); start 100
# controllers.dfl.Kv[1][1]: 27 -> 58.7396 in [2.7, 650] (log); start 65
# controllers.dfl.Ka[0][0]: 9 -> 18.2949 in [0.9, 200] (log); start 20
# controllers.dfl.Ka[1][1]: 9 -> 11.2818 in [0.9, 130] (log); start 13
controllers:
  dfl:
    Kp: [292.4312415425514, 189.1197591720611]
    Kv: [100.11839248559642, 58.73958258573778]
    Ka: [18.294940179507613, 11.281772000344052]
    vx_min_mps: 0.05
