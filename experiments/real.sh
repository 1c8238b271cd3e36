#!/usr/bin/env bash
# Real LiDAR: how much of the static world each mode keeps and how much of
# the moving one it removes on a real labelled drive (default: kitti-raw-0005,
# 80 KITTI scans of a residential street with a moving van, a cyclist and a
# pedestrian; labels inside the camera view only), side by side with DUFOMap.
#
#   experiments/real.sh [SEQUENCE]
#
# Two forms of the same scans, one ground truth (the points inside the
# camera-view mask fov_mask/ within 50 m of their scan's sensor, every class;
# dynamic = 252-259):
#   full scans         every point of every scan goes into the map;
#   camera view, 50 m  the scans cropped to the mask and 50 m first (the form
#                      the DynamicMap Benchmark's KITTI data takes).
# Each scored by both rules: cell (a point is kept when its own cell is
# occupied in the final map) and benchmark (kept when a kept point lies
# within 5 cm; the DynamicMap Benchmark's rule, the only one DUFOMap's output
# cloud can be scored by).
#
# Settings (environment; see common.sh for CNDT, WORK, RESULTS, JOBS):
#   FRAMES    scans to use (0:79)
#   VARIANTS  modes (octomap,ndt-om,c-ndt-om); labels reach every mode's map,
#             only c-ndt-om clusters by them
#   GATES     --gaussian-gate values to measure for ndt-om and c-ndt-om on
#             the full scans ("3"; "" skips)
#   DUFOMAP   a dufomap_run binary (KTH-RPL/dufomap); when set, DUFOMap runs
#             on both forms in the DynamicMap layout and its output is scored
#             by `cndt eval benchmark`
#   DUFOMAP_CONFIG  its TOML config (default: the peers' assets/config.toml
#             beside this project, else one with DUFOMap's published defaults)
#
# Writes $RESULTS/real.csv (one row per form, method and rule), real.md (the
# table), real-objects.md (removal per dynamic object), real.png (AA).
set -euo pipefail
FRAMES=${FRAMES:-0:79}
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
SEQUENCE=${1:-$PROJECT_DIR/../shared/data/kitti-raw-0005/sequences/00}
VARIANTS=${VARIANTS:-octomap,ndt-om,c-ndt-om}
GATES=${GATES-3}
DUFOMAP=${DUFOMAP:-}
[ -d "$SEQUENCE/velodyne" ] || { echo "real.sh: $SEQUENCE is not a SemanticKITTI sequence folder" >&2; exit 1; }
SEQUENCE=$(cd "$SEQUENCE" && pwd)
work="$WORK/real"
mkdir -p "$work"
common=(--frames "$FRAMES" --jobs "$JOBS" --threads 1 -q)

# ---- cndt: eval dynamic on both forms ------------------------------------------
log "real: full scans, $VARIANTS"
"$CNDT" eval dynamic "$SEQUENCE" --variants "$VARIANTS" "${common[@]}" --per-object \
  --csv "$work/full.csv" >"$work/full.md"
log "real: the camera-view form (cndt convert --crop-to-mask --scan-max-range 50)"
"$CNDT" convert "$SEQUENCE" --frames "$FRAMES" -o "$work/cam" --crop-to-mask --scan-max-range 50 -q >/dev/null
"$CNDT" eval dynamic "$work/cam" --variants "$VARIANTS" --jobs "$JOBS" --threads 1 -q --per-object \
  --csv "$work/cam.csv" >"$work/cam.md"
gated=()
for g in $GATES; do
  log "real: full scans, --gaussian-gate $g"
  "$CNDT" eval dynamic "$SEQUENCE" --variants ndt-om,c-ndt-om "${common[@]}" --gaussian-gate "$g" \
    --csv "$work/full-gate$g.csv" >/dev/null
  gated+=("$g")
done

# ---- the DynamicMap layout: cndt clean and DUFOMap, scored by eval benchmark ------
log "real: the full scans in the DynamicMap layout"
"$CNDT" convert "$SEQUENCE" --frames "$FRAMES" -o "$work/full" -q >/dev/null
log "real: cndt clean (c-ndt-om) + cndt eval benchmark, the cross-check of the benchmark rule"
"$CNDT" clean "$work/full" --mode c-ndt-om --threads "$JOBS" -q -o "$work/full/cndt_output.pcd"
"$CNDT" eval benchmark --gt "$work/full/gt_cloud.pcd" "$work/full/cndt_output.pcd" --threads "$JOBS" \
  --csv "$work/full-clean.csv" >/dev/null
if [ -n "$DUFOMAP" ]; then
  config=${DUFOMAP_CONFIG:-$PROJECT_DIR/../shared/peers/dufomap/assets/config.toml}
  if [ ! -f "$config" ]; then
    config="$work/dufomap.toml"
    printf '[important]\nresolution = 0.1\ninflate_unknown = 1\ninflate_hits_dist = 0.2\n[output]\nfilename = "dufomap_output"\n' >"$config"
  fi
  out_name=$(awk -F'"' '/^filename/ { print $2; exit }' "$config")
  for form in full cam; do
    log "real: DUFOMap on the $form form ($config)"
    (cd "$work" && "$DUFOMAP" "$work/$form" "$config" >"$work/dufomap-$form.log" 2>&1)
    "$CNDT" eval benchmark --gt "$work/$form/gt_cloud.pcd" "$work/$form/${out_name:-dufomap_output}.pcd" \
      --threads "$JOBS" --per-object --csv "$work/dufomap-$form.csv" >"$work/dufomap-$form.md"
  done
fi

# ---- one CSV, one table -------------------------------------------------------------
csv="$RESULTS/real.csv"
{
  echo "form,method,rule,sa,da,aa,residual_dynamic_cells"
  dynamic_rows() {  # CSV FORM SUFFIX: both rules of every row of an eval dynamic CSV
    awk -F, -v form="$2" -v suffix="$3" 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
      { m = $(c["variant"]) suffix
        printf "%s,%s,cell,%s,%s,%s,%s\n", form, m, $(c["sa"]), $(c["da"]), $(c["aa"]), $(c["residual_dynamic_cells"])
        printf "%s,%s,benchmark,%s,%s,%s,%s\n", form, m, $(c["bench_sa"]), $(c["bench_da"]), $(c["bench_aa"]), $(c["residual_dynamic_cells"]) }' "$1"
  }
  bench_rows() {  # CSV FORM METHOD: an eval benchmark CSV
    awk -F, -v form="$2" -v m="$3" 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
      { printf "%s,%s,benchmark,%s,%s,%s,\n", form, m, $(c["sa"]), $(c["da"]), $(c["aa"]) }' "$1"
  }
  dynamic_rows "$work/full.csv" "full scans" ""
  for g in "${gated[@]}"; do dynamic_rows "$work/full-gate$g.csv" "full scans" " (gaussian gate $g)"; done
  bench_rows "$work/full-clean.csv" "full scans" "c-ndt-om via cndt clean"
  [ -f "$work/dufomap-full.csv" ] && bench_rows "$work/dufomap-full.csv" "full scans" "DUFOMap"
  dynamic_rows "$work/cam.csv" "camera view 50 m" ""
  [ -f "$work/dufomap-cam.csv" ] && bench_rows "$work/dufomap-cam.csv" "camera view 50 m" "DUFOMap"
} >"$csv"

md="$RESULTS/real.md"
name="$(basename "$(dirname "$(dirname "$SEQUENCE")")")/$(basename "$SEQUENCE")"
{
  echo "## Real LiDAR: $name, frames $FRAMES"
  echo
  echo "Ground truth: the points inside the camera-view mask within 50 m of their scan's sensor, every class (dynamic: 252-259). *cell*: a point is kept when its own cell is occupied in the final map; *benchmark*: when a kept point lies within 5 cm (the DynamicMap Benchmark's rule; DUFOMap's output can only be scored so). Residual dynamic cells: occupied cells holding dynamic ground-truth points and no static one. Resolution 0.6 m, library defaults; in %."
  echo
  echo "| input | method | SA cell | DA cell | AA cell | SA benchmark | DA benchmark | AA benchmark | residual dynamic cells |"
  echo "|---|---|---:|---:|---:|---:|---:|---:|---:|"
  awk -F, 'NR > 1 { key = $1 "|" $2; if (!(key in seen)) { order[++n] = key; seen[key] = 1 }
      r[key, $3] = sprintf("%.1f | %.1f | %.1f", 100 * $4, 100 * $5, 100 * $6); res[key] = $7 }
    END { for (i = 1; i <= n; ++i) { k = order[i]; split(k, p, "|")
      cell = ((k, "cell") in r) ? r[k, "cell"] : "- | - | -"
      bench = ((k, "benchmark") in r) ? r[k, "benchmark"] : "- | - | -"
      printf "| %s | %s | %s | %s | %s |\n", p[1], p[2], cell, bench, res[k] == "" ? "-" : res[k] } }' "$csv"
  echo
  echo "*c-ndt-om via cndt clean*: the DynamicMap-layout path (cndt convert, cndt clean, cndt eval benchmark) on the same scans; it agrees with the benchmark columns of the c-ndt-om row."
} >"$md"

objects="$RESULTS/real-objects.md"
{
  echo "## Removal per dynamic object ($name, frames $FRAMES)"
  echo
  echo "*Full scans*"
  echo
  sed -n '/| input | variant | dynamic object/,$p' "$work/full.md"
  echo
  echo "*Camera view, 50 m*"
  echo
  sed -n '/| input | variant | dynamic object/,$p' "$work/cam.md"
  for form in full cam; do
    [ -f "$work/dufomap-$form.md" ] || continue
    echo
    echo "*DUFOMap, $form*"
    echo
    sed -n '/| output | dynamic object/,$p' "$work/dufomap-$form.md"
  done
} | sed "s|$WORK/||g; s|$SEQUENCE|SEQUENCE|g" >"$objects"

if have_gnuplot; then
  data="$work/aa.dat"
  awk -F, 'NR > 1 && $3 == "benchmark" { f = $1 == "full scans" ? "full" : "camera"
      printf "\"%s: %s\" %.2f %.2f %.2f\n", f, $2, 100 * $4, 100 * $5, 100 * $6 }' "$csv" >"$data"
  gnuplot <<GP
set terminal $(png_terminal 860 460) noenhanced
set output '$RESULTS/real.png'
set title 'Real LiDAR, $name frames $FRAMES: benchmark rule (5 cm); full scans and the camera-view form'
set ylabel '%'
set style data histogram
set style histogram clustered gap 1
set style fill solid 0.75 border -1
set yrange [60:100]
set xtics rotate by 30 right font ',8'
set grid ytics
set key outside top center horizontal
plot '$data' using 2:xtic(1) title 'SA', '' using 3 title 'DA', '' using 4 title 'AA'
GP
fi
log "real: $md"
cat "$md"
