# command: skid-sim tune scenarios/example-yard-loop.yaml --controller dfl --mode firmware --evals 100 --seed 1 --quiet --out scenarios/tuned/example-yard-loop.dfl.yaml
# cost: mean over the scenarios; hand-set 0.0660811, tuned 0.0301318 (100 evaluations, 60 in the global stage)
# yard-loop: RMS |p~_xy| hand-set 0.0552056 m, tuned 0.0190293 m (0.344699 x); cost 0.0660811 -> 0.0301318
# controllers.dfl.Kp[0][0]: 300 -> 914.592 in [30, 3000] (log)
# controllers.dfl.Kp[1][1]: 195 -> 693.123 in [19.5, 1950] (log)
# controllers.dfl.Kv[0][0]: 100 -> 639.285 in [10, 1000] (log)
# controllers.dfl.Kv[1][1]: 65 -> 477.506 in [6.5, 650] (log)
# controllers.dfl.Ka[0][0]: 20 -> 4.03692 in [2, 200] (log)
# controllers.dfl.Ka[1][1]: 13 -> 3.81813 in [1.3, 130] (log)
controllers:
  dfl:
    Kp: [914.5915980841459, 693.1227422983052]
    Kv: [639.2854135419416, 477.50615212105606]
    Ka: [4.036921852672716, 3.818129260235837]
    vx_min_mps: 0.05
