# command: skid-sim tune scenarios/atrv2-poly.yaml --controller dfl --mode firmware --evals 100 --seed 1 --quiet --out scenarios/tuned/atrv2-poly.dfl.yaml
# cost: mean over the scenarios; hand-set 0.0204731, tuned 0.0184209 (100 evaluations, 60 in the global stage)
# atrv2-poly: RMS |p~_xy| hand-set 0.0139036 m, tuned 0.0116115 m (0.835144 x); cost 0.0204731 -> 0.0184209
# controllers.dfl.Kp[0][0]: 27 -> 23.2673 in [2.7, 270] (log)
# controllers.dfl.Kp[1][1]: 27 -> 270 in [2.7, 270] (log)
# controllers.dfl.Kv[0][0]: 27 -> 40.6123 in [2.7, 270] (log)
# controllers.dfl.Kv[1][1]: 27 -> 112.893 in [2.7, 270] (log)
# controllers.dfl.Ka[0][0]: 9 -> 13.511 in [0.9, 90] (log)
# controllers.dfl.Ka[1][1]: 9 -> 14.9477 in [0.9, 90] (log)
controllers:
  dfl:
    Kp: [23.267267047835357, 270]
    Kv: [40.61225458411879, 112.89292906419767]
    Ka: [13.511042353908472, 14.947722810334263]
    vx_min_mps: 0.05
