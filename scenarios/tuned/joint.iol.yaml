# command: skid-sim tune scenarios/atrv2-poly.yaml scenarios/atrv2-sine.yaml scenarios/atrv2-yard-ice.yaml out/tune-joint/training/poly-fast-mu05.yaml out/tune-joint/training/poly-fr015.yaml out/tune-joint/training/poly-mu04.yaml out/tune-joint/training/poly-mu05-heading.yaml out/tune-joint/training/sine-mu06-04.yaml out/tune-joint/training/yard-mu06.yaml --controller iol --mode firmware --evals 200 --seed 1 --quiet --joint ratio-mean --only-boxes --box controllers.iol.gamma_fr=1e-8:1e-3 --box controllers.iol.gamma_mu=1e-8:1e-3 --out scenarios/tuned/joint.iol.yaml
# cost: mean ratio to each scenario's own gains, none above 1 over the scenarios; hand-set 1, tuned 0.673483 (200 evaluations, 121 in the global stage)
# atrv2-poly: RMS |p~_xy| hand-set 0.0716915 m, tuned 0.0708088 m (0.987687 x); cost 0.0783874 -> 0.0775053; own gains RMS 0.0716915 m, cost 0.0783874
# atrv2-sine: RMS |p~_xy| hand-set 0.0865451 m, tuned 0.0872408 m (1.00804 x); cost 0.0980066 -> 0.0977957; own gains RMS 0.0865451 m, cost 0.0980066
# atrv2-yard-ice: RMS |p~_xy| hand-set 0.124582 m, tuned 0.124094 m (0.996083 x); cost 0.12824 -> 0.127734; own gains RMS 0.124582 m, cost 0.12824
# poly-fast-mu05: RMS |p~_xy| hand-set 0.296042 m, tuned 0.236443 m (0.798681 x); cost 0.310466 -> 0.249141; own gains RMS 0.296042 m, cost 0.310466
# poly-fr015: RMS |p~_xy| hand-set 0.276269 m, tuned 0.242353 m (0.877235 x); cost 0.283891 -> 0.249656; own gains RMS 0.276269 m, cost 0.283891
# poly-mu04: RMS |p~_xy| hand-set 2.1466 m, tuned 0.286635 m (0.13353 x); cost 2.16159 -> 0.298666; own gains RMS 2.1466 m, cost 2.16159
# poly-mu05-heading: RMS |p~_xy| hand-set 1.3749 m, tuned 0.279964 m (0.203625 x); cost 1.38845 -> 0.292252; own gains RMS 1.3749 m, cost 1.38845
# sine-mu06-04: RMS |p~_xy| hand-set 0.134079 m, tuned 0.0596686 m (0.445025 x); cost 0.147343 -> 0.0700054; own gains RMS 0.134079 m, cost 0.147343
# yard-mu06: RMS |p~_xy| hand-set 0.433839 m, tuned 0.24682 m (0.568922 x); cost 0.438248 -> 0.25113; own gains RMS 0.433839 m, cost 0.438248
# controllers.iol.gamma_fr: 0 -> 6.34246e-08 in [1e-08, 0.001] (log)
# controllers.iol.gamma_mu: 0 -> 2.09637e-07 in [1e-08, 0.001] (log)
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
    gamma_fr: 6.342456825704386e-08
    gamma_mu: 2.0963737327213008e-07
    fr_min: 0.005
    fr_max: 1
    mu_min: 0.05
    mu_max: 3
