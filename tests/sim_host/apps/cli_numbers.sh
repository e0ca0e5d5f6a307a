#!/usr/bin/env bash
# Command-line numbers of skid-fw, skid-sim and skid-plant: a malformed or out-of-range value is a usage
# error (exit 2) whose message names the option, before any file or socket is opened.
#   cli_numbers.sh SKID_SIM SKID_FW SKID_PLANT SCENARIO
set -u
sim=$1 fw=$2 plant=$3 scenario=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$sim" robot-config "$scenario" --out "$tmp/robot.yaml" || { echo "FAIL: robot-config"; exit 1; }
fails=0
expect() {  # expect NAME PATTERN command...
  local name=$1 pattern=$2
  shift 2
  "$@" >"$tmp/out" 2>&1
  local rc=$?
  if [[ $rc -ne 2 ]] || ! grep -qF -- "$pattern" "$tmp/out"; then
    echo "FAIL: $name: exit $rc (want 2), output:"
    cat "$tmp/out"
    fails=$((fails + 1))
  else
    echo "ok: $name: $(grep -F -- "$pattern" "$tmp/out" | head -1)"
  fi
}
expect "fw watchdog abc" "--watchdog-s must be a number in (0, 86400] (got 'abc')" "$fw" "$tmp/robot.yaml" --watchdog-s abc
expect "fw watchdog 5abc" "(got '5abc')" "$fw" "$tmp/robot.yaml" --watchdog-s 5abc
expect "fw watchdog nan" "(got 'nan')" "$fw" "$tmp/robot.yaml" --watchdog-s nan
expect "fw watchdog -5" "(got '-5')" "$fw" "$tmp/robot.yaml" --watchdog-s -5
expect "fw cpu 1.5" "--cpu must be an integer in [0, 1023] (got '1.5')" "$fw" "$tmp/robot.yaml" --cpu 1.5
expect "fw max-missing 5abc" "--max-missing must be an integer" "$fw" "$tmp/robot.yaml" --max-missing 5abc
expect "fw out empty" "--out needs a non-empty value" "$fw" "$tmp/robot.yaml" --out ""
expect "fw missing value" "--watchdog-s needs a value" "$fw" "$tmp/robot.yaml" --watchdog-s
expect "fw node-ids six" "--node-ids must be five node IDs" "$fw" "$tmp/robot.yaml" --node-ids 1,2,3,4,16,17
expect "plant idle -5" "--idle-timeout-s must be a number in (0, 86400] (got '-5')" "$plant" "$scenario" --idle-timeout-s -5
expect "plant idle nan" "(got 'nan')" "$plant" "$scenario" --idle-timeout-s nan
expect "plant idle 5abc" "(got '5abc')" "$plant" "$scenario" --idle-timeout-s 5abc
expect "plant out empty" "--out needs a non-empty value" "$plant" "$scenario" --out ""
expect "sim run out empty" "--out needs a non-empty value" "$sim" run "$scenario" --out ""
expect "sim paper out empty" "--out needs a non-empty value" "$sim" paper --out ""
expect "sim robot-config out empty" "--out needs a non-empty value" "$sim" robot-config "$scenario" --out ""
if [[ $fails -ne 0 ]]; then echo "FAIL: $fails"; exit 1; fi
echo PASS
