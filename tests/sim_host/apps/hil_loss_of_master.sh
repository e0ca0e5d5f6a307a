#!/usr/bin/env bash
# skid-fw is killed (SIGKILL) mid-run over vcan: no stop frame can go out, and the emulated drives must stop
# on their own, through what the start-up configured on them (0x1016: the master's heartbeat, consumer time
# supervisor.master_heartbeat_timeout_ms; 0x6007 = 3: quick stop).
#   hil_loss_of_master.sh SKID_SIM SKID_FW SKID_PLANT SCENARIO_YAML RATE_HZ CONSUMER_MS
# Both sides run in real time (skid-plant --realtime: the drives' supervision on CLOCK_MONOTONIC), so the
# consumer time is wall time. The tolerances of hil_realtime.sh apply (user-mode Linux is slow): RATE_HZ 100,
# --max-missing 1000 (so the target RPDO's deadline, (1000 + 2) T = 10 s, comes after the consumer time),
# --heartbeat-timeout-ms 5000, and CONSUMER_MS longer than the host's stalls (5000 ms, the same bound).
# Checks: skid-fw died by the signal while tracking; every drive then turned its torque off for the reason
# "master heartbeat lost" (not a controlword, not NMT), no earlier than the consumer time after the master's
# last heartbeat (the drive's own rule), with the quick stop of 0x6007; before the kill no drive had turned
# its torque off. Prints, per drive, the time from the master's last heartbeat and from the kill to the
# torque off (figures, not thresholds).
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/hil_common.sh"
sim=$1 fw=$2 plant=$3 src=$4 rate=$5 consumer_ms=$6
iface=${SKID_VCAN_IFACE:-vcan0}
work=$(mktemp -d "${TMPDIR:-/tmp}/hil_kill.XXXXXX")
plant_pid='' fw_pid=''
cleanup() {
  [[ -n $fw_pid ]] && kill -9 "$fw_pid" 2>/dev/null || true
  [[ -n $plant_pid ]] && kill "$plant_pid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
name=$(sed -n 's/^name: *//p' "$src")
scenario="$work/$name.yaml"
hil_scenario "$src" "$scenario" 60 "$rate"
robot="$work/$name.robot.yaml"
hil_realtime_robot_file "$sim" "$scenario" "$robot" "$consumer_ms"
mkdir -p "$work/out"
ready="$work/ready"
# skid-plant gives up on a silent bus only well after the drives' consumer time has run out (else it may exit
# before they notice the missing master, and nothing is seen).
idle_s=$(awk -v c="$consumer_ms" 'BEGIN { printf "%g", c / 1000 + 5 }')
"$plant" "$scenario" --iface "$iface" --controller iol --out "$work/out" --realtime --idle-timeout-s "$idle_s" \
  --ready-file "$ready" > "$work/plant.log" 2>&1 &
plant_pid=$!
hil_wait_for_file "$ready" "$plant_pid" "$work/plant.log" "hil_loss_of_master: skid-plant"
"$fw" "$robot" --iface "$iface" --controller iol --out "$work/out" --mode realtime --max-missing 1000 \
  --heartbeat-timeout-ms 5000 > "$work/fw.log" 2>&1 &
fw_pid=$!
hil_wait_for_line "$work/fw.log" "supervisor ready -> tracking" "$fw_pid" || { echo "hil_loss_of_master: no run" >&2; cat "$work/fw.log" "$work/plant.log" >&2; exit 1; }
sleep 2  # mid-run
before=$(grep -c "torque off" "$work/plant.log" || true)
read -r kill_s _ < /proc/uptime
if ! kill -9 "$fw_pid" 2>/dev/null; then
  echo "hil_loss_of_master: skid-fw ended before the kill" >&2
  cat "$work/fw.log" "$work/plant.log" >&2
  exit 1
fi
fw_rc=0
wait "$fw_pid" || fw_rc=$?
fw_pid=''
plant_rc=0
wait "$plant_pid" || plant_rc=$?  # it gives up idle_s after the last frame (exit 4)
plant_pid=''
cat "$work/fw.log"
cat "$work/plant.log"
[[ $fw_rc == 137 ]] || { echo "hil_loss_of_master: skid-fw exit $fw_rc, expected 137 (SIGKILL)" >&2; exit 1; }
[[ $plant_rc == 4 ]] || { echo "hil_loss_of_master: skid-plant exit $plant_rc, expected 4 (bus silent)" >&2; exit 1; }
[[ $before == 0 ]] || { echo "hil_loss_of_master: a drive turned its torque off before the kill" >&2; exit 1; }
echo "hil_loss_of_master: killed at uptime $kill_s s; consumer time $consumer_ms ms"
for w in 1 2 3 4; do
  line=$(grep "drive of wheel $w .*torque off" "$work/plant.log" || true)
  [[ $(printf '%s\n' "$line" | grep -c "torque off") == 1 ]] || { echo "hil_loss_of_master: drive $w: not exactly one torque-off event" >&2; exit 1; }
  grep -q "master heartbeat lost (EMCY 0x8130), 0x6007 = 3" <<< "$line" || { echo "hil_loss_of_master: drive $w did not stop on the master's heartbeat" >&2; exit 1; }
  grep -q "consumer time $consumer_ms ms" <<< "$line" || { echo "hil_loss_of_master: drive $w: consumer time not $consumer_ms ms" >&2; exit 1; }
  after_hb=$(sed -n 's/.*, \([0-9.]*\) ms after the master.s last heartbeat.*/\1/p' <<< "$line")
  mono=$(sed -n 's/.*(mono \([0-9.]*\) s).*/\1/p' <<< "$line")
  awk -v a="$after_hb" -v c="$consumer_ms" 'BEGIN { exit !(a >= c) }' || { echo "hil_loss_of_master: drive $w stopped $after_hb ms after the last heartbeat, before the consumer time" >&2; exit 1; }
  awk -v w="$w" -v a="$after_hb" -v m="$mono" -v k="$kill_s" \
    'BEGIN { printf "hil_loss_of_master: drive %d: torque off %.1f ms after the master'"'"'s last heartbeat, %.0f ms after the kill\n", w, a, (m - k) * 1000 }'
done
