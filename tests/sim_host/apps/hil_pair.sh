#!/usr/bin/env bash
# One host-in-the-loop run over vcan: skid-plant on the scenario in the background, skid-fw on the robot file
# in the foreground, both on $SKID_VCAN_IFACE (tools/with-vcan sets it). Fails if either process fails or
# times out.
#   hil_pair.sh SKID_FW SKID_PLANT SCENARIO ROBOT_FILE CONTROLLER OUT_DIR [skid-fw options...]
# $PLANT_OPTS (word-split) adds skid-plant options, e.g. PLANT_OPTS=--realtime.
# Lock-step: skid-plant lets its nodes' time run on after --master-silence-s of wall time without a frame (a
# dead firmware, docs/hil.md); the default is the drives' consumer time of the master's heartbeat (150 ms),
# shorter than the stalls of a loaded host under user-mode Linux, so the pair passes $MASTER_SILENCE_S
# (default 20 s): a stall then never stops the drives.
set -euo pipefail
source "$(cd "$(dirname "$0")" && pwd)/hil_common.sh"
fw=$1 plant=$2 scenario=$3 robot=$4 controller=$5 out=$6
shift 6
iface=${SKID_VCAN_IFACE:-vcan0}
mkdir -p "$out"
ready=$(mktemp -u "${TMPDIR:-/tmp}/hil_ready.XXXXXX")
"$plant" "$scenario" --iface "$iface" --controller "$controller" --out "$out" --exit-on-stop \
  --idle-timeout-s 60 --ready-file "$ready" --master-silence-s "${MASTER_SILENCE_S:-20}" ${PLANT_OPTS:-} \
  > "$out/plant.log" 2>&1 &
plant_pid=$!
if ! hil_wait_for_file "$ready" "$plant_pid" "$out/plant.log" "hil_pair: skid-plant"; then
  kill "$plant_pid" 2>/dev/null || true
  exit 1
fi
rm -f "$ready"
fw_rc=0
"$fw" "$robot" --iface "$iface" --controller "$controller" --out "$out" "$@" > "$out/fw.log" 2>&1 || fw_rc=$?
plant_rc=0
wait "$plant_pid" || plant_rc=$?
cat "$out/fw.log"
cat "$out/plant.log"
if [[ $fw_rc != 0 || $plant_rc != 0 ]]; then
  echo "hil_pair: skid-fw exit $fw_rc, skid-plant exit $plant_rc" >&2
  exit 1
fi
