# command: skid-sim tune scenarios/atrv2-poly.yaml scenarios/atrv2-sine.yaml scenarios/atrv2-yard-ice.yaml out/tune-joint/training/poly-fast-mu05.yaml out/tune-joint/training/poly-fr015.yaml out/tune-joint/training/poly-heavy-ahead-fr019.yaml out/tune-joint/training/poly-heavy-right-fr019.yaml out/tune-joint/training/poly-mu04.yaml out/tune-joint/training/poly-mu05-heading.yaml out/tune-joint/training/poly-mu055-light-offset.yaml out/tune-joint/training/poly-mu07-offset.yaml out/tune-joint/training/poly-mu11-offset.yaml out/tune-joint/training/poly-mu115-heavy.yaml out/tune-joint/training/poly-mu117-heavy-offset.yaml out/tune-joint/training/sine-mu06-04.yaml out/tune-joint/training/yard-mu06.yaml --controller iol --mode firmware --evals 200 --seed 1 --quiet --joint ratio-mean --start scenarios/gains/iol-paper-40.yaml --out scenarios/tuned/joint.iol.yaml
# cost: mean ratio to each scenario's own gains, none above 1 over the scenarios; hand-set 1, tuned 0.513393 (200 evaluations, 136 in the global stage)
# start: scenarios/gains/iol-paper-40.yaml, cost 1.2851
# atrv2-poly: RMS |p~_xy| hand-set 0.0716915 m, tuned 0.0254384 m (0.354831 x); cost 0.0783874 -> 0.0323782; own gains RMS 0.0716915 m, cost 0.0783874
# atrv2-sine: RMS |p~_xy| hand-set 0.0865451 m, tuned 0.0860128 m (0.993849 x); cost 0.0980066 -> 0.0972163; own gains RMS 0.0865451 m, cost 0.0980066
# atrv2-yard-ice: RMS |p~_xy| hand-set 0.124582 m, tuned 0.109921 m (0.882321 x); cost 0.12824 -> 0.113942; own gains RMS 0.124582 m, cost 0.12824
# poly-fast-mu05: RMS |p~_xy| hand-set 0.296042 m, tuned 0.104986 m (0.354633 x); cost 0.310466 -> 0.117279; own gains RMS 0.296042 m, cost 0.310466
# poly-fr015: RMS |p~_xy| hand-set 0.276269 m, tuned 0.104127 m (0.376903 x); cost 0.283891 -> 0.111668; own gains RMS 0.276269 m, cost 0.283891
# poly-heavy-ahead-fr019: RMS |p~_xy| hand-set 0.245895 m, tuned 0.1265 m (0.514449 x); cost 0.257042 -> 0.139396; own gains RMS 0.245895 m, cost 0.257042
# poly-heavy-right-fr019: RMS |p~_xy| hand-set 0.645612 m, tuned 0.305724 m (0.473541 x); cost 0.653482 -> 0.313686; own gains RMS 0.645612 m, cost 0.653482
# poly-mu04: RMS |p~_xy| hand-set 2.1466 m, tuned 0.485317 m (0.226086 x); cost 2.16159 -> 0.498061; own gains RMS 2.1466 m, cost 2.16159
# poly-mu05-heading: RMS |p~_xy| hand-set 1.3749 m, tuned 0.362237 m (0.263465 x); cost 1.38845 -> 0.37516; own gains RMS 1.3749 m, cost 1.38845
# poly-mu055-light-offset: RMS |p~_xy| hand-set 1.47782 m, tuned 0.423866 m (0.286819 x); cost 1.49116 -> 0.437714; own gains RMS 1.47782 m, cost 1.49116
# poly-mu07-offset: RMS |p~_xy| hand-set 0.664601 m, tuned 0.336665 m (0.506567 x); cost 0.679445 -> 0.350192; own gains RMS 0.664601 m, cost 0.679445
# poly-mu11-offset: RMS |p~_xy| hand-set 0.659269 m, tuned 0.314263 m (0.476683 x); cost 0.673154 -> 0.326053; own gains RMS 0.659269 m, cost 0.673154
# poly-mu115-heavy: RMS |p~_xy| hand-set 2.24652 m, tuned 0.670947 m (0.298661 x); cost 2.25607 -> 0.680677; own gains RMS 2.24652 m, cost 2.25607
# poly-mu117-heavy-offset: RMS |p~_xy| hand-set 1.29819 m, tuned 1.24212 m (0.956808 x); cost 1.3191 -> 1.26526; own gains RMS 1.29819 m, cost 1.3191
# sine-mu06-04: RMS |p~_xy| hand-set 0.134079 m, tuned 0.0548517 m (0.409099 x); cost 0.147343 -> 0.0672643; own gains RMS 0.134079 m, cost 0.147343
# yard-mu06: RMS |p~_xy| hand-set 0.433839 m, tuned 0.265505 m (0.61199 x); cost 0.438248 -> 0.269972; own gains RMS 0.433839 m, cost 0.438248
# controllers.iol.Kp[0][0]: 4 -> 4.89553 in [0.4, 400] (log); start 40
# controllers.iol.Kp[1][1]: 4 -> 3.0124 in [0.4, 400] (log); start 40
# controllers.iol.Kp[2][2]: 4 -> 5.86921 in [0.4, 400] (log); start 40
# controllers.iol.K0[0][0]: 15 -> 15.9385 in [1.5, 400] (log); start 40
# controllers.iol.K0[1][1]: 15 -> 18.5909 in [1.5, 400] (log); start 40
# controllers.iol.k12: -10 -> -9.4093 in [-100, 100]; start -10
# controllers.iol.alpha1: 2 -> 1.89961 in [0.2, 20] (log); start 2
# controllers.iol.k_lateral: 0 -> 0.2409 in [0, 10]; start 0
# gate: the result was worse than the hand-set gains on 2 of the 1000 gate draws (tools/tune-joint):
# this file holds the hand-set gains of scenarios/atrv2-poly.yaml
controllers:
  iol: {Kp: [4, 4, 4], K0: [15, 15], alpha1: 2, alpha2: 0, k11: 100, k12: -10, k22: 100, kinematics: paper}
