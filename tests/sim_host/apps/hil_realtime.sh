#!/usr/bin/env bash
# A real-time run over vcan (skid-fw --mode realtime against skid-plant) must complete and print its
# timing statistics. No timing thresholds (the host is not a real-time system).
#   hil_realtime.sh SKID_SIM SKID_FW SKID_PLANT SCENARIO_YAML CONTROLLER DURATION RATE_HZ
# Under user-mode Linux (no CAN in this kernel) every system call is intercepted, so the loop is far
# slower than on a real kernel: the test runs at RATE_HZ (100) and tolerates missed cycles
# (--max-missing 1000) and host stalls of up to 5 s (--heartbeat-timeout-ms 5000, the default is 250 ms);
# it checks that the run completes and reports, not how well it meets deadlines. For the same reason the
# drives' consumer time of the master's heartbeat is 2 s (supervisor.master_heartbeat_timeout_ms, default
# 150 ms) and the stop waits up to 10 s for the drives' report (stop_timeout_ms, default 500 ms): the
# firmware's receive queue can lag the bus by more than 500 ms there.
set -euo pipefail
sim=$1 fw=$2 plant=$3 src=$4 controller=$5 duration=$6 rate=$7
here=$(cd "$(dirname "$0")" && pwd)
source "$here/hil_common.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/hil_rt.XXXXXX")
trap 'rm -rf "$work"' EXIT
name=$(sed -n 's/^name: *//p' "$src")
scenario="$work/$name.yaml"
hil_scenario "$src" "$scenario" "$duration" "$rate"
robot="$work/$name.robot.yaml"
hil_realtime_robot_file "$sim" "$scenario" "$robot" 2000
PLANT_OPTS=--realtime "$here/hil_pair.sh" "$fw" "$plant" "$scenario" "$robot" "$controller" "$work/rt" --mode realtime --max-missing 1000 --heartbeat-timeout-ms 5000 | tee "$work/out.txt"
grep -q "skid-fw: finished" "$work/out.txt"
grep -q "SYNC period jitter .*p99" "$work/out.txt"
grep -q "cycle latency SYNC->targets .*p99" "$work/out.txt"
