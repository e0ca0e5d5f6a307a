#!/usr/bin/env bash
# skid-sim config-doc on a copy of a committed doc: --check passes on it as committed, fails (exit 1, naming the
# region and the command that regenerates it) once a generated line is changed, and --write restores it.
#   config_doc_test.sh DOC.md SKID_SIM...   (SKID_SIM may be prefixed by an emulator, e.g. qemu-aarch64 -L ...)
set -euo pipefail
doc=$1
sim=("${@:2}")
work=$(mktemp -d "${TMPDIR:-/tmp}/config_doc.XXXXXX")
trap 'rm -rf "$work"' EXIT
cp "$doc" "$work/doc.md"
"${sim[@]}" config-doc --check "$work/doc.md"
sed -i 's/^| `vehicle.mass_kg` | \(.*\) | 116 |/| `vehicle.mass_kg` | \1 | 117 |/' "$work/doc.md"
grep -q '| 117 |' "$work/doc.md" || { echo "config_doc_test: the test's edit did not apply"; exit 1; }
rc=0
"${sim[@]}" config-doc --check "$work/doc.md" 2> "$work/err.txt" || rc=$?
cat "$work/err.txt"
[[ $rc == 1 ]] || { echo "config_doc_test: --check on a changed doc exited $rc, expected 1"; exit 1; }
grep -q "the generated region 'robot-keys' differs from the parameter tables" "$work/err.txt"
grep -q "regenerate with: skid-sim config-doc --write $work/doc.md" "$work/err.txt"
"${sim[@]}" config-doc --write "$work/doc.md"
cmp "$doc" "$work/doc.md"
echo "config_doc_test: PASS"
