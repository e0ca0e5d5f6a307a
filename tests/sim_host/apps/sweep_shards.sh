#!/usr/bin/env bash
# A sharded sweep run with GNU parallel (three shards, as a job array would) and merged with skid-sim merge gives
# the same sweep.csv and summary.csv, byte for byte, as the same sweep in one process, and a shard left out is
# refused; run 4 alone gives row 4;
# --gains sweeps with the file's gains; a reference beyond the drives' envelope is warned of.
#   sweep_shards.sh SKID_SIM SCENARIO
set -euo pipefail
sim=$1 scenario=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/sweep_shards.XXXXXX")
trap 'rm -rf "$work"' EXIT
# a short copy of the scenario (2 s), so that the test stays quick
sed 's/^duration_s: .*/duration_s: 2/; s/rms_window_s: \[.*\]/rms_window_s: [0, 2]/' "$scenario" > "$work/short.yaml"
args=("$work/short.yaml" --controller iol,dfl --vary plant.vehicle.mass_kg=+-20% --vary terrain.mu=0.5:0.9
      --vary initial_state.theta_rad=0:0.3 --runs 9 --seed 2024 --quiet)
"$sim" sweep "${args[@]}" --threads 2 --out "$work/single" > /dev/null
parallel --halt now,fail=1 "$sim" sweep "${args[@]}" --threads 1 --shard {}/3 --out "$work/shard{}" ::: 0 1 2 > /dev/null
"$sim" merge "$work/merged" "$work/shard2/sweep.csv" "$work/shard0/sweep.csv" "$work/shard1/sweep.csv" > /dev/null
cmp "$work/single/sweep.csv" "$work/merged/sweep.csv"
cmp "$work/single/summary.csv" "$work/merged/summary.csv"
[[ $(grep -c '^[0-9]' "$work/single/sweep.csv") == 18 ]] || { echo "sweep_shards: expected 18 rows"; exit 1; }
"$sim" sweep "${args[@]}" --run 4 --out "$work/run4" > /dev/null
diff <(grep '^4,' "$work/single/sweep.csv") <(grep '^4,' "$work/run4/sweep.csv")
# a shard CSV given twice is refused
if "$sim" merge "$work/twice" "$work/shard0/sweep.csv" "$work/shard0/sweep.csv" 2> "$work/err.txt"; then
  echo "sweep_shards: merge accepted a shard twice"; exit 1
fi
grep -q "in more than one shard CSV" "$work/err.txt"
# a shard left out (shard 0: runs 0, 3 and 6) is refused, naming the first rows it leaves out, and nothing is written
if "$sim" merge "$work/part" "$work/shard1/sweep.csv" "$work/shard2/sweep.csv" 2> "$work/err.txt"; then
  echo "sweep_shards: merge accepted two of three shards"; exit 1
fi
grep -q "the rows are 12 of the sweep's 18 (9 runs x 2 controllers); missing run 0 with iol, run 0 with dfl, run 3 with iol and 3 more" "$work/err.txt" ||
  { cat "$work/err.txt"; echo "sweep_shards: no missing rows named"; exit 1; }
[[ ! -e "$work/part" ]] || { echo "sweep_shards: a refused merge wrote $work/part"; exit 1; }
# --gains FILE sweeps the scenario with the file's gains: the same rows as a copy of the scenario with them written
# in, and not the rows of the scenario's own gains; the header names the file
printf 'controllers:\n  iol: {K0: [6, 6]}\n' > "$work/gains.yaml"
sed 's/K0: \[40, 40\]/K0: [6, 6]/' "$work/short.yaml" > "$work/edited.yaml"
grep -q 'K0: \[6, 6\]' "$work/edited.yaml" || { echo "sweep_shards: the scenario's K0 is not [40, 40]"; exit 1; }
g_args=(--controller iol --vary terrain.mu=0.5:0.9 --runs 3 --seed 7 --threads 1 --quiet)
"$sim" sweep "$work/short.yaml" --gains "$work/gains.yaml" "${g_args[@]}" --out "$work/gains" > /dev/null
"$sim" sweep "$work/edited.yaml" "${g_args[@]}" --out "$work/edited" > /dev/null
"$sim" sweep "$work/short.yaml" "${g_args[@]}" --out "$work/own" > /dev/null
diff <(grep '^[0-9]' "$work/gains/sweep.csv") <(grep '^[0-9]' "$work/edited/sweep.csv")
if diff -q <(grep '^[0-9]' "$work/gains/sweep.csv") <(grep '^[0-9]' "$work/own/sweep.csv") > /dev/null; then
  echo "sweep_shards: --gains changed nothing"; exit 1
fi
grep -q -- "--gains $work/gains.yaml" "$work/gains/sweep.csv" || { echo "sweep_shards: header without --gains"; exit 1; }
# In firmware mode the nominal reference is checked against the drives' envelope first, as `skid-sim run` does: the
# paper's path at its speed is beyond the default motors (a warning on stderr), the same path without the motor
# limits is not
"$sim" sweep "$work/short.yaml" "${g_args[@]}" --out "$work/warned" 2> "$work/warn.txt" > /dev/null
{ grep -q "warning: .*infeasible from t = " "$work/warn.txt" && grep -q "governor's lag" "$work/warn.txt"; } ||
  { echo "sweep_shards: no envelope warning"; exit 1; }
{ cat "$work/short.yaml"; echo "motor: {enabled: false}"; } > "$work/free.yaml"
"$sim" sweep "$work/free.yaml" "${g_args[@]}" --out "$work/free" 2> "$work/free.txt" > /dev/null
if grep -q "infeasible" "$work/free.txt"; then echo "sweep_shards: warned without motor limits"; exit 1; fi
echo "sweep_shards: PASS"
