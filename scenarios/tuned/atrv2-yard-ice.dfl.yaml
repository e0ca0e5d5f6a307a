# command: skid-sim tune scenarios/atrv2-yard-ice.yaml --controller dfl --mode firmware --evals 100 --seed 1 --quiet --start scenarios/gains/dfl-paper-tables.yaml --out scenarios/tuned/atrv2-yard-ice.dfl.yaml
# cost: mean over the scenarios; hand-set 0.0332842, tuned 0.0170002 (100 evaluations, 60 in the global stage)
# start: scenarios/gains/dfl-paper-tables.yaml, cost 0.0471188
# atrv2-yard-ice: RMS |p~_xy| hand-set 0.0304294 m, tuned 0.0137015 m (0.450273 x); cost 0.0332842 -> 0.0170002
# controllers.dfl.Kp[0][0]: 27 -> 217.938 in [2.7, 3000] (log); start 300
# controllers.dfl.Kp[1][1]: 27 -> 351.465 in [2.7, 1950] (log); start 195
# controllers.dfl.Kv[0][0]: 27 -> 66.2943 in [2.7, 1000] (log); start 100
# controllers.dfl.Kv[1][1]: 27 -> 170.862 in [2.7, 650] (log); start 65
# controllers.dfl.Ka[0][0]: 9 -> 22.1724 in [0.9, 200] (log); start 20
# controllers.dfl.Ka[1][1]: 9 -> 9.7558 in [0.9, 130] (log); start 13
controllers:
  dfl:
    Kp: [217.93784083832173, 351.4647560676445]
    Kv: [66.29434231647141, 170.86156266274082]
    Ka: [22.17235689973447, 9.755798837070783]
    vx_min_mps: 0.05
