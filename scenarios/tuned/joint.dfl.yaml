# command: skid-sim tune scenarios/atrv2-poly.yaml scenarios/atrv2-sine.yaml scenarios/atrv2-yard-ice.yaml out/tune-joint/training/poly-fast-mu05.yaml out/tune-joint/training/poly-fr015.yaml out/tune-joint/training/poly-mu04.yaml out/tune-joint/training/poly-mu05-heading.yaml out/tune-joint/training/sine-mu06-04.yaml out/tune-joint/training/yard-mu06.yaml --controller dfl --mode firmware --evals 200 --seed 1 --joint ratio --quiet --out scenarios/tuned/joint.dfl.yaml
# cost: largest ratio to each scenario's own gains over the scenarios; hand-set 1, tuned 0.892224 (200 evaluations, 120 in the global stage)
# atrv2-poly: RMS |p~_xy| hand-set 0.0139036 m, tuned 0.0115566 m (0.83119 x); cost 0.0204731 -> 0.0182666; own gains RMS 0.0139036 m, cost 0.0204731
# atrv2-sine: RMS |p~_xy| hand-set 0.131616 m, tuned 0.0940266 m (0.714402 x); cost 0.140192 -> 0.10283; own gains RMS 0.131616 m, cost 0.140192
# atrv2-yard-ice: RMS |p~_xy| hand-set 0.0304294 m, tuned 0.0242626 m (0.79734 x); cost 0.0332842 -> 0.0271426; own gains RMS 0.0304294 m, cost 0.0332842
# poly-fast-mu05: RMS |p~_xy| hand-set 0.177785 m, tuned 0.144855 m (0.814777 x); cost 0.188229 -> 0.155847; own gains RMS 0.177785 m, cost 0.188229
# poly-fr015: RMS |p~_xy| hand-set 0.166029 m, tuned 0.103765 m (0.62498 x); cost 0.173308 -> 0.111211; own gains RMS 0.166029 m, cost 0.173308
# poly-mu04: RMS |p~_xy| hand-set 0.106085 m, tuned 0.0805319 m (0.759124 x); cost 0.116051 -> 0.0905472; own gains RMS 0.106085 m, cost 0.116051
# poly-mu05-heading: RMS |p~_xy| hand-set 0.0780674 m, tuned 0.0643127 m (0.82381 x); cost 0.0880352 -> 0.0744927; own gains RMS 0.0780674 m, cost 0.0880352
# sine-mu06-04: RMS |p~_xy| hand-set 0.150271 m, tuned 0.11121 m (0.74006 x); cost 0.160107 -> 0.121249; own gains RMS 0.150271 m, cost 0.160107
# yard-mu06: RMS |p~_xy| hand-set 0.130327 m, tuned 0.0958572 m (0.735511 x); cost 0.134505 -> 0.100107; own gains RMS 0.130327 m, cost 0.134505
# controllers.dfl.Kp[0][0]: 27 -> 35.2278 in [2.7, 270] (log)
# controllers.dfl.Kp[1][1]: 27 -> 38.4066 in [2.7, 270] (log)
# controllers.dfl.Kv[0][0]: 27 -> 26.7351 in [2.7, 270] (log)
# controllers.dfl.Kv[1][1]: 27 -> 31.2412 in [2.7, 270] (log)
# controllers.dfl.Ka[0][0]: 9 -> 6.9888 in [0.9, 90] (log)
# controllers.dfl.Ka[1][1]: 9 -> 9.21307 in [0.9, 90] (log)
controllers:
  dfl:
    Kp: [35.22781317732304, 38.406599478769806]
    Kv: [26.735127785765975, 31.241245713350395]
    Ka: [6.988799567204912, 9.213068603965365]
    vx_min_mps: 0.05
