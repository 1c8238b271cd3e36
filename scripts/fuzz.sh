#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs each for SECONDS
# (default 600), two at a time. Findings land in build-fuzz/findings/<target>/;
# add each crashing input to tests/corpus/<target>/ as a regression test.
#   scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
build=build-fuzz
command -v clang++ >/dev/null || { echo "fuzz.sh: needs clang (apt-get install clang libclang-rt-14-dev)" >&2; exit 1; }
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCNDT_BUILD_FUZZERS=ON \
  -DCNDT_BUILD_TESTS=OFF -DCNDT_BUILD_BENCHMARKS=OFF >/dev/null
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_ot fuzz_kitti fuzz_pcd fuzz_scan_graph fuzz_log2graph fuzz_xyz)
cmake --build "$build" -j "$(nproc)" --target "${targets[@]}" cndt
cmake --build "$build" --target fuzz_corpus
run() {
  local t=$1
  mkdir -p "$build/findings/$t" "$build/work/$t"
  cp -rn "$build/fuzz/corpus/$t/." "$build/work/$t/" 2>/dev/null || true
  echo "fuzz.sh: $t for ${seconds}s"
  "$build/fuzz/$t" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=4096 -timeout=20 \
    -artifact_prefix="$build/findings/$t/" -print_final_stats=1 "$build/work/$t" \
    > "$build/findings/$t.log" 2>&1 || echo "fuzz.sh: $t stopped with a finding, see $build/findings/$t.log"
  grep -E "stat::number_of_executed_units|cov:" "$build/findings/$t.log" | tail -2 || true
}
jobs=$(nproc)
for t in "${targets[@]}"; do
  run "$t" &
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n; done
done
wait
echo "fuzz.sh: done; findings (if any) in $build/findings/"
ls -l "$build"/findings/*/ 2>/dev/null | grep -v "^total" || true
