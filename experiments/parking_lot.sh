#!/usr/bin/env bash
# The paper's stated failure mode: cars parked side by side form one
# cluster when clustered by class alone, so when one of them leaves its
# neighbours are removed with it. Class-only vs instance-aware clustering,
# NDT-OM as the reference, on the `parking-lot` scene (tight rows of cars;
# one car of the row next to the aisle gone in 01).
#
#   experiments/parking_lot.sh              simulated `parking-lot` scenes, one per seed
#   experiments/parking_lot.sh DATASET...   folders with sequences/00, 01 and the ground truth of 01
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
VARIANTS=${PARKING_VARIANTS:-ndt-om,c-ndt-om,c-ndt-om+instance-aware}

if [ $# -gt 0 ]; then
  inputs=("$@")
else
  mapfile -t inputs < <(datasets parking-lot)
fi
run_lifelong parking-lot "$VARIANTS" "${inputs[@]}"

summary="$RESULTS/parking-lot-summary.csv"
section="$RESULTS/section-parking-lot.md"
IFS=, read -ra variants <<<"$VARIANTS"
{
  echo "## Parking-lot failure mode: class-only vs instance-aware clusters"
  echo
  echo "Rows of cars 0.5–0.8 m apart (neighbouring cells at 0.6 m), mapped in 00; in 01 one car of the row next to the aisle is gone. *Falsely removed*: cells of cars that stayed, occupied before the update and not after it; *worst moment*: the largest share of one staying car's cells gone after any one scan. Mean ± sd over the seeds."
  echo
  echo "| variant | departed car removed | scans to remove, median | cells of staying cars | falsely removed at end | most falsely removed at once | worst moment of one staying car | staying cars that lost ≥ half at some scan |"
  echo "|---|---:|---:|---:|---:|---:|---:|---:|"
  for v in "${variants[@]}"; do
    printf '| %s | %s of %s | %s | %.0f | %s | %.1f | %s |\n' "$v" \
      "$(summary_value "$summary" "$v" removed)" "$(summary_value "$summary" "$v" seen)" \
      "$(med=$(summary_value "$summary" "$v" scans_to_remove_median); echo "${med:-–}")" \
      "$(summary_value "$summary" "$v" staying_cells_mean)" "$(fmt_metric "$summary" "$v" false_removed 1)" \
      "$(summary_value "$summary" "$v" false_removed_max_mean)" "$(staying_damage "$RESULTS/parking-lot-objects.csv" "$v")"
  done
  echo
  echo "![false removal over the update](parking-lot.png)"
  echo
  cat "$RESULTS/parking-lot.md"
} >"$section"

if have_gnuplot; then
  curve="$RESULTS/parking-lot-curve.csv"
  plot=""
  i=0
  for v in "${variants[@]}"; do
    i=$((i + 1))
    dat="$WORK/parking-$i.dat"
    # Mean over the datasets of the falsely removed cells and the departed car's residual, per scan.
    awk -F, -v v="$v" 'NR > 1 && $2 == v { f[$3] += $7; r[$3] += $4; n[$3]++ }
      END { for (s in n) print s, f[s] / n[s], r[s] / n[s] }' "$curve" | sort -n >"$dat"
    plot="$plot${plot:+, }'$dat' using 1:2 with lines lc $i lw 2 title '$v: staying cars, cells removed', '$dat' using 1:3 with lines lc $i lw 1 dt 2 title '$v: departed car, cells left'"
  done
  gnuplot <<GP
set terminal $(png_terminal 760 420)
set output '$RESULTS/parking-lot.png'
set title 'Parking lot, update with 01 (mean over seeds)'
set xlabel 'scan of 01'
set ylabel 'cells'
set yrange [0:*]
set grid
set key top left font ',9'
plot $plot
GP
fi
log "parking-lot: $section"
