#!/usr/bin/env bash
# Installs the build into a fresh prefix, then configures, builds and runs a program of its own
# (consumer/) against the installed package only: find_package(tss), tss::filter, one filter step.
# Usage: check_install.sh BUILD_DIR CONSUMER_SOURCE WORK_DIR [CMAKE_ARGUMENT...]
set -euo pipefail
build=${1:?} consumer=${2:?} work=${3:?}
shift 3
cmake=${CMAKE:-cmake}
rm -rf "$work" && mkdir -p "$work"
prefix=$work/prefix
"$cmake" --install "$build" --prefix "$prefix" > "$work/install.log"
"$prefix/bin/tss" --version
# Nothing of the source or build tree is visible to the consumer: only the prefix.
"$cmake" -S "$consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON "$@" \
  > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
"$cmake" --build "$work/build" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
output=$("$work/build/tss_consumer")
echo "$output"
if [[ $output != "x 0 jerk 20" ]]; then
  echo "expected 'x 0 jerk 20': from rest, far below the reference, the filter's first jerk is U+"
  exit 1
fi
echo "installed package builds and runs a consumer"
