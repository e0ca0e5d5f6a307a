# command: skid-sim tune scenarios/atrv2-poly.yaml scenarios/atrv2-sine.yaml scenarios/atrv2-yard-ice.yaml out/tune-joint/training/poly-fast-mu05.yaml out/tune-joint/training/poly-fr015.yaml out/tune-joint/training/poly-heavy-ahead-fr019.yaml out/tune-joint/training/poly-heavy-right-fr019.yaml out/tune-joint/training/poly-mu04.yaml out/tune-joint/training/poly-mu05-heading.yaml out/tune-joint/training/poly-mu055-light-offset.yaml out/tune-joint/training/poly-mu07-offset.yaml out/tune-joint/training/poly-mu11-offset.yaml out/tune-joint/training/poly-mu115-heavy.yaml out/tune-joint/training/sine-mu06-04.yaml out/tune-joint/training/yard-mu06.yaml --controller iol --mode firmware --evals 200 --seed 1 --quiet --joint ratio-mean --start scenarios/gains/iol-paper-40.yaml --out scenarios/tuned/joint.iol.yaml
# cost: mean ratio to each scenario's own gains, none above 1 over the scenarios; hand-set 1, tuned 0.633737 (200 evaluations, 120 in the global stage)
# start: scenarios/gains/iol-paper-40.yaml, cost 1.2851
# atrv2-poly: RMS |p~_xy| hand-set 0.0716915 m, tuned 0.038679 m (0.53952 x); cost 0.0783874 -> 0.045548; own gains RMS 0.0716915 m, cost 0.0783874
# atrv2-sine: RMS |p~_xy| hand-set 0.0865451 m, tuned 0.085987 m (0.993551 x); cost 0.0980066 -> 0.0974753; own gains RMS 0.0865451 m, cost 0.0980066
# atrv2-yard-ice: RMS |p~_xy| hand-set 0.124582 m, tuned 0.116883 m (0.938201 x); cost 0.12824 -> 0.120891; own gains RMS 0.124582 m, cost 0.12824
# poly-fast-mu05: RMS |p~_xy| hand-set 0.296042 m, tuned 0.224688 m (0.758973 x); cost 0.310466 -> 0.237875; own gains RMS 0.296042 m, cost 0.310466
# poly-fr015: RMS |p~_xy| hand-set 0.276269 m, tuned 0.134435 m (0.48661 x); cost 0.283891 -> 0.141958; own gains RMS 0.276269 m, cost 0.283891
# poly-heavy-ahead-fr019: RMS |p~_xy| hand-set 0.245895 m, tuned 0.167804 m (0.682423 x); cost 0.257042 -> 0.180839; own gains RMS 0.245895 m, cost 0.257042
# poly-heavy-right-fr019: RMS |p~_xy| hand-set 0.645612 m, tuned 0.52045 m (0.806135 x); cost 0.653482 -> 0.527938; own gains RMS 0.645612 m, cost 0.653482
# poly-mu04: RMS |p~_xy| hand-set 2.1466 m, tuned 0.713219 m (0.332255 x); cost 2.16159 -> 0.726698; own gains RMS 2.1466 m, cost 2.16159
# poly-mu05-heading: RMS |p~_xy| hand-set 1.3749 m, tuned 0.435147 m (0.316494 x); cost 1.38845 -> 0.448084; own gains RMS 1.3749 m, cost 1.38845
# poly-mu055-light-offset: RMS |p~_xy| hand-set 1.47782 m, tuned 0.526087 m (0.355989 x); cost 1.49116 -> 0.539891; own gains RMS 1.47782 m, cost 1.49116
# poly-mu07-offset: RMS |p~_xy| hand-set 0.664601 m, tuned 0.62078 m (0.934065 x); cost 0.679445 -> 0.634429; own gains RMS 0.664601 m, cost 0.679445
# poly-mu11-offset: RMS |p~_xy| hand-set 0.659269 m, tuned 0.462516 m (0.701559 x); cost 0.673154 -> 0.474946; own gains RMS 0.659269 m, cost 0.673154
# poly-mu115-heavy: RMS |p~_xy| hand-set 2.24652 m, tuned 0.973874 m (0.433504 x); cost 2.25607 -> 0.983559; own gains RMS 2.24652 m, cost 2.25607
# sine-mu06-04: RMS |p~_xy| hand-set 0.134079 m, tuned 0.056373 m (0.420446 x); cost 0.147343 -> 0.0690645; own gains RMS 0.134079 m, cost 0.147343
# yard-mu06: RMS |p~_xy| hand-set 0.433839 m, tuned 0.278254 m (0.641375 x); cost 0.438248 -> 0.282716; own gains RMS 0.433839 m, cost 0.438248
# controllers.iol.Kp[0][0]: 4 -> 4.7314 in [0.4, 400] (log); start 40
# controllers.iol.Kp[1][1]: 4 -> 3.22093 in [0.4, 400] (log); start 40
# controllers.iol.Kp[2][2]: 4 -> 5.92789 in [0.4, 400] (log); start 40
# controllers.iol.K0[0][0]: 15 -> 16.5602 in [1.5, 400] (log); start 40
# controllers.iol.K0[1][1]: 15 -> 18.231 in [1.5, 400] (log); start 40
# controllers.iol.k12: -10 -> -10.2188 in [-100, 100]; start -10
# controllers.iol.alpha1: 2 -> 1.8912 in [0.2, 20] (log); start 2
# gate: the result was worse than the hand-set gains on 86 of the 1000 gate draws (tools/tune-joint):
# this file holds the hand-set gains of scenarios/atrv2-poly.yaml
controllers:
  iol: {Kp: [4, 4, 4], K0: [15, 15], alpha1: 2, alpha2: 0, k11: 100, k12: -10, k22: 100, kinematics: paper}
