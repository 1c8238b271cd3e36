#!/usr/bin/env bash
# The README's test command. Installs what is needed (Debian 12 packages),
# then
#   1. builds everything in Release with warnings as errors and runs the
#      whole suite with ctest (build/);
#   2. builds it again with AddressSanitizer + UndefinedBehaviorSanitizer
#      (LeakSanitizer included) and runs the whole suite there (build-asan/).
# --quick stops after 1. Exits non-zero on the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."
quick=0
for arg in "$@"; do
  case "$arg" in
    --quick) quick=1 ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) echo "test.sh: unknown option $arg (try --help)" >&2; exit 2 ;;
  esac
done
bash scripts/install-deps.sh
jobs=${CNDT_JOBS:-$(nproc)}
start=$(date +%s)

echo "== 1/2 Release build and tests"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCNDT_WARNINGS_AS_ERRORS=ON
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs" --timeout 900
echo "== Release suite passed after $(( $(date +%s) - start )) s"
[ "$quick" -eq 1 ] && exit 0

echo "== 2/2 AddressSanitizer + UndefinedBehaviorSanitizer build and tests"
# The Python module and its tests run in step 1 only (an extension built
# with -fsanitize needs the sanitizer runtime preloaded into python).
# Warnings are errors in step 1 only: GCC 12's flow analysis under
# -fsanitize reports false positives inside libstdc++ (-Wmaybe-uninitialized
# in <regex>), which would fail the build for code that is not wrong.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g1" \
  -DCNDT_SANITIZERS=address,undefined \
  -DCNDT_BUILD_BENCHMARKS=OFF -DCNDT_WARNINGS_AS_ERRORS=OFF -DCNDT_BUILD_PYTHON=OFF
cmake --build build-asan -j "$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs" --timeout 1800
echo "== both suites passed after $(( $(date +%s) - start )) s"
