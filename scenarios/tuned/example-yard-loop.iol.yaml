# command: skid-sim tune scenarios/example-yard-loop.yaml --controller iol --mode firmware --evals 150 --seed 1 --quiet --out scenarios/tuned/example-yard-loop.iol.yaml
# cost: mean over the scenarios; hand-set 0.164369, tuned 0.0616456 (150 evaluations, 98 in the global stage)
# yard-loop: RMS |p~_xy| hand-set 0.151309 m, tuned 0.0527271 m (0.348472 x); cost 0.164369 -> 0.0616456
# controllers.iol.Kp[0][0]: 40 -> 4.08162 in [4, 400] (log)
# controllers.iol.Kp[1][1]: 40 -> 6.02928 in [4, 400] (log)
# controllers.iol.Kp[2][2]: 40 -> 5.27508 in [4, 400] (log)
# controllers.iol.K0[0][0]: 40 -> 30.6563 in [4, 400] (log)
# controllers.iol.K0[1][1]: 40 -> 23.463 in [4, 400] (log)
# controllers.iol.k12: -10 -> 82.7915 in [-100, 100]
# controllers.iol.alpha1: 2 -> 0.485553 in [0.2, 20] (log)
controllers:
  iol:
    Kp: [4.081620839138388, 6.029278573593967, 5.275084251606643]
    K0: [30.656258051835234, 23.46302764557015]
    k11: 100
    k12: 82.79153288984182
    k22: 100
    alpha1: 0.48555288218982096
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
