# command: skid-sim tune scenarios/example-yard-loop.yaml --controller iol --mode firmware --evals 100 --seed 1 --threads 1 --quiet --out scenarios/tuned/example-yard-loop.iol.yaml
# cost: mean over the scenarios; hand-set 0.166787, tuned 0.0845105 (100 evaluations, 60 in the global stage)
# yard-loop: RMS |p~_xy| hand-set 0.151309 m, tuned 0.0727342 m (0.480699 x); cost 0.166787 -> 0.0845105
# controllers.iol.Kp[0][0]: 40 -> 151.511 in [4, 400] (log)
# controllers.iol.Kp[1][1]: 40 -> 28.5066 in [4, 400] (log)
# controllers.iol.Kp[2][2]: 40 -> 8.93941 in [4, 400] (log)
# controllers.iol.K0[0][0]: 40 -> 26.2117 in [4, 400] (log)
# controllers.iol.K0[1][1]: 40 -> 28.3033 in [4, 400] (log)
# controllers.iol.k12: -10 -> -32.7641 in [-100, 100]
# controllers.iol.alpha1: 2 -> 2.53129 in [0.2, 20] (log)
controllers:
  iol:
    Kp: [151.51128100421116, 28.50660520332487, 8.939414413979247]
    K0: [26.21170402667214, 28.30326167690484]
    k11: 100
    k12: -32.76408083321158
    k22: 100
    alpha1: 2.531290910920206
    alpha2: 0
    det_min: 1.0e-09
    kinematics: paper
    correction_limit_mps: 1
    correction_limit_radps: 1
