#!/usr/bin/env bash
# docs/skid.dbc against a capture: skid-fw + skid-plant (lock-step) run a shortened paper-poly over vcan
# while candump -L records the bus; decode_capture.py decodes the capture with canmatrix (Debian
# python3-canmatrix, an independent DBC library) and compares it with skid-fw's control CSV.
#   dbc_capture.sh SKID_SIM SKID_FW SKID_PLANT SCENARIO_YAML DBC DURATION_S
set -euo pipefail
sim=$1 fw=$2 plant=$3 src=$4 dbc=$5 duration=$6
here=$(cd "$(dirname "$0")" && pwd)
iface="${SKID_VCAN_IFACE:-vcan0}"
work=$(mktemp -d "${TMPDIR:-/tmp}/dbc_capture.XXXXXX")
trap '[[ -n ${dump_pid:-} ]] && kill "$dump_pid" 2>/dev/null; rm -rf "$work"' EXIT

py=
for p in python3 /usr/bin/python3; do
  if command -v "$p" >/dev/null && "$p" -c 'import canmatrix.formats' 2>/dev/null; then py=$p; break; fi
done
[[ -n $py ]] || { echo "dbc_capture: no python3 with canmatrix (Debian python3-canmatrix, tools/install-deps)" >&2; exit 1; }

name=$(sed -n 's/^name: *//p' "$src")
scenario="$work/$name.yaml"
# One CSV row per cycle (log_period_s = T = 1 / rate_hz).
rate=$(sed -n 's/.*rate_hz: *\([0-9.e+]*\).*/\1/p' "$src" | head -1)
period=$(awk -v r="$rate" 'BEGIN { printf "%.6g", 1 / r }')
sed -e "s/^duration_s:.*/duration_s: $duration/" -e "s/rms_window_s: *\[[^]]*\]/rms_window_s: [0, $duration]/" \
    -e "s/log_period_s: *[0-9.e+-]*/log_period_s: $period/" "$src" > "$scenario"
grep -q "log_period_s: $period" "$scenario" || { echo "dbc_capture: could not set log_period_s" >&2; exit 1; }
robot="$work/$name.robot.yaml"  # skid-fw runs on the scenario's robot file
"$sim" robot-config "$scenario" --out "$robot"

# Marker frames 0x7FF (not part of the protocol; the decoder drops them) bracket the run: candump records
# once the first one shows in the capture, and has written every frame of the run once the second does.
# A 4 MiB socket buffer (-r) holds a whole run; -d reports drops, which would make the capture incomplete.
marker() {  # marker DATA: send until it shows in the capture
  for _ in $(seq 1 600); do
    cansend "$iface" "7FF#$1"
    grep -q " 7FF#$1" "$work/capture.log" && return 0
    sleep 0.1
  done
  echo "dbc_capture: candump did not record marker 7FF#$1" >&2
  return 1
}
candump -L -d -r 4194304 "$iface" > "$work/capture.log" &
dump_pid=$!
marker 00

"$here/../sim_host/apps/hil_pair.sh" "$fw" "$plant" "$scenario" "$robot" iol "$work/run" > "$work/pair.log" 2>&1 || { cat "$work/pair.log"; exit 1; }
marker 01
kill "$dump_pid"
wait "$dump_pid" 2>/dev/null || true
dump_pid=
if grep -q DROPCOUNT "$work/capture.log"; then
  grep DROPCOUNT "$work/capture.log" >&2
  echo "dbc_capture: candump lost frames, the capture is incomplete" >&2
  exit 1
fi
"$py" "$here/decode_capture.py" "$dbc" "$work/capture.log" "$work/run/${name}_iol_firmware.control.csv" 7FF 2>&1 | grep -v "is not supported$"
exit "${PIPESTATUS[0]}"
