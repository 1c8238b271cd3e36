#!/usr/bin/env bash
# The README's test command: installs what is needed, configures, builds and
# runs the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build=${CNDT_BUILD_DIR:-build}
jobs=${CNDT_JOBS:-$(nproc)}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCNDT_WARNINGS_AS_ERRORS=ON
cmake --build "$build" -j "$jobs"
ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 900
