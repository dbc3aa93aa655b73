#!/usr/bin/env bash
# Fails when a file in a lower layer of lib/ includes a header of a higher layer. The layer order
# is the one drawn in docs/architecture.md#layer-order (the lines "module ..... what it is", top
# layer first); lib/CMakeLists.txt must add the modules in the same order, lowest first
# (TSS_BLOCKS), and every folder of lib/ must be one of them.
# Usage: check_layers.sh REPOSITORY_ROOT
set -euo pipefail
export LC_ALL=C
root=${1:?usage: check_layers.sh REPOSITORY_ROOT}
cd "$root"

# The modules of the drawing, lowest layer first.
mapfile -t layers < <(awk '
  /^## / { in_section = ($0 == "## Layer order"); next }
  in_section && /^```/ { if (fence) exit; fence = 1; next }
  in_section && fence && match($0, /^ *[a-z_]+ \.\.+ /) { split(substr($0, RSTART, RLENGTH), w, " "); print w[1] }
' docs/architecture.md | tac)
if ((${#layers[@]} == 0)); then
  echo "docs/architecture.md: no layer drawing under '## Layer order'"
  exit 1
fi

failures=0
report() { echo "$1"; failures=$((failures + 1)); }

blocks=$(sed -nE 's/^set\(TSS_BLOCKS (.*)\)$/\1/p' lib/CMakeLists.txt)
if [[ $blocks != "${layers[*]}" ]]; then
  report "lib/CMakeLists.txt: TSS_BLOCKS is '$blocks', but docs/architecture.md draws (lowest first) '${layers[*]}'"
fi

declare -A rank
for i in "${!layers[@]}"; do rank[${layers[$i]}]=$i; done
for dir in lib/*/; do
  module=$(basename "$dir")
  [[ -n ${rank[$module]+x} ]] || report "lib/$module: a module the layer order of docs/architecture.md does not name"
done

# Every #include "module/..." of every file of lib/.
while IFS=: read -r file line text; do
  module=${file#lib/}; module=${module%%/*}
  target=$(sed -E 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"([^"/]*)\/.*/\1/' <<< "$text")
  [[ -n ${rank[$module]+x} ]] || continue
  if [[ -z ${rank[$target]+x} ]]; then
    report "$file:$line: includes \"$target/...\", which is not a module of lib/"
  elif ((rank[$target] > rank[$module])); then
    report "$file:$line: $module includes $target, a higher layer"
  fi
done < <(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"[^"/]+/' lib --include='*.hpp' --include='*.cpp' || true)

if ((failures > 0)); then
  echo "$failures violation(s) of the layer order"
  exit 1
fi
echo "every include of lib/ follows the layer order (${layers[*]})"
