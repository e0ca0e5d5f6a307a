# command: skid-sim tune scenarios/atrv2-poly.yaml scenarios/atrv2-sine.yaml scenarios/atrv2-yard-ice.yaml out/tune-joint/training/poly-fast-mu05.yaml out/tune-joint/training/poly-fr015.yaml out/tune-joint/training/poly-mu04.yaml out/tune-joint/training/poly-mu05-heading.yaml out/tune-joint/training/poly-mu055-light-offset.yaml out/tune-joint/training/poly-mu07-offset.yaml out/tune-joint/training/poly-mu11-offset.yaml out/tune-joint/training/poly-mu115-heavy.yaml out/tune-joint/training/sine-mu06-04.yaml out/tune-joint/training/yard-mu06.yaml --controller backstepping --mode firmware --evals 200 --seed 1 --quiet --joint ratio-mean --out scenarios/tuned/joint.backstepping.yaml
# cost: mean ratio to each scenario's own gains, none above 1 over the scenarios; hand-set 1, tuned 0.942523 (200 evaluations, 120 in the global stage)
# atrv2-poly: RMS |p~_xy| hand-set 0.0118564 m, tuned 0.0118412 m (0.998722 x); cost 0.0196624 -> 0.01949; own gains RMS 0.0118564 m, cost 0.0196624
# atrv2-sine: RMS |p~_xy| hand-set 0.0824628 m, tuned 0.0736446 m (0.893064 x); cost 0.0895902 -> 0.0807562; own gains RMS 0.0824628 m, cost 0.0895902
# atrv2-yard-ice: RMS |p~_xy| hand-set 0.0329924 m, tuned 0.0323119 m (0.979374 x); cost 0.0382008 -> 0.037516; own gains RMS 0.0329924 m, cost 0.0382008
# poly-fast-mu05: RMS |p~_xy| hand-set 0.0161889 m, tuned 0.0136045 m (0.840362 x); cost 0.0255968 -> 0.0231567; own gains RMS 0.0161889 m, cost 0.0255968
# poly-fr015: RMS |p~_xy| hand-set 0.0706298 m, tuned 0.0599699 m (0.849074 x); cost 0.0779594 -> 0.067294; own gains RMS 0.0706298 m, cost 0.0779594
# poly-mu04: RMS |p~_xy| hand-set 0.0118481 m, tuned 0.0118332 m (0.998745 x); cost 0.0189144 -> 0.0188937; own gains RMS 0.0118481 m, cost 0.0189144
# poly-mu05-heading: RMS |p~_xy| hand-set 0.0123338 m, tuned 0.0122987 m (0.997151 x); cost 0.0226174 -> 0.0225942; own gains RMS 0.0123338 m, cost 0.0226174
# poly-mu055-light-offset: RMS |p~_xy| hand-set 0.096641 m, tuned 0.084104 m (0.870273 x); cost 0.108572 -> 0.0962371; own gains RMS 0.096641 m, cost 0.108572
# poly-mu07-offset: RMS |p~_xy| hand-set 0.0805779 m, tuned 0.0803489 m (0.997158 x); cost 0.0937569 -> 0.0935196; own gains RMS 0.0805779 m, cost 0.0937569
# poly-mu11-offset: RMS |p~_xy| hand-set 0.0759905 m, tuned 0.0752514 m (0.990273 x); cost 0.0880166 -> 0.0874207; own gains RMS 0.0759905 m, cost 0.0880166
# poly-mu115-heavy: RMS |p~_xy| hand-set 0.181875 m, tuned 0.152151 m (0.836565 x); cost 0.202887 -> 0.172599; own gains RMS 0.181875 m, cost 0.202887
# sine-mu06-04: RMS |p~_xy| hand-set 0.0826577 m, tuned 0.0738662 m (0.89364 x); cost 0.0891151 -> 0.0803204; own gains RMS 0.0826577 m, cost 0.0891151
# yard-mu06: RMS |p~_xy| hand-set 0.0326197 m, tuned 0.0319543 m (0.979602 x); cost 0.0400806 -> 0.039409; own gains RMS 0.0326197 m, cost 0.0400806
# controllers.backstepping.k1: 3 -> 3.00956 in [0.3, 30] (log)
# controllers.backstepping.k2: 15.8 -> 16.0742 in [1.58, 158] (log)
# controllers.backstepping.k3: 7.95 -> 7.87047 in [0.795, 79.5] (log)
# controllers.backstepping.k4: 1 -> 1.40996 in [0.1, 10] (log)
# controllers.backstepping.k6: 5 -> 5.11662 in [0.5, 50] (log)
# gate: the result was worse than the hand-set gains on 15 of the 1000 gate draws (tools/tune-joint):
# this file holds the hand-set gains of scenarios/atrv2-poly.yaml
controllers:
  backstepping: {k1: 3, k2: 15.8, k3: 7.95, k4: 1, k5: 0.0005, k6: 5, k7: 4.05}
