# command: skid-sim tune scenarios/atrv2-poly.yaml scenarios/atrv2-sine.yaml scenarios/atrv2-yard-ice.yaml out/tune-joint/training/poly-fast-mu05.yaml out/tune-joint/training/poly-fr015.yaml out/tune-joint/training/poly-mu04.yaml out/tune-joint/training/poly-mu05-heading.yaml out/tune-joint/training/poly-mu055-light-offset.yaml out/tune-joint/training/poly-mu07-offset.yaml out/tune-joint/training/poly-mu11-offset.yaml out/tune-joint/training/poly-mu115-heavy.yaml out/tune-joint/training/sine-mu06-04.yaml out/tune-joint/training/yard-mu06.yaml --controller iol --mode firmware --evals 200 --seed 1 --quiet --joint ratio-mean --out scenarios/tuned/joint.iol.yaml
# cost: mean ratio to each scenario's own gains, none above 1 over the scenarios; hand-set 1, tuned 1 (200 evaluations, 121 in the global stage)
# atrv2-poly: RMS |p~_xy| hand-set 0.0716915 m, tuned 0.0716915 m (1 x); cost 0.0783874 -> 0.0783874; own gains RMS 0.0716915 m, cost 0.0783874
# atrv2-sine: RMS |p~_xy| hand-set 0.0865451 m, tuned 0.0865451 m (1 x); cost 0.0980066 -> 0.0980066; own gains RMS 0.0865451 m, cost 0.0980066
# atrv2-yard-ice: RMS |p~_xy| hand-set 0.124582 m, tuned 0.124582 m (1 x); cost 0.12824 -> 0.12824; own gains RMS 0.124582 m, cost 0.12824
# poly-fast-mu05: RMS |p~_xy| hand-set 0.296042 m, tuned 0.296042 m (1 x); cost 0.310466 -> 0.310466; own gains RMS 0.296042 m, cost 0.310466
# poly-fr015: RMS |p~_xy| hand-set 0.276269 m, tuned 0.276269 m (1 x); cost 0.283891 -> 0.283891; own gains RMS 0.276269 m, cost 0.283891
# poly-mu04: RMS |p~_xy| hand-set 2.1466 m, tuned 2.1466 m (1 x); cost 2.16159 -> 2.16159; own gains RMS 2.1466 m, cost 2.16159
# poly-mu05-heading: RMS |p~_xy| hand-set 1.3749 m, tuned 1.3749 m (1 x); cost 1.38845 -> 1.38845; own gains RMS 1.3749 m, cost 1.38845
# poly-mu055-light-offset: RMS |p~_xy| hand-set 1.47782 m, tuned 1.47782 m (1 x); cost 1.49116 -> 1.49116; own gains RMS 1.47782 m, cost 1.49116
# poly-mu07-offset: RMS |p~_xy| hand-set 0.664601 m, tuned 0.664601 m (1 x); cost 0.679445 -> 0.679445; own gains RMS 0.664601 m, cost 0.679445
# poly-mu11-offset: RMS |p~_xy| hand-set 0.659269 m, tuned 0.659269 m (1 x); cost 0.673154 -> 0.673154; own gains RMS 0.659269 m, cost 0.673154
# poly-mu115-heavy: RMS |p~_xy| hand-set 2.24652 m, tuned 2.24652 m (1 x); cost 2.25607 -> 2.25607; own gains RMS 2.24652 m, cost 2.25607
# sine-mu06-04: RMS |p~_xy| hand-set 0.134079 m, tuned 0.134079 m (1 x); cost 0.147343 -> 0.147343; own gains RMS 0.134079 m, cost 0.147343
# yard-mu06: RMS |p~_xy| hand-set 0.433839 m, tuned 0.433839 m (1 x); cost 0.438248 -> 0.438248; own gains RMS 0.433839 m, cost 0.438248
# controllers.iol.Kp[0][0]: 4 -> 4 in [0.4, 40] (log)
# controllers.iol.Kp[1][1]: 4 -> 4 in [0.4, 40] (log)
# controllers.iol.Kp[2][2]: 4 -> 4 in [0.4, 40] (log)
# controllers.iol.K0[0][0]: 15 -> 15 in [1.5, 150] (log)
# controllers.iol.K0[1][1]: 15 -> 15 in [1.5, 150] (log)
# controllers.iol.k12: -10 -> -10 in [-100, 100]
# controllers.iol.alpha1: 2 -> 2 in [0.2, 20] (log)
controllers:
  iol:
    Kp: [4, 4, 4]
    K0: [15, 15]
    k11: 100
    k12: -10
    k22: 100
    alpha1: 2
    alpha2: 0
    det_min: 1.0e-09
    kinematics: paper
    correction_limit_mps: 1
    correction_limit_radps: 1
    gamma_fr: 0
    gamma_mu: 0
    fr_min: 0.005
    fr_max: 1
    mu_min: 0.05
    mu_max: 3
