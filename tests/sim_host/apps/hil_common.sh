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
