#!/usr/bin/env bash
# skid-sim tune writes a gains file that skid-sim run --gains accepts, and the run prints the position RMS the tuner
# reported for the tuned gains; the tuned cost is below the hand-set one on this short scenario.
#   tune_gains_file.sh SKID_SIM SCENARIO
set -euo pipefail
sim=$1 scenario=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/tune_gains.XXXXXX")
trap 'rm -rf "$work"' EXIT
sed 's/^duration_s: .*/duration_s: 6/; s/rms_window_s: \[.*\]/rms_window_s: [0, 6]/; s/path_window_s: \[.*\]/path_window_s: [0, 6]/' \
  "$scenario" > "$work/short.yaml"
"$sim" tune "$work/short.yaml" --controller iol --mode firmware --evals 16 --seed 3 --quiet --out "$work/iol.yaml" \
  > "$work/tune.txt" 2> "$work/tune_err.txt"
line=$(grep 'RMS |p~_xy| hand-set' "$work/tune.txt")
hand=$(sed -E 's/.*; cost ([0-9.e+-]+) -> .*/\1/' <<< "$line")
cost=$(sed -E 's/.*; cost [0-9.e+-]+ -> ([0-9.e+-]+)$/\1/' <<< "$line")
tuned=$(sed -E 's/.*tuned ([0-9.e+-]+) m.*/\1/' <<< "$line")
"$sim" run "$work/short.yaml" --gains "$work/iol.yaml" --controller iol --mode firmware --out "$work/run" > "$work/run.txt"
ran=$(sed -nE 's/.*RMS \|z - z_r\(t\)\| ([0-9.]+) m.*/\1/p' "$work/run.txt")
python3 - "$hand" "$cost" "$tuned" "$ran" <<'PY'
import sys
hand, cost, tuned, ran = map(float, sys.argv[1:])
if abs(tuned - ran) > 6e-5:
    sys.exit(f"tune_gains_file: the run's RMS {ran} is not the reported {tuned}")
if not cost < hand:
    sys.exit(f"tune_gains_file: tuned cost {cost} not below the hand-set {hand}")
PY

# --only-boxes: the search varies the boxed key alone; every other gain of the file is the scenario's.
"$sim" tune "$work/short.yaml" --controller iol --mode firmware --evals 6 --seed 3 --quiet --only-boxes \
  --box controllers.iol.gamma_mu=1e-8:1e-4 --out "$work/only.yaml" > "$work/only.txt"
keys=$(grep -c '^controllers\.iol\.' "$work/only.txt")
[ "$keys" = 1 ] || { echo "tune_gains_file: --only-boxes searched $keys keys, not 1"; exit 1; }
grep -q '^controllers\.iol\.gamma_mu: 0 -> ' "$work/only.txt" || { echo "tune_gains_file: gamma_mu not searched"; exit 1; }
kp_scenario=$(sed -nE 's/.*iol: \{Kp: \[([^]]*)\].*/\1/p' "$work/short.yaml")
kp_file=$(sed -nE 's/^    Kp: \[(.*)\]$/\1/p' "$work/only.yaml")
[ "$kp_scenario" = "$kp_file" ] || { echo "tune_gains_file: Kp [$kp_file] is not the scenario's [$kp_scenario]"; exit 1; }
if "$sim" tune "$work/short.yaml" --controller iol --only-boxes --quiet --out "$work/none.yaml" 2> "$work/err.txt"; then
  echo "tune_gains_file: --only-boxes without --box was accepted"; exit 1
fi
grep -q -- '--only-boxes needs at least one --box' "$work/err.txt" || { echo "tune_gains_file: unclear error"; exit 1; }
# A firmware-mode search over a reference beyond the drives' envelope (4 m/s, above the motors' 3 m/s) is warned of
# on stderr, as skid-sim run does; the feasible one above was not.
if grep -q "warning:" "$work/tune_err.txt"; then echo "tune_gains_file: a warning for a feasible scenario"; exit 1; fi
sed 's/x_coeffs: \[0, 1\]/x_coeffs: [0, 4]/' "$work/short.yaml" > "$work/fast.yaml"
grep -q 'x_coeffs: \[0, 4\]' "$work/fast.yaml" || { echo "tune_gains_file: the scenario's X is not t"; exit 1; }
"$sim" tune "$work/fast.yaml" --controller dfl --mode firmware --evals 2 --quiet --out "$work/fast.gains.yaml" \
  > /dev/null 2> "$work/fast.txt"
{ grep -q "warning: .*infeasible from t = " "$work/fast.txt" && grep -q "governor's lag" "$work/fast.txt"; } ||
  { echo "tune_gains_file: no envelope warning"; exit 1; }
# --start: the file's values of the searched keys start the search, the boxes spanning them and the hand-set
# gains; a file the rules refuse
# stops the command before any run, naming the key, the rule and the line.
printf 'controllers:\n  iol: {Kp: [40, 40, 40], K0: [40, 40]}\n' > "$work/start.yaml"
"$sim" tune "$work/short.yaml" --controller iol --mode firmware --evals 2 --quiet --start "$work/start.yaml" \
  --out "$work/started.yaml" > "$work/started.txt"
grep -q "^start: $work/start.yaml, cost " "$work/started.txt" || { echo "tune_gains_file: no start line"; exit 1; }
grep -q '^controllers\.iol\.Kp\[0\]\[0\]: 4 -> .* in \[0\.4, 400\] (log); start 40$' "$work/started.txt" ||
  { echo "tune_gains_file: the box does not span the hand-set gain and the start"; exit 1; }
printf 'controllers:\n  dfl: {Kp: [300, 195], Kv: [10, 65], Ka: [2, 13]}\n' > "$work/bad_start.yaml"
if "$sim" tune "$work/short.yaml" --controller dfl --evals 2 --quiet --start "$work/bad_start.yaml" \
    --out "$work/bad.yaml" 2> "$work/bad_err.txt"; then
  echo "tune_gains_file: a refused --start file was accepted"; exit 1
fi
grep -q 'bad_start.yaml: controllers.dfl.Kp\[0\]: must be < Ka \* Kv entry by entry.*got 300 (line 2)' "$work/bad_err.txt" ||
  { echo "tune_gains_file: unclear --start error: $(cat "$work/bad_err.txt")"; exit 1; }
[ ! -e "$work/bad.yaml" ] || { echo "tune_gains_file: a refused start wrote a file"; exit 1; }
# --allocation: an unknown priority, paper mode, or the allocation's weight boxed without the weighted fit stop the
# command before any run, naming the option and what it allows, and write no file.
refused() {  # EXPECTED_MESSAGE ARGS...
  local msg=$1; shift
  if "$sim" tune "$work/short.yaml" --evals 2 --quiet --out "$work/refused.yaml" "$@" 2> "$work/refused.txt"; then
    echo "tune_gains_file: accepted $*"; exit 1
  fi
  grep -qF -- "$msg" "$work/refused.txt" || { echo "tune_gains_file: unclear error for $*: $(cat "$work/refused.txt")"; exit 1; }
  [ ! -e "$work/refused.yaml" ] || { echo "tune_gains_file: a refused command wrote a file"; exit 1; }
}
refused "--allocation must be one of yaw, thrust, weighted (got 'steer')" --controller dfl --mode firmware --allocation steer
refused "--allocation needs --mode firmware" --controller dfl --mode paper --allocation thrust
refused "--box allocation.thrust_weight_m2 needs --allocation weighted" --controller dfl --mode firmware \
  --allocation thrust --box allocation.thrust_weight_m2=0.01:10
refused "--box allocation.thrust_weight_m2: LO and HI must lie in [1e-6, 1e6]" --controller dfl --mode firmware \
  --allocation weighted --box allocation.thrust_weight_m2=0:10
echo "tune_gains_file: PASS"
