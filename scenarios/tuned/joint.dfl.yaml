# command: skid-sim tune scenarios/atrv2-poly.yaml scenarios/atrv2-sine.yaml scenarios/atrv2-yard-ice.yaml out/tune-joint/training/poly-fast-mu05.yaml out/tune-joint/training/poly-fr015.yaml out/tune-joint/training/poly-heavy-ahead-fr019.yaml out/tune-joint/training/poly-heavy-right-fr019.yaml out/tune-joint/training/poly-mu04.yaml out/tune-joint/training/poly-mu05-heading.yaml out/tune-joint/training/poly-mu055-light-offset.yaml out/tune-joint/training/poly-mu07-offset.yaml out/tune-joint/training/poly-mu11-offset.yaml out/tune-joint/training/poly-mu115-heavy.yaml out/tune-joint/training/poly-mu117-heavy-offset.yaml out/tune-joint/training/sine-mu06-04.yaml out/tune-joint/training/yard-mu06.yaml --controller dfl --mode firmware --evals 400 --seed 1 --quiet --joint ratio-mean --start scenarios/gains/dfl-paper-tables.yaml --out scenarios/tuned/joint.dfl.yaml
# cost: mean ratio to each scenario's own gains, none above 1 over the scenarios; hand-set 1, tuned 1 (400 evaluations, 240 in the global stage)
# start: scenarios/gains/dfl-paper-tables.yaml, cost 1.41565
# atrv2-poly: RMS |p~_xy| hand-set 0.0139036 m, tuned 0.0139036 m (1 x); cost 0.0204731 -> 0.0204731; own gains RMS 0.0139036 m, cost 0.0204731
# atrv2-sine: RMS |p~_xy| hand-set 0.131616 m, tuned 0.131616 m (1 x); cost 0.140192 -> 0.140192; own gains RMS 0.131616 m, cost 0.140192
# atrv2-yard-ice: RMS |p~_xy| hand-set 0.0304294 m, tuned 0.0304294 m (1 x); cost 0.0332842 -> 0.0332842; own gains RMS 0.0304294 m, cost 0.0332842
# poly-fast-mu05: RMS |p~_xy| hand-set 0.177785 m, tuned 0.177785 m (1 x); cost 0.188229 -> 0.188229; own gains RMS 0.177785 m, cost 0.188229
# poly-fr015: RMS |p~_xy| hand-set 0.166029 m, tuned 0.166029 m (1 x); cost 0.173308 -> 0.173308; own gains RMS 0.166029 m, cost 0.173308
# poly-heavy-ahead-fr019: RMS |p~_xy| hand-set 0.379904 m, tuned 0.379904 m (1 x); cost 0.389172 -> 0.389172; own gains RMS 0.379904 m, cost 0.389172
# poly-heavy-right-fr019: RMS |p~_xy| hand-set 0.576275 m, tuned 0.576275 m (1 x); cost 0.589527 -> 0.589527; own gains RMS 0.576275 m, cost 0.589527
# poly-mu04: RMS |p~_xy| hand-set 0.106085 m, tuned 0.106085 m (1 x); cost 0.116051 -> 0.116051; own gains RMS 0.106085 m, cost 0.116051
# poly-mu05-heading: RMS |p~_xy| hand-set 0.0780674 m, tuned 0.0780674 m (1 x); cost 0.0880352 -> 0.0880352; own gains RMS 0.0780674 m, cost 0.0880352
# poly-mu055-light-offset: RMS |p~_xy| hand-set 0.194673 m, tuned 0.194673 m (1 x); cost 0.205542 -> 0.205542; own gains RMS 0.194673 m, cost 0.205542
# poly-mu07-offset: RMS |p~_xy| hand-set 0.158862 m, tuned 0.158862 m (1 x); cost 0.16993 -> 0.16993; own gains RMS 0.158862 m, cost 0.16993
# poly-mu11-offset: RMS |p~_xy| hand-set 0.13382 m, tuned 0.13382 m (1 x); cost 0.143443 -> 0.143443; own gains RMS 0.13382 m, cost 0.143443
# poly-mu115-heavy: RMS |p~_xy| hand-set 0.358596 m, tuned 0.358596 m (1 x); cost 0.367945 -> 0.367945; own gains RMS 0.358596 m, cost 0.367945
# poly-mu117-heavy-offset: RMS |p~_xy| hand-set 0.363527 m, tuned 0.363527 m (1 x); cost 0.378406 -> 0.378406; own gains RMS 0.363527 m, cost 0.378406
# sine-mu06-04: RMS |p~_xy| hand-set 0.150271 m, tuned 0.150271 m (1 x); cost 0.160107 -> 0.160107; own gains RMS 0.150271 m, cost 0.160107
# yard-mu06: RMS |p~_xy| hand-set 0.130327 m, tuned 0.130327 m (1 x); cost 0.134505 -> 0.134505; own gains RMS 0.130327 m, cost 0.134505
# controllers.dfl.Kp[0][0]: 27 -> 27 in [2.7, 3000] (log); start 300
# controllers.dfl.Kp[1][1]: 27 -> 27 in [2.7, 1950] (log); start 195
# controllers.dfl.Kv[0][0]: 27 -> 27 in [2.7, 1000] (log); start 100
# controllers.dfl.Kv[1][1]: 27 -> 27 in [2.7, 650] (log); start 65
# controllers.dfl.Ka[0][0]: 9 -> 9 in [0.9, 200] (log); start 20
# controllers.dfl.Ka[1][1]: 9 -> 9 in [0.9, 130] (log); start 13
controllers:
  dfl:
    Kp: [26.999999999999858, 26.999999999999257]
    Kv: [26.999999999998465, 26.999999999998874]
    Ka: [8.999999999999998, 8.999999999999726]
    vx_min_mps: 0.05
