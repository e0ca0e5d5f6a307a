# Shell functions of the host-in-the-loop test scripts (sourced, not run).

# hil_wait_for_file FILE PID LOG WHAT: waits up to 30 s (process start is slow in user-mode Linux) until FILE
# exists; fails, printing LOG, if PID ended first or the time ran out.
hil_wait_for_file() {
  local file=$1 pid=$2 log=$3 what=$4
  for _ in $(seq 1 600); do
    [[ -e $file ]] && return 0
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.05
  done
  echo "$what did not come up:" >&2
  cat "$log" >&2
  return 1
}

# hil_wait_for_line FILE PATTERN PID: waits up to 60 s until FILE has a line matching PATTERN, or PID ended.
hil_wait_for_line() {
  local file=$1 pattern=$2 pid=$3
  for _ in $(seq 1 1200); do
    grep -q "$pattern" "$file" && return 0
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.05
  done
  grep -q "$pattern" "$file"
}

# hil_scenario SRC OUT DURATION_S [RATE_HZ]: SRC with the run's duration (and RMS window) set, and the control
# rate if given.
hil_scenario() {
  local src=$1 out=$2 duration=$3 rate=${4:-}
  local rate_expr=()
  [[ -n $rate ]] && rate_expr=(-e "s/rate_hz: [0-9.e+]*/rate_hz: $rate/")
  sed -e "s/^duration_s:.*/duration_s: $duration/" "${rate_expr[@]}" \
    -e "s/rms_window_s: *\[[^]]*\]/rms_window_s: [0, $duration]/" "$src" > "$out"
}

# hil_realtime_robot_file SKID_SIM SCENARIO ROBOT CONSUMER_MS: the scenario's robot file for a real-time run on
# user-mode Linux, whose host stalls for seconds under load: the drives' consumer time of the master's
# heartbeat is CONSUMER_MS, and the bounds of the start-up's enable sequence and of the stop's confirmation are
# 10 s of wall time (the robot's defaults, 1 s and 0.5 s, are for a real bus).
hil_realtime_robot_file() {
  local sim=$1 scenario=$2 robot=$3 consumer_ms=$4
  "$sim" robot-config "$scenario" --out "$robot"
  sed -i -e "s/^  master_heartbeat_timeout_ms:.*/  master_heartbeat_timeout_ms: $consumer_ms/" \
    -e "s/^  enable_timeout_ms:.*/  enable_timeout_ms: 10000/" -e "s/^  stop_timeout_ms:.*/  stop_timeout_ms: 10000/" \
    "$robot"
  grep -q "^  enable_timeout_ms: 10000" "$robot"
}
