#!/usr/bin/env bash
# The cleaning settings (cndt clean's defaults, cndt map --cleaning) and
# their ablation, on the real drive and on simulated scenes, scored by the
# DynamicMap Benchmark's definition (50 m, every class, the 5 cm rule) and
# by the stricter cell rule:
#
#   experiments/cleaning.sh
#
# Rows, each the recommended set with one part changed:
#   c-ndt-om+cleaning               the recommended set (0.2 m, p_miss 0.49,
#                                   clamp -30, pose refinement, gate 3 sigma
#                                   with a 3 cm noise floor)
#   ndt-om+cleaning                 the same without clusters
#   ...+no-refine                   scans inserted at their given poses
#   ...+p-miss=0.4                  the mapping default's free evidence
#   ...+clamp-min=-10               the mapping default's free clamp
#   ...+eta=0.1                     half the NDT pass evidence
#   gate off                        --gaussian-gate 0 (occupancy alone)
#   0.6 m                           the mapping resolution
#   c-ndt-om (mapping defaults)     0.6 m, no refinement, gate off: before
#
# Settings (environment; see common.sh for CNDT, WORK, RESULTS, JOBS):
#   REAL      the real sequence (../shared/data/kitti-raw-0005/sequences/00)
#   PRESETS   simulated presets with exact poses ("high-dynamic low-dynamic"),
#             seed 1
#   SLAM_PRESETS  simulated presets whose poses carry SLAM-like error
#             (`cndt sim --pose-error slam`; "high-dynamic"): the recommended
#             set, without refinement, and ndt-om
#
# Writes $RESULTS/cleaning.csv (one row per dataset, variant and rule) and
# $RESULTS/cleaning.md.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
REAL=${REAL:-$PROJECT_DIR/../shared/data/kitti-raw-0005/sequences/00}
PRESETS=${PRESETS:-high-dynamic low-dynamic}
SLAM_PRESETS=${SLAM_PRESETS-high-dynamic}
work="$WORK/cleaning"
mkdir -p "$work"

simulate() {  # simulate PRESET POSE_ERROR: prints the sequence folder
  local dir="$work/sim-$1-$2"
  if [ ! -f "$dir/.complete" ] || [ "$CNDT" -nt "$dir/.complete" ]; then
    rm -rf "$dir"
    log "cleaning: simulating $1 (seed 1, pose error $2)"
    "$CNDT" sim --preset "$1" --seed 1 --pose-error "$2" -o "$dir" -q >/dev/null
    touch "$dir/.complete"
  fi
  echo "$dir/sequences/00"
}
datasets=("real:$REAL")
for preset in $PRESETS; do datasets+=("$preset:$(simulate "$preset" none)"); done

ablation="c-ndt-om+cleaning,ndt-om+cleaning,c-ndt-om+cleaning+no-refine,c-ndt-om+cleaning+p-miss=0.4"
ablation+=",c-ndt-om+cleaning+clamp-min=-10,c-ndt-om+cleaning+eta=0.1"
common=(--jobs "$JOBS" --threads 1 -q)
csv="$RESULTS/cleaning.csv"
echo "dataset,variant,rule,sa,da,aa,residual_dynamic_cells,ms_per_scan" >"$csv"
rows() {  # CSV DATASET SUFFIX
  awk -F, -v d="$2" -v suffix="$3" 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
    { v = $(c["variant"]) suffix; ms = 1000 * $(c["map_seconds"]) / $(c["scans"])
      printf "%s,%s,benchmark,%s,%s,%s,%s,%.0f\n", d, v, $(c["bench_sa"]), $(c["bench_da"]), $(c["bench_aa"]), $(c["residual_dynamic_cells"]), ms
      printf "%s,%s,cell,%s,%s,%s,%s,%.0f\n", d, v, $(c["sa"]), $(c["da"]), $(c["aa"]), $(c["residual_dynamic_cells"]), ms }' "$1"
}
for entry in "${datasets[@]}"; do
  name=${entry%%:*}
  path=${entry#*:}
  tag=$(echo "$name" | tr -c 'a-z0-9\n' '-')
  log "cleaning: $name, the recommended set and its ablation (0.2 m)"
  "$CNDT" eval dynamic "$path" -r 0.2 --variants "$ablation" "${common[@]}" --csv "$work/$tag.csv" >/dev/null
  rows "$work/$tag.csv" "$name" ""
  log "cleaning: $name, gate off"
  "$CNDT" eval dynamic "$path" -r 0.2 --variants c-ndt-om+cleaning --gaussian-gate 0 "${common[@]}" \
    --csv "$work/$tag-nogate.csv" >/dev/null
  rows "$work/$tag-nogate.csv" "$name" " (gate off)"
  log "cleaning: $name, 0.6 m and the mapping defaults"
  "$CNDT" eval dynamic "$path" -r 0.6 --variants c-ndt-om+cleaning,c-ndt-om "${common[@]}" \
    --csv "$work/$tag-06.csv" >/dev/null
  rows "$work/$tag-06.csv" "$name" " (0.6 m)"
done >>"$csv"
# The benchmark's own form of the real drive: the camera view within 50 m.
log "cleaning: real, camera view 50 m"
"$CNDT" convert "$REAL" -o "$work/cam" --crop-to-mask --scan-max-range 50 -q >/dev/null
"$CNDT" eval dynamic "$work/cam" -r 0.2 --variants c-ndt-om+cleaning,ndt-om+cleaning "${common[@]}" \
  --csv "$work/cam.csv" >/dev/null
rows "$work/cam.csv" "real (camera view 50 m)" "" >>"$csv"
for preset in $SLAM_PRESETS; do
  path=$(simulate "$preset" slam)
  log "cleaning: $preset with SLAM pose error"
  "$CNDT" eval dynamic "$path" -r 0.2 --variants c-ndt-om+cleaning,c-ndt-om+cleaning+no-refine,ndt-om+cleaning \
    "${common[@]}" --csv "$work/$preset-slam.csv" >/dev/null
  rows "$work/$preset-slam.csv" "$preset (slam poses)" ""
done >>"$csv"
# The mapping defaults are scored as `cndt map` builds them: occupancy alone.
for entry in "${datasets[@]}"; do
  name=${entry%%:*}
  path=${entry#*:}
  tag=$(echo "$name" | tr -c 'a-z0-9\n' '-')
  "$CNDT" eval dynamic "$path" -r 0.6 --variants c-ndt-om --gaussian-gate 0 "${common[@]}" \
    --csv "$work/$tag-defaults.csv" >/dev/null
  rows "$work/$tag-defaults.csv" "$name" " (0.6 m; mapping defaults; gate off)"
done >>"$csv"

md="$RESULTS/cleaning.md"
{
  echo "## The cleaning settings and their ablation"
  echo
  echo "Scored by the DynamicMap Benchmark's definition (every point within 50 m of its scan's sensor, every class, inside the camera-view mask where the sequence has one; dynamic = 252-259). *benchmark*: kept when a kept point lies within 5 cm; *cell*: kept when its own cell keeps it. Resolution 0.2 m unless named. Real: kitti-raw-0005 frames 0-79, full scans, poses as shipped. Simulated: seed 1, 120 scans. In %; residual dynamic cells: occupied cells holding dynamic ground-truth points and no static one. ms/scan: wall time of building the map (pose refinement included) with two runs at a time, one thread each; bench/ measures speed, this only shows the order of magnitude."
  echo
  echo "| dataset | variant | SA | DA | AA | SA cell | DA cell | AA cell | residual dynamic cells | ms/scan (map) |"
  echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"
  awk -F, 'NR > 1 { key = $1 "|" $2; if (!(key in seen)) { order[++n] = key; seen[key] = 1 }
      r[key, $3] = sprintf("%.2f | %.2f | %.2f", 100 * $4, 100 * $5, 100 * $6); res[key] = $7; ms[key] = $8 }
    END { for (i = 1; i <= n; ++i) { k = order[i]; split(k, p, "|")
      printf "| %s | %s | %s | %s | %s | %s |\n", p[1], p[2], r[k, "benchmark"], r[k, "cell"], res[k], ms[k] } }' "$csv"
} >"$md"
log "cleaning: $md"
cat "$md"
