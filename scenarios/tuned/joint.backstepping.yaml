# command: skid-sim tune scenarios/atrv2-poly.yaml scenarios/atrv2-sine.yaml scenarios/atrv2-yard-ice.yaml out/tune-joint/training/poly-fast-mu05.yaml out/tune-joint/training/poly-fr015.yaml out/tune-joint/training/poly-heavy-ahead-fr019.yaml out/tune-joint/training/poly-heavy-right-fr019.yaml out/tune-joint/training/poly-mu04.yaml out/tune-joint/training/poly-mu05-heading.yaml out/tune-joint/training/poly-mu055-light-offset.yaml out/tune-joint/training/poly-mu07-offset.yaml out/tune-joint/training/poly-mu11-offset.yaml out/tune-joint/training/poly-mu115-heavy.yaml out/tune-joint/training/poly-mu117-heavy-offset.yaml out/tune-joint/training/sine-mu06-04.yaml out/tune-joint/training/yard-mu06.yaml --controller backstepping --mode firmware --evals 400 --seed 1 --quiet --joint ratio-mean --out scenarios/tuned/joint.backstepping.yaml
# cost: mean ratio to each scenario's own gains, none above 1 over the scenarios; hand-set 1, tuned 0.947185 (400 evaluations, 241 in the global stage)
# atrv2-poly: RMS |p~_xy| hand-set 0.0118564 m, tuned 0.0118397 m (0.998591 x); cost 0.0196624 -> 0.0195336; own gains RMS 0.0118564 m, cost 0.0196624
# atrv2-sine: RMS |p~_xy| hand-set 0.0824628 m, tuned 0.0764527 m (0.927116 x); cost 0.0895902 -> 0.0835758; own gains RMS 0.0824628 m, cost 0.0895902
# atrv2-yard-ice: RMS |p~_xy| hand-set 0.0329924 m, tuned 0.0324208 m (0.982675 x); cost 0.0382008 -> 0.0376295; own gains RMS 0.0329924 m, cost 0.0382008
# poly-fast-mu05: RMS |p~_xy| hand-set 0.0161889 m, tuned 0.0144598 m (0.893192 x); cost 0.0255968 -> 0.0239323; own gains RMS 0.0161889 m, cost 0.0255968
# poly-fr015: RMS |p~_xy| hand-set 0.0706298 m, tuned 0.0637452 m (0.902526 x); cost 0.0779594 -> 0.0710654; own gains RMS 0.0706298 m, cost 0.0779594
# poly-heavy-ahead-fr019: RMS |p~_xy| hand-set 0.173405 m, tuned 0.158547 m (0.914315 x); cost 0.184433 -> 0.169855; own gains RMS 0.173405 m, cost 0.184433
# poly-heavy-right-fr019: RMS |p~_xy| hand-set 0.189346 m, tuned 0.174194 m (0.919974 x); cost 0.202105 -> 0.187141; own gains RMS 0.189346 m, cost 0.202105
# poly-mu04: RMS |p~_xy| hand-set 0.0118481 m, tuned 0.0118292 m (0.998402 x); cost 0.0189144 -> 0.0188902; own gains RMS 0.0118481 m, cost 0.0189144
# poly-mu05-heading: RMS |p~_xy| hand-set 0.0123338 m, tuned 0.0122818 m (0.995786 x); cost 0.0226174 -> 0.0225735; own gains RMS 0.0123338 m, cost 0.0226174
# poly-mu055-light-offset: RMS |p~_xy| hand-set 0.096641 m, tuned 0.088487 m (0.915626 x); cost 0.108572 -> 0.100534; own gains RMS 0.096641 m, cost 0.108572
# poly-mu07-offset: RMS |p~_xy| hand-set 0.0805779 m, tuned 0.0804589 m (0.998523 x); cost 0.0937569 -> 0.0936343; own gains RMS 0.0805779 m, cost 0.0937569
# poly-mu11-offset: RMS |p~_xy| hand-set 0.0759905 m, tuned 0.0748716 m (0.985275 x); cost 0.0880166 -> 0.0870673; own gains RMS 0.0759905 m, cost 0.0880166
# poly-mu115-heavy: RMS |p~_xy| hand-set 0.181875 m, tuned 0.159608 m (0.877568 x); cost 0.202887 -> 0.180428; own gains RMS 0.181875 m, cost 0.202887
# poly-mu117-heavy-offset: RMS |p~_xy| hand-set 1.05404 m, tuned 0.871385 m (0.826711 x); cost 1.07851 -> 0.896642; own gains RMS 1.05404 m, cost 1.07851
# sine-mu06-04: RMS |p~_xy| hand-set 0.0826577 m, tuned 0.0766625 m (0.927469 x); cost 0.0891151 -> 0.0831227; own gains RMS 0.0826577 m, cost 0.0891151
# yard-mu06: RMS |p~_xy| hand-set 0.0326197 m, tuned 0.0320565 m (0.982734 x); cost 0.0400806 -> 0.0395216; own gains RMS 0.0326197 m, cost 0.0400806
# controllers.backstepping.k1: 3 -> 2.99323 in [0.3, 30] (log)
# controllers.backstepping.k2: 15.8 -> 16.1287 in [1.58, 158] (log)
# controllers.backstepping.k3: 7.95 -> 7.9382 in [0.795, 79.5] (log)
# controllers.backstepping.k4: 1 -> 1.25717 in [0.1, 10] (log)
# controllers.backstepping.k6: 5 -> 4.94803 in [0.5, 50] (log)
# gate: the result was worse than the hand-set gains on 18 of the 1000 gate draws (tools/tune-joint):
# this file holds the hand-set gains of scenarios/atrv2-poly.yaml
controllers:
  backstepping: {k1: 3, k2: 15.8, k3: 7.95, k4: 1, k5: 0.0005, k6: 5, k7: 4.05}
