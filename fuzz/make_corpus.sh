#!/usr/bin/env bash
# Seed corpora for the fuzz targets: the real files of ../shared/data (cut
# to 16 KiB so the fuzzer explores structure, not bulk), small hand-made
# inputs, real maps of the tiny scan in each mode, and the regression
# inputs kept in tests/corpus/<target>/.
#   make_corpus.sh DATA_DIR REGRESSION_DIR OUT_DIR CNDT_EXE
set -euo pipefail
data=$1 regression=$2 out=$3 cndt=$4
rm -rf "$out"
mkdir -p "$out"/{fuzz_ot,fuzz_kitti,fuzz_pcd,fuzz_scan_graph,fuzz_log2graph,fuzz_xyz}
# seed TARGET FILE SELECTOR_BYTE (octal, or "" for none)
seed() {
  local dest="$out/$1/$(basename "$2")"
  { [ -n "$3" ] && printf "\\$3"; head -c 16384 "$2"; } > "$dest"
}
seed fuzz_kitti "$data/semantickitti-tiny/sequences/00/velodyne/000000.bin" 000   # .bin
seed fuzz_kitti "$data/semantickitti-tiny/sequences/00/labels/000000.label" 311   # .label, 50 points
seed fuzz_pcd "$data/pcd/251370668.pcd" ""
seed fuzz_scan_graph "$data/octomap/spherical_scan.graph" ""
seed fuzz_xyz "$data/octomap/scan.dat.bz2" 001                                    # bzip2
{ printf '\000'; bzcat "$data/octomap/scan.dat.bz2" 2>/dev/null | head -c 4096 || true; } > "$out/fuzz_xyz/scan.dat"
printf 'NODE 1 0 -0.5 0 0 0.1\n0.1 0.2 0.3\n1 2 3\nNODE 0 0 0 0 0 0\n4 5 6\n' > "$out/fuzz_log2graph/small.log"
printf '\0021 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0.5 0 1 0 0 0 0 1 0\n' > "$out/fuzz_kitti/poses.txt"
printf '\003P0: 1 0 0 0 0 1 0 0 0 0 1 0\nTr: 0 -1 0 0 0 0 -1 0 1 0 0 0\n' > "$out/fuzz_kitti/calib.txt"
for mode in octomap ndt-om c-ndt-om; do
  "$cndt" map "$data/semantickitti-tiny/sequences/00" --pose identity --mode "$mode" \
    --resolution 0.5 --quiet -o "$out/fuzz_ot/tiny-$mode.ot" > /dev/null
done
# OctoMap's own map files, which the reader opens too: a .bt and its export.
seed fuzz_ot "$data/octomap/geb079.bt" ""
"$cndt" export "$out/fuzz_ot/tiny-octomap.ot" -o "$out/fuzz_ot/tiny-octomap.bt" -q > /dev/null
if [ -d "$regression" ]; then
  for dir in "$regression"/*/; do
    t=$(basename "$dir")
    mkdir -p "$out/$t"
    cp "$dir"* "$out/$t/" 2>/dev/null || true
  done
fi
echo "corpora in $out: $(find "$out" -type f | wc -l) files"
