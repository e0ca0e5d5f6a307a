#!/usr/bin/env bash
# SIGTERM to skid-fw mid-run over vcan (lock-step): a controlled stop. Checks: exit code 5 and the stop
# message; every drive stopped on the master's controlword (quick stop) before the NMT stop, and confirmed it
# (skid-fw's stop line: 4 of 4); the control CSV is complete (every row has the header's field count, the
# file ends with a newline) and its last row is the stop (t before the scenario's end); skid-plant ends on
# the NMT stop (exit 3: the scenario's run did not complete).
#   hil_sigterm.sh SKID_SIM SKID_FW SKID_PLANT SCENARIO_YAML
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/hil_common.sh"
sim=$1 fw=$2 plant=$3 src=$4
iface=${SKID_VCAN_IFACE:-vcan0}
work=$(mktemp -d "${TMPDIR:-/tmp}/hil_term.XXXXXX")
plant_pid='' fw_pid=''
cleanup() {
  [[ -n $fw_pid ]] && kill -9 "$fw_pid" 2>/dev/null || true
  [[ -n $plant_pid ]] && kill "$plant_pid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
name=$(sed -n 's/^name: *//p' "$src")
scenario="$work/$name.yaml"
hil_scenario "$src" "$scenario" 60
robot="$work/$name.robot.yaml"
"$sim" robot-config "$scenario" --out "$robot"
mkdir -p "$work/out"
ready="$work/ready"
"$plant" "$scenario" --iface "$iface" --controller iol --out "$work/out" --exit-on-stop --idle-timeout-s 60 \
  --master-silence-s 20 --ready-file "$ready" > "$work/plant.log" 2>&1 &
plant_pid=$!
hil_wait_for_file "$ready" "$plant_pid" "$work/plant.log" "hil_sigterm: skid-plant"
"$fw" "$robot" --iface "$iface" --controller iol --out "$work/out" --watchdog-s 30 > "$work/fw.log" 2>&1 &
fw_pid=$!
hil_wait_for_line "$work/fw.log" "supervisor ready -> tracking" "$fw_pid" || { echo "hil_sigterm: no run" >&2; cat "$work/fw.log" "$work/plant.log" >&2; exit 1; }
sleep 2  # mid-run
kill -0 "$fw_pid" || { echo "hil_sigterm: skid-fw ended before the signal" >&2; cat "$work/fw.log" >&2; exit 1; }
kill -TERM "$fw_pid"
fw_rc=0
wait "$fw_pid" || fw_rc=$?
fw_pid=''
plant_rc=0
wait "$plant_pid" || plant_rc=$?
plant_pid=''
cat "$work/fw.log"
cat "$work/plant.log"
[[ $fw_rc == 5 ]] || { echo "hil_sigterm: skid-fw exit $fw_rc, expected 5" >&2; exit 1; }
# skid-plant ends on the NMT stop and reports the scenario's run as not completed (exit 3), not on silence (4).
[[ $plant_rc == 3 ]] || { echo "hil_sigterm: skid-plant exit $plant_rc, expected 3 (NMT stop before the end)" >&2; exit 1; }
grep -q "firmware STOPPED: run not completed" "$work/plant.log"
grep -q "stopped on signal 15: controlled stop completed" "$work/fw.log"
grep -q "stop: controlled stop, drives confirmed 4 of 4 watched" "$work/fw.log"
for w in 1 2 3 4; do
  grep -q "drive of wheel $w .*torque off .*controlword from the master" "$work/plant.log" ||
    { echo "hil_sigterm: drive $w did not stop on the master's controlword" >&2; exit 1; }
done
csv="$work/out/${name}_iol_firmware.control.csv"
[[ -s $csv ]] || { echo "hil_sigterm: no control CSV" >&2; exit 1; }
[[ $(tail -c 1 "$csv" | od -An -c | tr -d ' ') == '\n' ]] || { echo "hil_sigterm: the CSV does not end with a newline" >&2; exit 1; }
awk -F, 'NR == 1 { n = NF; next } NF != n { print "hil_sigterm: row " NR " has " NF " fields, the header " n > "/dev/stderr"; bad = 1 }
         END { exit bad }' "$csv"
rows=$(($(wc -l < "$csv") - 1))
last_t=$(tail -n 1 "$csv" | cut -d, -f1)
awk -v t="$last_t" 'BEGIN { exit !(t > 0 && t < 60) }' || { echo "hil_sigterm: the last row (t = $last_t) is not a stop mid-run" >&2; exit 1; }
echo "hil_sigterm: $rows complete rows, the last at t = $last_t s (the stop)"
