# DFL gains of the paper's Tables 2 and 4 (the law after Caracciolo et al. as the paper tunes it), which are also the
# built-in defaults of controllers.dfl: the paper's circles and polynomial carry them. A gains file
# (docs/tuning.md): `skid-sim run SCENARIO --gains` runs a scenario with them, and `skid-sim tune --start` starts a
# search from them.
controllers:
  dfl: {Kp: [300, 195], Kv: [100, 65], Ka: [20, 13]}
