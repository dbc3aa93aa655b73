#!/usr/bin/env bash
# Fails when a file of the repository cites a file under docs/ that does not exist, or a
# section anchor (docs/<file>.md#<anchor>) that no heading of that file produces. Inside
# docs/*.md, relative Markdown links ([text](other.md#anchor), [text](#anchor)) are checked too.
# Anchors are GitHub's: the heading text lowercased, ASCII punctuation other than '-' and '_'
# dropped, each space turned into '-', repeats suffixed -1, -2, ...; headings inside fenced code
# blocks do not count.
# Usage: check_doc_links.sh REPOSITORY_ROOT
set -euo pipefail
export LC_ALL=C
root=${1:?usage: check_doc_links.sh REPOSITORY_ROOT}
cd "$root"

# The anchors a Markdown file defines, one per line.
anchors() {
  awk '
    /^[ \t]*(```|~~~)/ { fence = !fence; next }
    fence { next }
    /^#+[ \t]/ {
      text = $0
      sub(/^#+[ \t]+/, "", text); sub(/[ \t]+#*[ \t]*$/, "", text)
      slug = tolower(text)
      gsub(/[!-,.\/:-@[-^`{-~]/, "", slug)   # ASCII punctuation except - and _
      gsub(/ /, "-", slug)
      if (slug in seen) { n = ++seen[slug]; print slug "-" n } else { seen[slug] = 0; print slug }
    }' "$1"
}

failures=0
report() { echo "$1: $2"; failures=$((failures + 1)); }

# check WHERE TARGET_FILE ANCHOR
check() {
  local where=$1 file=$2 anchor=$3
  if [[ ! -f $file ]]; then report "$where" "cites $file, which does not exist"; return; fi
  if [[ -n $anchor ]] && ! anchors "$file" | grep -qxF -- "$anchor"; then
    report "$where" "cites $file#$anchor, but $file has no section with that anchor"
  fi
}

# Build trees (any top-level folder holding a CMakeCache.txt) are not part of the repository.
exclude=(--exclude-dir=.git --exclude-dir='build*' --exclude-dir=runs --exclude-dir=golden)
for dir in */; do [[ -f $dir/CMakeCache.txt ]] && exclude+=("--exclude-dir=${dir%/}"); done

# 1. Citations docs/<path>.md[#anchor] anywhere in the tree (text files; build trees, .git and
#    run outputs left out).
while IFS= read -r hit; do
  where=${hit%%:docs/*}      # file:line
  cite=docs/${hit#*:docs/}
  file=${cite%%#*}
  anchor=""; [[ $cite == *#* ]] && anchor=${cite#*#}
  check "$where" "$file" "$anchor"
done < <(grep -rnIoE "${exclude[@]}" '(^|[^A-Za-z0-9_./-])docs/[A-Za-z0-9_./-]*[A-Za-z0-9_-]\.md(#[A-Za-z0-9_-]+)?' . |
         sed -E 's|^\./||; s|^([^:]*:[0-9]+:)[^d]*|\1|')

# 2. Relative links inside docs/*.md.
if [[ -d docs ]]; then
  while IFS= read -r hit; do
    where=${hit%%:](*}
    link=${hit#*:](}; link=${link%)}
    src=${where%%:*}
    case $link in
      \#*) check "$where" "$src" "${link#\#}" ;;
      *.md|*.md\#*)
        file=$(dirname "$src")/${link%%#*}
        anchor=""; [[ $link == *#* ]] && anchor=${link#*#}
        check "$where" "$file" "$anchor" ;;
    esac
  done < <(grep -rnoE '\]\((#[A-Za-z0-9_-]+|[A-Za-z0-9_./-]+\.md(#[A-Za-z0-9_-]+)?)\)' docs --include='*.md' || true)
fi

if ((failures > 0)); then
  echo "$failures broken citation(s) of docs/"
  exit 1
fi
echo "every citation of docs/ resolves"
