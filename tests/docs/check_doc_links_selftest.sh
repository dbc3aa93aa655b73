#!/usr/bin/env bash
# The checker itself: on a small tree of its own, it accepts good citations and rejects a
# missing file, a missing anchor, a heading inside a code block and a broken relative link.
# Usage: check_doc_links_selftest.sh CHECKER WORK_DIR
set -euo pipefail
checker=${1:?} work=${2:?}
D=docs  # spelled so that the citations below are not citations of this repository
rm -rf "$work" && mkdir -p "$work/docs" "$work/lib"
cat > "$work/docs/a.md" <<'MD'
# Title: the A file (ch.1)
## Known deviations
## Known deviations
## The `tss` command
```
## Not a heading
```
See [b](b.md#section-two) and [here](#known-deviations-1).
MD
printf '# B\n## Section two\n' > "$work/docs/b.md"
expect() {  # expect STATUS CITATION
  printf '// %s\n' "$2" > "$work/lib/x.hpp"
  local status=0
  bash "$checker" "$work" > "$work/out.txt" || status=$?
  if [[ $status != "$1" ]]; then
    echo "'$2': exit status $status, expected $1"; cat "$work/out.txt"; exit 1
  fi
}
expect 0 "${D}/a.md#title-the-a-file-ch1, ${D}/a.md#known-deviations-1 and ${D}/a.md#the-tss-command."
expect 0 "(${D}/b.md#section-two) ${D}/b.md"
expect 1 "${D}/c.md"
expect 1 "${D}/a.md#known-deviation"
expect 1 "${D}/a.md#known-deviations-2"
expect 1 "${D}/a.md#not-a-heading"
printf '// fine\n' > "$work/lib/x.hpp"
printf 'See [b](b.md#no-such).\n' >> "$work/docs/a.md"
if bash "$checker" "$work" > "$work/out.txt"; then echo "broken relative link accepted"; exit 1; fi
echo "checker self-test passed"
