# The paper's IOL gains Kp = K0 = 40 I with alpha = (2, 0), as paper-poly, paper-figure-eight and the yard loop carry
# them. A gains file (docs/tuning.md): `skid-sim run SCENARIO --gains` runs a scenario with them, and
# `skid-sim tune --start` starts a search from them.
controllers:
  iol: {Kp: [40, 40, 40], K0: [40, 40], alpha1: 2, alpha2: 0, k11: 100, k12: -10, k22: 100}
