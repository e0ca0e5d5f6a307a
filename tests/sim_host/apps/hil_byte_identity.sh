#!/usr/bin/env bash
# The end-to-end determinism test of docs/hil.md: one scenario (paper-poly shortened to DURATION s so that
# CI stays fast), for each controller of the comma-separated CONTROLLERS, run
#   1. in-process: skid-sim run --mode firmware (ControlNode + RobotEmulator on the in-memory bus);
#   2. over vcan: skid-fw on the scenario's robot file (skid-sim robot-config) + skid-plant on the scenario, in
#      two processes (lock-step);
#   3. over vcan again (VCAN_RUNS, default 2: the repeat samples run-to-run determinism over the bus once more);
# and every control and plant CSV must be byte-identical (cmp).
#   hil_byte_identity.sh SKID_SIM SKID_FW SKID_PLANT SCENARIO_YAML CONTROLLERS DURATION [VCAN_RUNS]
set -euo pipefail
sim=$1 fw=$2 plant=$3 src=$4 controllers=$5 duration=$6 vcan_runs=${7:-2}
[[ $vcan_runs =~ ^[1-9][0-9]*$ ]] || { echo "hil_byte_identity: VCAN_RUNS must be a whole number from 1, not '$vcan_runs'" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/hil_identity.XXXXXX")
trap 'rm -rf "$work"' EXIT
name=$(sed -n 's/^name: *//p' "$src")
scenario="$work/$name.yaml"
sed -e "s/^duration_s:.*/duration_s: $duration/" -e "s/rms_window_s: *\[[^]]*\]/rms_window_s: [0, $duration]/" \
    -e "s/path_window_s: *\[[^]]*\]/path_window_s: [0, $duration]/" "$src" > "$scenario"
grep -q "^duration_s: $duration\$" "$scenario"
robot="$work/$name.robot.yaml"
"$sim" robot-config "$scenario" --out "$robot"

for controller in ${controllers//,/ }; do
  "$sim" run "$scenario" --controller "$controller" --mode firmware --out "$work/inproc"
  # A generous watchdog: on a loaded CI machine user-mode Linux can stall for seconds; lock-step results
  # do not depend on it.
  runs=()
  for ((k = 1; k <= vcan_runs; ++k)); do
    "$here/hil_pair.sh" "$fw" "$plant" "$scenario" "$robot" "$controller" "$work/vcan$k" --watchdog-s 30
    runs+=("vcan$k")
  done

  stem="${name}_${controller}_firmware"
  rows=$(wc -l < "$work/inproc/$stem.control.csv")
  echo "hil_byte_identity: $stem: $rows lines per CSV"
  [[ $rows -gt 100 ]] || { echo "hil_byte_identity: too few rows" >&2; exit 1; }
  for half in control plant; do
    for run in "${runs[@]}"; do
      cmp "$work/inproc/$stem.$half.csv" "$work/$run/$stem.$half.csv"
    done
  done
  echo "hil_byte_identity: $controller: in-process and $vcan_runs vcan run(s) are byte-identical (control and plant CSV)"
  # The run must include the reference time governor at work (sdot below 1 in some row: column sdot).
  engaged=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "sdot") c = i; next } c && $c < 0.999 { n++ } END { print n + 0 }' \
            "$work/inproc/$stem.control.csv")
  echo "hil_byte_identity: $controller: governor engaged in $engaged rows"
  [[ $engaged -gt 0 ]] || { echo "hil_byte_identity: the governor never engaged" >&2; exit 1; }
done
