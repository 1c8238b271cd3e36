#!/usr/bin/env bash
# Paper Tables I-II: dynamic-cell density (occupied cells whose majority
# label is a moving class, per scan) of each mode.
#
#   experiments/density.sh               simulated high-dynamic and low-dynamic scenes, one per seed
#   experiments/density.sh SEQUENCE...   labelled sequences (e.g. SemanticKITTI .../sequences/01 .../04)
#
# Writes $RESULTS/dynamic-PRESET.csv (one row per sequence and mode), its
# -summary.csv, section-density.md and density.png.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
VARIANTS=${DENSITY_VARIANTS:-octomap,ndt-om,c-ndt-om}

run_dynamic_groups "$VARIANTS" "$@"

# What the paper reported (KITTI 01/04 high-dynamic, 05/07 low-dynamic; mean).
paper() {
  case "$1/$2" in
    high-dynamic/ndt-om) echo 4.004 ;; high-dynamic/c-ndt-om) echo 2.595 ;;
    low-dynamic/ndt-om) echo 0.238 ;; low-dynamic/c-ndt-om) echo 0.293 ;;
    *) echo "–" ;;
  esac
}

section="$RESULTS/section-density.md"
{
  echo "## Dynamic-cell density (paper Tables I–II)"
  echo
  echo "Occupied cells whose majority label is a moving class (252–259), divided by the scans; mean ± sd [min–max] over the inputs. Lower is better: fewer traces of traffic left in the map."
  echo
  echo "| scene | variant | runs | dynamic cells | density (cells/scan) | paper (KITTI) |"
  echo "|---|---|---:|---:|---:|---:|"
  IFS=, read -ra variants <<<"$VARIANTS"
  for g in "${groups[@]}"; do
    s="$RESULTS/dynamic-$g-summary.csv"
    for v in "${variants[@]}"; do
      runs=$(summary_value "$s" "$v" runs)
      cells=$(summary_value "$s" "$v" dynamic_cells_mean)
      printf '| %s | %s | %s | %.0f | %s | %s |\n' "$g" "$v" "$runs" "$cells" "$(fmt_metric "$s" "$v" density 3)" "$(paper "$g" "$v")"
    done
  done
  echo
  for g in "${groups[@]}"; do
    s="$RESULTS/dynamic-$g-summary.csv"
    n=$(summary_value "$s" ndt-om density_mean)
    c=$(summary_value "$s" c-ndt-om density_mean)
    [ -n "$n" ] && [ -n "$c" ] || continue
    awk -v g="$g" -v n="$n" -v c="$c" 'BEGIN {
      rel = n > 0 ? 100 * (c - n) / n : 0
      printf "- %s: C-NDT-OM %.3f vs NDT-OM %.3f cells/scan (%+.0f %%): C-NDT-OM %s.\n", g, c, n, rel,
             c < n ? "keeps fewer dynamic cells" : "keeps more dynamic cells (worse)" }'
    # How many of the seeds agree with the mean.
    csv="$RESULTS/dynamic-$g.csv"
    awk -F, -v g="$g" 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
      { d[$1, $(col["variant"])] = $(col["density"]); inputs[$1] = 1 }
      END { for (k in inputs) { n++; if (d[k, "c-ndt-om"] < d[k, "ndt-om"]) lower++ }
            printf "  (lower in %d of %d %s inputs)\n", lower, n, g }' "$csv"
  done
  echo
  echo "Paper: C-NDT-OM 2.595 vs NDT-OM 4.004 on KITTI 01/04 (high-dynamic); on 05/07 (low-dynamic) NDT-OM was slightly better, 0.238 vs 0.293. The simulated scenes are not KITTI: compare the direction and the ratio, not the absolute values (they scale with traffic density and scan count)."
  echo
  echo "![dynamic-cell density](density.png)"
  echo
  echo "Full tables (with SA/DA and occupied cells):"
  for g in "${groups[@]}"; do
    echo
    echo "*$g*"
    echo
    cat "$RESULTS/dynamic-$g.md"
  done
} >"$section"

if have_gnuplot; then
  data="$WORK/density.dat"
  IFS=, read -ra variants <<<"$VARIANTS"
  : >"$data"
  for g in "${groups[@]}"; do
    s="$RESULTS/dynamic-$g-summary.csv"
    line="$g"
    for v in "${variants[@]}"; do
      line="$line $(summary_value "$s" "$v" density_mean) $(summary_value "$s" "$v" density_min) $(summary_value "$s" "$v" density_max)"
    done
    echo "$line" >>"$data"
  done
  plot="plot '$data' using 2:3:4:xtic(1) title '${variants[0]}'"
  for i in $(seq 1 $((${#variants[@]} - 1))); do
    plot="$plot, '' using $((2 + 3 * i)):$((3 + 3 * i)):$((4 + 3 * i)) title '${variants[$i]}'"
  done
  gnuplot <<GP
set terminal $(png_terminal 640 400)
set output '$RESULTS/density.png'
set title 'Dynamic-cell density (bars: mean, whiskers: min-max over seeds)'
set ylabel 'moving-class cells per scan'
set style data histogram
set style histogram errorbars gap 2 lw 1
set style fill solid 0.75 border -1
set boxwidth 0.9
set key top right
set yrange [0:*]
set grid ytics
$plot
GP
fi
log "density: $section"
