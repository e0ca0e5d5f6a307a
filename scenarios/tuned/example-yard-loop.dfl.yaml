# command: skid-sim tune scenarios/example-yard-loop.yaml --controller dfl --mode firmware --evals 100 --seed 1 --threads 1 --quiet --out scenarios/tuned/example-yard-loop.dfl.yaml
# cost: mean over the scenarios; hand-set 0.0706115, tuned 0.0345927 (100 evaluations, 60 in the global stage)
# yard-loop: RMS |p~_xy| hand-set 0.0552056 m, tuned 0.0260524 m (0.471915 x); cost 0.0706115 -> 0.0345927
# controllers.dfl.Kp[0][0]: 300 -> 319.8 in [30, 3000] (log)
# controllers.dfl.Kp[1][1]: 195 -> 209.737 in [19.5, 1950] (log)
# controllers.dfl.Kv[0][0]: 100 -> 97.0702 in [10, 1000] (log)
# controllers.dfl.Kv[1][1]: 65 -> 119.671 in [6.5, 650] (log)
# controllers.dfl.Ka[0][0]: 20 -> 16.0829 in [2, 200] (log)
# controllers.dfl.Ka[1][1]: 13 -> 11.2435 in [1.3, 130] (log)
controllers:
  dfl:
    Kp: [319.8004495598442, 209.73741436189317]
    Kv: [97.07019965157718, 119.67136674131133]
    Ka: [16.082921075317145, 11.243503248092395]
    vx_min_mps: 0.05
