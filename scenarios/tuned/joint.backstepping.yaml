# command: skid-sim tune scenarios/atrv2-poly.yaml scenarios/atrv2-sine.yaml scenarios/atrv2-yard-ice.yaml out/tune-joint/training/poly-fast-mu05.yaml out/tune-joint/training/poly-mu04.yaml out/tune-joint/training/poly-mu05-heading.yaml out/tune-joint/training/sine-mu06-04.yaml out/tune-joint/training/yard-mu06.yaml --controller backstepping --mode firmware --evals 200 --seed 1 --joint ratio --quiet --out scenarios/tuned/joint.backstepping.yaml
# cost: largest ratio to each scenario's own gains over the scenarios; hand-set 1, tuned 0.923096 (200 evaluations, 123 in the global stage)
# atrv2-poly: RMS |p~_xy| hand-set 0.0118564 m, tuned 0.00965334 m (0.81419 x); cost 0.0196624 -> 0.017806; own gains RMS 0.0118564 m, cost 0.0196624
# atrv2-sine: RMS |p~_xy| hand-set 0.0824628 m, tuned 0.0445845 m (0.540662 x); cost 0.0895902 -> 0.0564587; own gains RMS 0.0824628 m, cost 0.0895902
# atrv2-yard-ice: RMS |p~_xy| hand-set 0.0329924 m, tuned 0.0243482 m (0.737995 x); cost 0.0382008 -> 0.0295083; own gains RMS 0.0329924 m, cost 0.0382008
# poly-fast-mu05: RMS |p~_xy| hand-set 0.0161889 m, tuned 0.0102394 m (0.632499 x); cost 0.0255968 -> 0.0211698; own gains RMS 0.0161889 m, cost 0.0255968
# poly-mu04: RMS |p~_xy| hand-set 0.0118481 m, tuned 0.0096437 m (0.813945 x); cost 0.0189144 -> 0.0170626; own gains RMS 0.0118481 m, cost 0.0189144
# poly-mu05-heading: RMS |p~_xy| hand-set 0.0123338 m, tuned 0.0103028 m (0.835327 x); cost 0.0226174 -> 0.020878; own gains RMS 0.0123338 m, cost 0.0226174
# sine-mu06-04: RMS |p~_xy| hand-set 0.0826577 m, tuned 0.0448568 m (0.542681 x); cost 0.0891151 -> 0.0560528; own gains RMS 0.0826577 m, cost 0.0891151
# yard-mu06: RMS |p~_xy| hand-set 0.0326197 m, tuned 0.024039 m (0.736949 x); cost 0.0400806 -> 0.0315329; own gains RMS 0.0326197 m, cost 0.0400806
# controllers.backstepping.k1: 3 -> 8.85762 in [0.3, 30] (log)
# controllers.backstepping.k2: 15.8 -> 36.0508 in [1.58, 158] (log)
# controllers.backstepping.k3: 7.95 -> 12.6054 in [0.795, 79.5] (log)
# controllers.backstepping.k4: 1 -> 7.55155 in [0.1, 10] (log)
# controllers.backstepping.k6: 5 -> 4.57944 in [0.5, 50] (log)
controllers:
  backstepping:
    k1: 8.857624159947157
    k2: 36.05076368221645
    k3: 12.60539275640664
    k4: 7.551554649221395
    k5: 5.0e-04
    k6: 4.579436970940977
    k7: 4.05
    fr_min: 0.005
    fr_max: 1
    mu_min: 0.05
    mu_max: 3
