#!/usr/bin/env bash
# tools/compare-sweeps: (1) a hand-made pair of sweep CSVs, whose figures are worked out by hand below; (2) a real
# sweep against itself, whose percentiles must be those of skid-sim's own summary.csv and whose ratios are all 1;
# (3) two sweeps of different draws are refused.
#   compare_sweeps.sh COMPARE_SWEEPS SKID_SIM SCENARIO
set -euo pipefail
cmp_tool=$1 sim=$2 scenario=$3
work=$(mktemp -d "${TMPDIR:-/tmp}/compare_sweeps.XXXXXX")
trap 'rm -rf "$work"' EXIT
cols=completed,failure,rms_x_m,rms_y_m,rms_theta_rad,rms_position_m,peak_abs_F1_n,peak_abs_F2_nm
printf '%s\n' "# skid-sim sweep x.yaml" "run,controller,terrain.mu,$cols" \
  0,iol,0.6,1,,0,0,0,1.0,0,0 1,iol,0.7,1,,0,0,0,2.0,0,0 2,iol,0.8,1,,0,0,0,3.0,0,0 3,iol,0.9,1,,0,0,0,4.0,0,0 \
  0,dfl,0.6,1,,0,0,0,1.0,0,0 1,dfl,0.7,1,,0,0,0,2.0,0,0 > "$work/base.csv"
printf '%s\n' "run,controller,terrain.mu,$cols" \
  0,iol,0.6,1,,0,0,0,0.5,0,0 1,iol,0.7,1,,0,0,0,2.2,0,0 2,iol,0.8,1,,0,0,0,3.009,0,0 3,iol,0.9,1,,0,0,0,4.0,0,0 \
  0,dfl,0.6,0,diverged,,,,,, 1,dfl,0.7,1,,0,0,0,1.0,0,0 > "$work/other.csv"
out=$("$cmp_tool" "$work/base.csv" "$work/other.csv")
# iol: ratios 0.5, 1.1, 1.003, 1 -> worse than 1: two, than 1.01 and 1.05: one (1.1, run 1); the median ratio
# (type 7) is 1.0015. Base RMS 1..4: p50 2.5, p95 3 + 0.85 = 3.85; other 0.5, 2.2, 3.009, 4: p50 2.6045,
# p95 3.009 + 0.85 * 0.991 = 3.85135. dfl: run 0 failed in other; run 1 alone: ratio 0.5.
want_iol='iol               4     0 / 0     2.5000 / 3.8500 / 4.0000 2.6045 / 3.8513 / 4.0000       2 /     1 /     1     1.002   1.100      1'
want_dfl='dfl               2     0 / 1     2.0000 / 2.0000 / 2.0000 1.0000 / 1.0000 / 1.0000       0 /     0 /     0     0.500   0.500      1'
grep -qxF "$want_iol" <<< "$out" || { echo "compare_sweeps: iol line"; echo "$out"; exit 1; }
grep -qxF "$want_dfl" <<< "$out" || { echo "compare_sweeps: dfl line"; echo "$out"; exit 1; }
# --count-worse: iol above 1.01 once (1.1) and above 1 twice; dfl's run failed in other alone counts.
[[ $("$cmp_tool" "$work/base.csv" "$work/other.csv" --count-worse 1.01) == $'dfl 1\niol 1' ]] ||
  { echo "compare_sweeps: --count-worse 1.01"; exit 1; }
[[ $("$cmp_tool" "$work/base.csv" "$work/other.csv" --count-worse 1) == $'dfl 1\niol 2' ]] ||
  { echo "compare_sweeps: --count-worse 1"; exit 1; }
# --list-worse: the same runs, the failure first, then the ratios largest first (1.1 = 2.2 / 2, 1.003 = 3.009 / 3).
[[ $("$cmp_tool" "$work/base.csv" "$work/other.csv" --list-worse 1) == $'dfl 0 failed\niol 1 1.1000\niol 2 1.0030' ]] ||
  { echo "compare_sweeps: --list-worse 1"; exit 1; }
[[ $("$cmp_tool" "$work/base.csv" "$work/other.csv" --list-worse 1.05) == $'dfl 0 failed\niol 1 1.1000' ]] ||
  { echo "compare_sweeps: --list-worse 1.05"; exit 1; }

# A real sweep (2 s of the scenario) against itself: the percentiles are the sweep report's.
sed 's/^duration_s: .*/duration_s: 2/; s/rms_window_s: \[.*\]/rms_window_s: [0, 2]/' "$scenario" > "$work/short.yaml"
args=("$work/short.yaml" --controller iol --vary terrain.mu=0.5:0.9 --vary initial_state.theta_rad=0:0.3 --runs 7
      --quiet --threads 2)
"$sim" sweep "${args[@]}" --seed 5 --out "$work/a" > /dev/null
line=$("$cmp_tool" "$work/a/sweep.csv" "$work/a/sweep.csv" | grep '^iol')
report=$(awk -F, '$1 == "iol" && $5 == "rms_position_m" { printf "%.4f / %.4f / %.4f", $6, $7, $8 }' "$work/a/summary.csv")
[[ -n $report ]] || { echo "compare_sweeps: no rms_position_m row in summary.csv"; exit 1; }
grep -qF "$report $report       0 /     0 /     0     1.000   1.000" <<< "$line" ||
  { echo "compare_sweeps: against itself: $line (the report: $report)"; exit 1; }

# Other draws (another seed) are not paired.
"$sim" sweep "${args[@]}" --seed 6 --out "$work/b" > /dev/null
if "$cmp_tool" "$work/a/sweep.csv" "$work/b/sweep.csv" > /dev/null 2> "$work/err"; then
  echo "compare_sweeps: different draws were compared"; exit 1
fi
grep -q "not the same draws" "$work/err" || { echo "compare_sweeps: $(cat "$work/err")"; exit 1; }
echo PASS
