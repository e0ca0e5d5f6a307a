# command: skid-sim tune scenarios/atrv2-poly.yaml scenarios/atrv2-sine.yaml scenarios/atrv2-yard-ice.yaml out/tune-joint/training/poly-fast-mu05.yaml out/tune-joint/training/poly-fr015.yaml out/tune-joint/training/poly-heavy-ahead-fr019.yaml out/tune-joint/training/poly-heavy-right-fr019.yaml out/tune-joint/training/poly-mu04.yaml out/tune-joint/training/poly-mu05-heading.yaml out/tune-joint/training/poly-mu055-light-offset.yaml out/tune-joint/training/poly-mu07-offset.yaml out/tune-joint/training/poly-mu11-offset.yaml out/tune-joint/training/poly-mu115-heavy.yaml out/tune-joint/training/poly-mu117-heavy-offset.yaml out/tune-joint/training/sine-mu06-04.yaml out/tune-joint/training/yard-mu06.yaml --controller iol --mode firmware --evals 400 --seed 1 --quiet --joint ratio-mean --start scenarios/gains/iol-paper-40.yaml --out scenarios/tuned/joint.iol.yaml
# cost: mean ratio to each scenario's own gains, none above 1 over the scenarios; hand-set 1, tuned 0.24861 (400 evaluations, 241 in the global stage)
# start: scenarios/gains/iol-paper-40.yaml, cost 1.2851
# atrv2-poly: RMS |p~_xy| hand-set 0.0716915 m, tuned 0.00920853 m (0.128447 x); cost 0.0783874 -> 0.0190838; own gains RMS 0.0716915 m, cost 0.0783874
# atrv2-sine: RMS |p~_xy| hand-set 0.0865451 m, tuned 0.0609613 m (0.704388 x); cost 0.0980066 -> 0.0880441; own gains RMS 0.0865451 m, cost 0.0980066
# atrv2-yard-ice: RMS |p~_xy| hand-set 0.124582 m, tuned 0.0537044 m (0.431078 x); cost 0.12824 -> 0.0595608; own gains RMS 0.124582 m, cost 0.12824
# poly-fast-mu05: RMS |p~_xy| hand-set 0.296042 m, tuned 0.0372015 m (0.125663 x); cost 0.310466 -> 0.0514278; own gains RMS 0.296042 m, cost 0.310466
# poly-fr015: RMS |p~_xy| hand-set 0.276269 m, tuned 0.0160323 m (0.0580316 x); cost 0.283891 -> 0.0268111; own gains RMS 0.276269 m, cost 0.283891
# poly-heavy-ahead-fr019: RMS |p~_xy| hand-set 0.245895 m, tuned 0.0541016 m (0.220019 x); cost 0.257042 -> 0.0652924; own gains RMS 0.245895 m, cost 0.257042
# poly-heavy-right-fr019: RMS |p~_xy| hand-set 0.645612 m, tuned 0.0768994 m (0.119111 x); cost 0.653482 -> 0.0881493; own gains RMS 0.645612 m, cost 0.653482
# poly-mu04: RMS |p~_xy| hand-set 2.1466 m, tuned 0.0387508 m (0.0180522 x); cost 2.16159 -> 0.0506372; own gains RMS 2.1466 m, cost 2.16159
# poly-mu05-heading: RMS |p~_xy| hand-set 1.3749 m, tuned 0.0352712 m (0.0256537 x); cost 1.38845 -> 0.0472339; own gains RMS 1.3749 m, cost 1.38845
# poly-mu055-light-offset: RMS |p~_xy| hand-set 1.47782 m, tuned 0.0615451 m (0.0416459 x); cost 1.49116 -> 0.0726596; own gains RMS 1.47782 m, cost 1.49116
# poly-mu07-offset: RMS |p~_xy| hand-set 0.664601 m, tuned 0.0961191 m (0.144627 x); cost 0.679445 -> 0.106445; own gains RMS 0.664601 m, cost 0.679445
# poly-mu11-offset: RMS |p~_xy| hand-set 0.659269 m, tuned 0.081499 m (0.12362 x); cost 0.673154 -> 0.0916444; own gains RMS 0.659269 m, cost 0.673154
# poly-mu115-heavy: RMS |p~_xy| hand-set 2.24652 m, tuned 0.0739718 m (0.0329273 x); cost 2.25607 -> 0.0892738; own gains RMS 2.24652 m, cost 2.25607
# poly-mu117-heavy-offset: RMS |p~_xy| hand-set 1.29819 m, tuned 0.641733 m (0.494328 x); cost 1.3191 -> 0.664329; own gains RMS 1.29819 m, cost 1.3191
# sine-mu06-04: RMS |p~_xy| hand-set 0.134079 m, tuned 0.0422727 m (0.315282 x); cost 0.147343 -> 0.0712104; own gains RMS 0.134079 m, cost 0.147343
# yard-mu06: RMS |p~_xy| hand-set 0.433839 m, tuned 0.12438 m (0.286695 x); cost 0.438248 -> 0.130182; own gains RMS 0.433839 m, cost 0.438248
# controllers.iol.Kp[0][0]: 4 -> 32.4933 in [0.4, 400] (log); start 40
# controllers.iol.Kp[1][1]: 4 -> 47.738 in [0.4, 400] (log); start 40
# controllers.iol.Kp[2][2]: 4 -> 1.92349 in [0.4, 400] (log); start 40
# controllers.iol.K0[0][0]: 15 -> 4.77099 in [1.5, 400] (log); start 40
# controllers.iol.K0[1][1]: 15 -> 31.4011 in [1.5, 400] (log); start 40
# controllers.iol.k12: -10 -> 8.95883 in [-100, 100]; start -10
# controllers.iol.alpha1: 2 -> 0.468274 in [0.2, 20] (log); start 2
# controllers.iol.k_lateral: 0 -> 3.72332 in [0, 10]; start 0
controllers:
  iol:
    Kp: [32.49329607406746, 47.73798733903491, 1.923490994953468]
    K0: [4.770993986146036, 31.401107261534854]
    k11: 100
    k12: 8.958829250537192
    k22: 100
    alpha1: 0.46827385531586896
    alpha2: 0
    det_min: 1.0e-09
    k_lateral: 3.7233153292973635
    kinematics: paper
    correction_limit_mps: 1
    correction_limit_radps: 1
    gamma_fr: 0
    gamma_mu: 0
    fr_min: 0.005
    fr_max: 1
    mu_min: 0.05
    mu_max: 3
