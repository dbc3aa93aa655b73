#!/usr/bin/env bash
# Sets everything up and runs every test: the unit and property tests (ctest), the same tests
# built with AddressSanitizer and UndefinedBehaviorSanitizer (less the long ones: the filter
# against its LP optimum, the TSS against TOPP-RA and the uniform slow-down, the TSS on random paths),
# and the regression check of every scenario against its golden trace.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
(cd build && ctest --output-on-failure -j"$(nproc)")
TSS_BUILD_DIR=build-asan scripts/setup.sh -DTSS_SANITIZE=ON -DTSS_BUILD_BENCHMARKS=OFF
(cd build-asan && ctest --output-on-failure -j"$(nproc)" -E 'FilterOptimality|TimeOptimality|UniformSlowdown|RandomPaths')
./build/app/tss check
