#!/usr/bin/env bash
# Prints the md5 sums of a fixed set of maps built by a cndt binary: every
# update mode, one and two threads, on simulated and real data. Two builds
# of the library that must give the same maps (a refactoring, a port) must
# print the same lines; diff the outputs of the two binaries.
#
#   scripts/map-fingerprints.sh [CNDT_BINARY] [WORK_DIR] > fingerprints.txt
#
# The real data is read from ../shared/data beside the repository (or from
# $CNDT_DATA); lines whose data is absent are printed as "missing".
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cndt="${1:-$repo/build/tools/cndt}"
work="${2:-$(mktemp -d)}"
data="${CNDT_DATA:-$repo/../shared/data}"
mkdir -p "$work"
cndt="$(cd "$(dirname "$cndt")" && pwd)/$(basename "$cndt")"

sum() { md5sum "$1" | cut -d' ' -f1; }

# Simulated input, made by the binary under test (its bytes are part of the
# fingerprint: a change to the simulator shows up here first).
"$cndt" sim --preset high-dynamic --seed 7 --scans 30 -o "$work/hd" -q > /dev/null
"$cndt" sim --preset lifelong --seed 7 --scans 20 -o "$work/ll" -q > /dev/null
for f in $(cd "$work" && find hd ll -type f | LC_ALL=C sort); do
  echo "$(sum "$work/$f")  sim:$f"
done

build() {  # NAME INPUT [map options...]
  local name="$1" input="$2"
  shift 2
  "$cndt" map "$input" -q -o "$work/$name.ot" "$@"
  echo "$(sum "$work/$name.ot")  $name"
}

hd_seq="$(find "$work/hd" -type d -name velodyne -printf '%h\n' | LC_ALL=C sort | head -n 1)"
ll_seqs=($(find "$work/ll" -type d -name velodyne -printf '%h\n' | LC_ALL=C sort))
for mode in octomap ndt-om c-ndt-om; do
  for threads in 1 2; do
    t="--threads $threads"
    build "hd-$mode-t$threads" "$hd_seq" --mode "$mode" $t
    build "ll0-$mode-t$threads" "${ll_seqs[0]}" --mode "$mode" $t
    "$cndt" map "${ll_seqs[1]}" -q --update "$work/ll0-$mode-t$threads.ot" -o "$work/ll1-$mode-t$threads.ot" $t
    echo "$(sum "$work/ll1-$mode-t$threads.ot")  ll1-$mode-t$threads (--update)"
    if [ -d "$data/semantickitti/sequences/00" ]; then
      build "kitti00-$mode-t$threads" "$data/semantickitti/sequences/00" --pose identity -r 0.2 --mode "$mode" $t
    else
      echo "missing  kitti00-$mode-t$threads"
    fi
    if [ -d "$data/kitti-raw-0005/sequences/00" ]; then
      build "raw0005-$mode-t$threads" "$data/kitti-raw-0005/sequences/00" --frames 0:20 --mode "$mode" $t
    else
      echo "missing  raw0005-$mode-t$threads"
    fi
  done
done
