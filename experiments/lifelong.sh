#!/usr/bin/env bash
# Lifelong update (the paper's Fig. of a departed vehicle, measured): a map
# of traversal 00 updated scan by scan with traversal 01; residual cells of
# every object that left, the scans needed to remove it once its former
# place is seen, and cells wrongly removed from objects that stayed. Each
# mode at eta 0.2 and 0.5.
#
#   experiments/lifelong.sh              simulated `lifelong` scenes, one per seed
#   experiments/lifelong.sh DATASET...   folders with sequences/00 and 01 in one world frame and the
#                                        ground truth of 01 (objects.csv, boxes.csv) as `cndt sim` writes it
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
VARIANTS=${LIFELONG_VARIANTS:-octomap,ndt-om,c-ndt-om,c-ndt-om+instance-aware,ndt-om+eta=0.5,c-ndt-om+eta=0.5,c-ndt-om+instance-aware+eta=0.5}

if [ $# -gt 0 ]; then
  inputs=("$@")
else
  mapfile -t inputs < <(datasets lifelong)
fi
run_lifelong lifelong "$VARIANTS" "${inputs[@]}"

csv="$RESULTS/lifelong.csv"
objects="$RESULTS/lifelong-objects.csv"
summary="$RESULTS/lifelong-summary.csv"
section="$RESULTS/section-lifelong.md"
IFS=, read -ra variants <<<"$VARIANTS"

eta_of() { case "$1" in *eta=0.5*) echo 0.5 ;; octomap*) echo "–" ;; *) echo 0.2 ;; esac; }
paper() {
  case "$1" in
    c-ndt-om) echo "4" ;; ndt-om) echo "> 150" ;; c-ndt-om+eta=0.5) echo "2" ;; ndt-om+eta=0.5) echo "120" ;;
    *) echo "–" ;;
  esac
}

{
  echo "## Lifelong update: departed objects (paper: pictures only)"
  echo
  after=$(awk -F, -v c="$(column "$csv" scans_after)" 'NR == 2 { print $c; exit }' "$csv")
  echo "A map of traversal 00 updated scan by scan with traversal 01 ($after scans). An object's cells: occupied cells inside its ground-truth box (grown by half a cell diagonal) whose majority label is its class and instance. Its place is *seen* in a scan with ≥ 10 rays through its former cells (rays that would have met it had it stayed); *scans to remove* count from the first such scan, that scan included; objects still holding cells after the last scan are *not removed*. Objects pooled over the seeds."
  echo
  echo "| eta | variant | departed (seen) | removed | scans to remove, median [range] | residual cells left | paper |"
  echo "|---|---|---:|---:|---:|---:|---:|"
  for v in "${variants[@]}"; do
    dep=$(summary_value "$summary" "$v" departed)
    seen=$(summary_value "$summary" "$v" seen)
    rem=$(summary_value "$summary" "$v" removed)
    med=$(summary_value "$summary" "$v" scans_to_remove_median)
    lo=$(summary_value "$summary" "$v" scans_to_remove_min)
    hi=$(summary_value "$summary" "$v" scans_to_remove_max)
    frac=$(summary_value "$summary" "$v" residual_final_fraction)
    scans="–"
    [ -n "$med" ] && scans="$med [$lo–$hi]"
    printf '| %s | %s | %s (%s) | %s | %s | %.1f %% | %s |\n' "$(eta_of "$v")" "$v" "$dep" "$seen" "$rem" "$scans" \
      "$(awk -v f="$frac" 'BEGIN { print 100 * f }')" "$(paper "$v")"
  done
  echo
  echo "Paper: C-NDT-OM removed a departed vehicle in 4 scans at eta 0.2 where NDT-OM kept parts of it after more than 150; 2 vs 120 scans at eta 0.5 (one vehicle, read off figures)."
  echo
  echo "Per departed object that was mapped: scans to remove, and in brackets the scans that saw its place until then (a glimpse through a gap is not a look); *never*: cells left after the last scan in brackets. First seen: the scan of 01 that first saw its former place; cells: before the update (first variant)."
  echo
  header="| dataset | object | cells | first seen |"
  rule="|---|---|---:|---:|"
  for v in "${variants[@]}"; do
    header="$header $v |"
    rule="$rule---:|"
  done
  echo "$header"
  echo "$rule"
  awk -F, -v list="$VARIANTS" '
    BEGIN { nv = split(list, vs, ",") }
    NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
    $(col["kind"]) != "departed" { next }
    $(col["initial_cells"]) > 0 { mapped[$1 SUBSEP $(col["instance"])] = 1 }
    {
      key = $1 SUBSEP $(col["instance"])
      if (!(key in seen)) { seen[key] = 1; order[++n] = key; name[key] = $(col["class"]) " " $(col["instance"]); ds[key] = $1 }
      v = $(col["variant"])
      cells[key, v] = $(col["initial_cells"])
      first[key] = $(col["first_seen_scan"])
      s = $(col["scans_to_remove"]); left = $(col["final_cells"]); looks = $(col["seen_scans"])
      out[key, v] = ($(col["initial_cells"]) == 0) ? "–" : (s == -1) ? "never (" left ")" : s " (" looks ")"
    }
    END {
      for (i = 1; i <= n; ++i) {
        k = order[i]; d = ds[k]; sub(".*/", "", d)
        if (!(k in mapped)) continue
        line = "| " d " | " name[k] " | " cells[k, vs[1]] " | " (first[k] < 0 ? "never" : first[k]) " |"
        for (j = 1; j <= nv; ++j) line = line " " out[k, vs[j]] " |"
        print line
      }
    }' "$objects"
  echo
  echo "Objects that stayed, from the same runs. *Falsely removed*: their cells occupied before the update and not after the last scan (mean ± sd over the seeds); *worst moment*: the largest share of one staying object's cells gone after any one scan (objects of ≥ 10 cells), and how many lost at least half at some scan, pooled over the seeds."
  echo
  echo "| eta | variant | staying cells before | falsely removed at end | worst moment (object) | staying objects that lost ≥ half at some scan |"
  echo "|---|---|---:|---:|---:|---:|"
  for v in "${variants[@]}"; do
    printf '| %s | %s | %.0f | %s | %s |\n' "$(eta_of "$v")" "$v" "$(summary_value "$summary" "$v" staying_cells_mean)" \
      "$(fmt_metric "$summary" "$v" false_removed 1)" "$(staying_damage "$objects" "$v")"
  done
  echo
  echo "The table \`cndt eval lifelong\` printed (arrivals: cells of objects that arrived, mapped by the end):"
  echo
  cat "$RESULTS/lifelong.md"
  echo
  echo "![removal curves, eta 0.2](lifelong-eta0.2.png)"
  echo
  echo "![removal curves, eta 0.5](lifelong-eta0.5.png)"
} >"$section"

if have_gnuplot; then
  curves="$RESULTS/lifelong-curve-mean.csv"
  for eta in 0.2 0.5; do
    plot=""
    i=0
    for v in "${variants[@]}"; do
      e=$(eta_of "$v")
      [ "$e" = "$eta" ] || [ "$e" = "–" ] || continue
      i=$((i + 1))
      dat="$WORK/curve-$i-$eta.dat"
      split_curve "$curves" "$v" "$dat"
      [ -s "$dat" ] || continue
      plot="$plot${plot:+, }'$dat' using 1:3:4 with filledcurves lc $i fs transparent solid 0.12 notitle, '$dat' using 1:2 with lines lc $i lw 2 title '$v'"
    done
    [ -n "$plot" ] || continue
    gnuplot <<GP
set terminal $(png_terminal 760 420)
set output '$RESULTS/lifelong-eta$eta.png'
set title "Departed objects: cells left (eta $eta; line: mean, band: min-max over objects and seeds)"
set xlabel 'scans since the former place was first seen'
set ylabel '% of the cells before the update'
set yrange [0:105]
set xrange [-1:*]
set grid
set key top right
plot $plot
GP
  done
fi
log "lifelong: $section"
