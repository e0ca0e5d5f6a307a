#!/usr/bin/env bash
# The robot's binary links nothing of the simulator: no symbol of skid::sim:: or skid::emu:: (sim_host) in it.
#   skid_fw_symbols.sh NM BINARY
# Exit 0 when clean, 1 listing the offending symbols. The check must see the binary's symbols at all: a
# binary without any skid:: symbol (stripped, or nm failing) is an error too, not a pass.
set -euo pipefail
nm_tool=$1 binary=$2
symbols=$("$nm_tool" -C "$binary")
if ! grep -q "skid::" <<<"$symbols"; then
  echo "skid_fw_symbols: no skid:: symbol in $binary: cannot check (stripped?)" >&2
  exit 1
fi
found=$(grep -E "skid::(sim|emu)::" <<<"$symbols" || true)
if [[ -n $found ]]; then
  echo "skid_fw_symbols: $binary holds $(wc -l <<<"$found") simulator symbols (skid::sim::, skid::emu::), e.g.:" >&2
  head -5 <<<"$found" >&2
  exit 1
fi
echo "skid_fw_symbols: $binary holds no skid::sim:: or skid::emu:: symbol"
