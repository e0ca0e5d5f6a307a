# command: skid-sim tune scenarios/atrv2-poly.yaml scenarios/atrv2-sine.yaml scenarios/atrv2-yard-ice.yaml out/tune-joint/training/poly-fast-mu05.yaml out/tune-joint/training/poly-fr015.yaml out/tune-joint/training/poly-mu04.yaml out/tune-joint/training/poly-mu05-heading.yaml out/tune-joint/training/sine-mu06-04.yaml out/tune-joint/training/yard-mu06.yaml --controller backstepping --mode firmware --evals 200 --seed 1 --joint ratio --quiet --out scenarios/tuned/joint.backstepping.yaml
# cost: largest ratio to each scenario's own gains over the scenarios; hand-set 1, tuned 0.915198 (200 evaluations, 123 in the global stage)
# atrv2-poly: RMS |p~_xy| hand-set 0.0118564 m, tuned 0.00950212 m (0.801436 x); cost 0.0196624 -> 0.0179645; own gains RMS 0.0118564 m, cost 0.0196624
# atrv2-sine: RMS |p~_xy| hand-set 0.0824628 m, tuned 0.0401147 m (0.486457 x); cost 0.0895902 -> 0.0521046; own gains RMS 0.0824628 m, cost 0.0895902
# atrv2-yard-ice: RMS |p~_xy| hand-set 0.0329924 m, tuned 0.0217277 m (0.658569 x); cost 0.0382008 -> 0.0267148; own gains RMS 0.0329924 m, cost 0.0382008
# poly-fast-mu05: RMS |p~_xy| hand-set 0.0161889 m, tuned 0.0101267 m (0.625533 x); cost 0.0255968 -> 0.0219496; own gains RMS 0.0161889 m, cost 0.0255968
# poly-fr015: RMS |p~_xy| hand-set 0.0706298 m, tuned 0.0110955 m (0.157093 x); cost 0.0779594 -> 0.0192303; own gains RMS 0.0706298 m, cost 0.0779594
# poly-mu04: RMS |p~_xy| hand-set 0.0118481 m, tuned 0.00950217 m (0.802 x); cost 0.0189144 -> 0.0172921; own gains RMS 0.0118481 m, cost 0.0189144
# poly-mu05-heading: RMS |p~_xy| hand-set 0.0123338 m, tuned 0.0100274 m (0.813002 x); cost 0.0226174 -> 0.0206994; own gains RMS 0.0123338 m, cost 0.0226174
# sine-mu06-04: RMS |p~_xy| hand-set 0.0826577 m, tuned 0.0403509 m (0.488168 x); cost 0.0891151 -> 0.0519269; own gains RMS 0.0826577 m, cost 0.0891151
# yard-mu06: RMS |p~_xy| hand-set 0.0326197 m, tuned 0.0214678 m (0.658124 x); cost 0.0400806 -> 0.0287038; own gains RMS 0.0326197 m, cost 0.0400806
# controllers.backstepping.k1: 3 -> 7.79742 in [0.3, 30] (log)
# controllers.backstepping.k2: 15.8 -> 59.159 in [1.58, 158] (log)
# controllers.backstepping.k3: 7.95 -> 18.6388 in [0.795, 79.5] (log)
# controllers.backstepping.k4: 1 -> 9.3046 in [0.1, 10] (log)
# controllers.backstepping.k6: 5 -> 7.71176 in [0.5, 50] (log)
controllers:
  backstepping:
    k1: 7.797420446708906
    k2: 59.15896562287531
    k3: 18.63878384252165
    k4: 9.304604169556436
    k5: 5.0e-04
    k6: 7.711760670194057
    k7: 4.05
    fr_min: 0.005
    fr_max: 1
    mu_min: 0.05
    mu_max: 3
