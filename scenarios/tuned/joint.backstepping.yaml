# command: skid-sim tune scenarios/atrv2-poly.yaml scenarios/atrv2-sine.yaml scenarios/atrv2-yard-ice.yaml out/tune-joint/training/poly-fast-mu05.yaml out/tune-joint/training/poly-fr015.yaml out/tune-joint/training/poly-heavy-ahead-fr019.yaml out/tune-joint/training/poly-heavy-right-fr019.yaml out/tune-joint/training/poly-mu04.yaml out/tune-joint/training/poly-mu05-heading.yaml out/tune-joint/training/poly-mu055-light-offset.yaml out/tune-joint/training/poly-mu07-offset.yaml out/tune-joint/training/poly-mu11-offset.yaml out/tune-joint/training/poly-mu115-heavy.yaml out/tune-joint/training/sine-mu06-04.yaml out/tune-joint/training/yard-mu06.yaml --controller backstepping --mode firmware --evals 200 --seed 1 --quiet --joint ratio-mean --out scenarios/tuned/joint.backstepping.yaml
# cost: mean ratio to each scenario's own gains, none above 1 over the scenarios; hand-set 1, tuned 0.944577 (200 evaluations, 120 in the global stage)
# atrv2-poly: RMS |p~_xy| hand-set 0.0118564 m, tuned 0.0118224 m (0.997132 x); cost 0.0196624 -> 0.0194901; own gains RMS 0.0118564 m, cost 0.0196624
# atrv2-sine: RMS |p~_xy| hand-set 0.0824628 m, tuned 0.0752716 m (0.912795 x); cost 0.0895902 -> 0.0824061; own gains RMS 0.0824628 m, cost 0.0895902
# atrv2-yard-ice: RMS |p~_xy| hand-set 0.0329924 m, tuned 0.0327898 m (0.993859 x); cost 0.0382008 -> 0.0379966; own gains RMS 0.0329924 m, cost 0.0382008
# poly-fast-mu05: RMS |p~_xy| hand-set 0.0161889 m, tuned 0.0140302 m (0.866655 x); cost 0.0255968 -> 0.0235123; own gains RMS 0.0161889 m, cost 0.0255968
# poly-fr015: RMS |p~_xy| hand-set 0.0706298 m, tuned 0.0618355 m (0.875488 x); cost 0.0779594 -> 0.0691482; own gains RMS 0.0706298 m, cost 0.0779594
# poly-heavy-ahead-fr019: RMS |p~_xy| hand-set 0.173405 m, tuned 0.154226 m (0.889397 x); cost 0.184433 -> 0.165487; own gains RMS 0.173405 m, cost 0.184433
# poly-heavy-right-fr019: RMS |p~_xy| hand-set 0.189346 m, tuned 0.16937 m (0.894498 x); cost 0.202105 -> 0.182337; own gains RMS 0.189346 m, cost 0.202105
# poly-mu04: RMS |p~_xy| hand-set 0.0118481 m, tuned 0.0118153 m (0.99723 x); cost 0.0189144 -> 0.0188709; own gains RMS 0.0118481 m, cost 0.0189144
# poly-mu05-heading: RMS |p~_xy| hand-set 0.0123338 m, tuned 0.0123228 m (0.99911 x); cost 0.0226174 -> 0.0226099; own gains RMS 0.0123338 m, cost 0.0226174
# poly-mu055-light-offset: RMS |p~_xy| hand-set 0.096641 m, tuned 0.0862369 m (0.892343 x); cost 0.108572 -> 0.0983229; own gains RMS 0.096641 m, cost 0.108572
# poly-mu07-offset: RMS |p~_xy| hand-set 0.0805779 m, tuned 0.0803635 m (0.99734 x); cost 0.0937569 -> 0.0934948; own gains RMS 0.0805779 m, cost 0.0937569
# poly-mu11-offset: RMS |p~_xy| hand-set 0.0759905 m, tuned 0.0736112 m (0.968688 x); cost 0.0880166 -> 0.0857347; own gains RMS 0.0759905 m, cost 0.0880166
# poly-mu115-heavy: RMS |p~_xy| hand-set 0.181875 m, tuned 0.15552 m (0.855088 x); cost 0.202887 -> 0.176324; own gains RMS 0.181875 m, cost 0.202887
# sine-mu06-04: RMS |p~_xy| hand-set 0.0826577 m, tuned 0.075492 m (0.913309 x); cost 0.0891151 -> 0.0819491; own gains RMS 0.0826577 m, cost 0.0891151
# yard-mu06: RMS |p~_xy| hand-set 0.0326197 m, tuned 0.0324232 m (0.993977 x); cost 0.0400806 -> 0.0398819; own gains RMS 0.0326197 m, cost 0.0400806
# controllers.backstepping.k1: 3 -> 2.96788 in [0.3, 30] (log)
# controllers.backstepping.k2: 15.8 -> 15.8117 in [1.58, 158] (log)
# controllers.backstepping.k3: 7.95 -> 7.89908 in [0.795, 79.5] (log)
# controllers.backstepping.k4: 1 -> 1.3575 in [0.1, 10] (log)
# controllers.backstepping.k6: 5 -> 5.0583 in [0.5, 50] (log)
# gate: the result was worse than the hand-set gains on 16 of the 1000 gate draws (tools/tune-joint):
# this file holds the hand-set gains of scenarios/atrv2-poly.yaml
controllers:
  backstepping: {k1: 3, k2: 15.8, k3: 7.95, k4: 1, k5: 0.0005, k6: 5, k7: 4.05}
