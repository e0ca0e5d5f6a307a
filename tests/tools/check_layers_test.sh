#!/usr/bin/env bash
# tools/check-layers on hand-made trees: a clean tree passes; an include of a higher layer, of an undeclared
# folder, of a HAL implementation and an allocating standard header each fail with the file and line named.
#   check_layers_test.sh PYTHON CHECK_LAYERS
set -euo pipefail
py=$1 check=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
layers=(config= math=config model=math control=model canopen=config,hal)
mkdir -p "$tmp/ok/math" "$tmp/ok/model" "$tmp/ok/control" "$tmp/ok/canopen"
printf '#include <cmath>\n' >"$tmp/ok/math/a.hpp"
printf '#include "math/a.hpp"\n#include "config/c.hpp"\n' >"$tmp/ok/model/m.hpp"
printf '#include "model/m.hpp"\n#include "math/a.hpp"\n' >"$tmp/ok/control/k.hpp"
printf '#include "hal/can_frame.hpp"\n' >"$tmp/ok/canopen/p.hpp"
"$py" "$check" --root "$tmp/ok" --layers "${layers[@]}"

expect_fail() {  # tree, expected text
  local out
  if out=$("$py" "$check" --root "$1" --layers "${layers[@]}" 2>&1); then
    echo "FAIL: $1 passed"; exit 1
  fi
  grep -qF -- "$2" <<<"$out" || { echo "FAIL: expected '$2' in:"; echo "$out"; exit 1; }
}
cp -r "$tmp/ok" "$tmp/up"; printf '#include "control/k.hpp"\n' >>"$tmp/up/model/m.hpp"
expect_fail "$tmp/up" "model/m.hpp:3: layer 'model' includes \"control/k.hpp\""
cp -r "$tmp/ok" "$tmp/side"; printf '\n#include "canopen/p.hpp"\n' >>"$tmp/side/control/k.hpp"
expect_fail "$tmp/side" "control/k.hpp:4: layer 'control' includes \"canopen/p.hpp\""
cp -r "$tmp/ok" "$tmp/hal"; printf '#include "hal/clock.hpp"\n' >>"$tmp/hal/control/k.hpp"
expect_fail "$tmp/hal" "control/k.hpp:3: layer 'control' includes \"hal/clock.hpp\""
cp -r "$tmp/ok" "$tmp/halimpl"; printf '#include "hal/linux/socketcan_bus.hpp"\n' >>"$tmp/halimpl/canopen/p.hpp"
expect_fail "$tmp/halimpl" "canopen/p.hpp:2: \"hal/linux/socketcan_bus.hpp\" is an implementation of the HAL"
cp -r "$tmp/ok" "$tmp/heap"; printf '#include <vector>\n' >>"$tmp/heap/math/a.hpp"
expect_fail "$tmp/heap" "math/a.hpp:2: <vector> is not allowed"
cp -r "$tmp/ok" "$tmp/undeclared"; mkdir "$tmp/undeclared/sim"; printf '\n' >"$tmp/undeclared/sim/s.hpp"
expect_fail "$tmp/undeclared" "folder 'sim' is not a declared layer"
echo "PASS"
