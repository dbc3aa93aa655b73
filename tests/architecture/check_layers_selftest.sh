#!/usr/bin/env bash
# The checker itself: on a small tree of its own, it accepts includes downwards and within a
# module, and rejects a planted upward include, an include of a folder that is no module, a
# module the drawing does not name and a TSS_BLOCKS order that differs from the drawing.
# Usage: check_layers_selftest.sh CHECKER WORK_DIR
set -euo pipefail
checker=${1:?} work=${2:?}
rm -rf "$work" && mkdir -p "$work/docs" "$work/lib/low" "$work/lib/high"
cat > "$work/docs/architecture.md" <<'MD'
# Architecture
## Layer order
```
 high ....... the top
   |
 low ........ the bottom
```
## Modules
```
 other ...... not a layer: outside the section
```
MD
printf 'set(TSS_BLOCKS low high)\n' > "$work/lib/CMakeLists.txt"
printf '#pragma once\n#include <vector>\n' > "$work/lib/low/a.hpp"
printf '#include "low/a.hpp"\n' > "$work/lib/low/a.cpp"
printf '#pragma once\n#include "low/a.hpp"\n#include "high/c.hpp"\n' > "$work/lib/high/b.hpp"
printf '#pragma once\n' > "$work/lib/high/c.hpp"
expect() {  # expect STATUS WHAT
  local status=0
  bash "$checker" "$work" > "$work/out.txt" || status=$?
  if [[ $status != "$1" ]]; then
    echo "$2: exit status $status, expected $1"; cat "$work/out.txt"; exit 1
  fi
}
expect 0 "a tree that follows the order"
printf '#include "low/a.hpp"\n  #  include "high/b.hpp"\n' > "$work/lib/low/a.cpp"
expect 1 "an upward include from a source"
grep -q 'lib/low/a.cpp:2: low includes high' "$work/out.txt" || { echo "not named:"; cat "$work/out.txt"; exit 1; }
printf '#include "low/a.hpp"\n' > "$work/lib/low/a.cpp"
printf '#pragma once\n#include "high/c.hpp"\n' > "$work/lib/low/d.hpp"
expect 1 "an upward include from a header"
rm "$work/lib/low/d.hpp"
printf '#pragma once\n#include "other/e.hpp"\n' > "$work/lib/low/d.hpp"
expect 1 "an include of a folder that is no module"
rm "$work/lib/low/d.hpp"
mkdir "$work/lib/other"
expect 1 "a module the drawing does not name"
rmdir "$work/lib/other"
printf 'set(TSS_BLOCKS high low)\n' > "$work/lib/CMakeLists.txt"
expect 1 "TSS_BLOCKS in another order"
printf 'set(TSS_BLOCKS low high)\n' > "$work/lib/CMakeLists.txt"
expect 0 "the tree restored"
echo "checker self-test passed"
