# command: skid-sim tune scenarios/atrv2-poly.yaml scenarios/atrv2-sine.yaml scenarios/atrv2-yard-ice.yaml out/tune-joint/training/poly-fast-mu05.yaml out/tune-joint/training/poly-mu04.yaml out/tune-joint/training/poly-mu05-heading.yaml out/tune-joint/training/sine-mu06-04.yaml out/tune-joint/training/yard-mu06.yaml --controller dfl --mode firmware --evals 200 --seed 1 --joint ratio --quiet --out scenarios/tuned/joint.dfl.yaml
# cost: largest ratio to each scenario's own gains over the scenarios; hand-set 1, tuned 0.927868 (200 evaluations, 120 in the global stage)
# atrv2-poly: RMS |p~_xy| hand-set 0.0139036 m, tuned 0.01226 m (0.881785 x); cost 0.0204731 -> 0.0188794; own gains RMS 0.0139036 m, cost 0.0204731
# atrv2-sine: RMS |p~_xy| hand-set 0.131616 m, tuned 0.103694 m (0.787854 x); cost 0.140192 -> 0.112442; own gains RMS 0.131616 m, cost 0.140192
# atrv2-yard-ice: RMS |p~_xy| hand-set 0.0304294 m, tuned 0.0260654 m (0.856585 x); cost 0.0332842 -> 0.0289349; own gains RMS 0.0304294 m, cost 0.0332842
# poly-fast-mu05: RMS |p~_xy| hand-set 0.177785 m, tuned 0.155551 m (0.874941 x); cost 0.188229 -> 0.166333; own gains RMS 0.177785 m, cost 0.188229
# poly-mu04: RMS |p~_xy| hand-set 0.106085 m, tuned 0.0916792 m (0.864203 x); cost 0.116051 -> 0.101682; own gains RMS 0.106085 m, cost 0.116051
# poly-mu05-heading: RMS |p~_xy| hand-set 0.0780674 m, tuned 0.0716012 m (0.917172 x); cost 0.0880352 -> 0.081685; own gains RMS 0.0780674 m, cost 0.0880352
# sine-mu06-04: RMS |p~_xy| hand-set 0.150271 m, tuned 0.123654 m (0.822874 x); cost 0.160107 -> 0.133618; own gains RMS 0.150271 m, cost 0.160107
# yard-mu06: RMS |p~_xy| hand-set 0.130327 m, tuned 0.108684 m (0.833929 x); cost 0.134505 -> 0.112898; own gains RMS 0.130327 m, cost 0.134505
# controllers.dfl.Kp[0][0]: 27 -> 31.7528 in [2.7, 270] (log)
# controllers.dfl.Kp[1][1]: 27 -> 32.9036 in [2.7, 270] (log)
# controllers.dfl.Kv[0][0]: 27 -> 26.3595 in [2.7, 270] (log)
# controllers.dfl.Kv[1][1]: 27 -> 28.3953 in [2.7, 270] (log)
# controllers.dfl.Ka[0][0]: 9 -> 7.13769 in [0.9, 90] (log)
# controllers.dfl.Ka[1][1]: 9 -> 9.15581 in [0.9, 90] (log)
controllers:
  dfl:
    Kp: [31.752839595164513, 32.903579938236895]
    Kv: [26.359472696344977, 28.39527060454772]
    Ka: [7.137693927533013, 9.155813915736989]
    vx_min_mps: 0.05
