#!/usr/bin/env bash
# Ablation: what each design choice of C-NDT-OM buys. The lifelong figures
# (simulated `lifelong`) and the density (simulated `high-dynamic`) with
# each membership test (Beta-binomial, the paper's Pearson p-value, the
# reference code's chi-square density) and with each of the three update
# rules of docs/design.md switched off in turn.
#
#   experiments/ablation.sh    simulated scenes, one per seed
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
VARIANTS=${ABLATION_VARIANTS:-c-ndt-om,c-ndt-om+pearson,c-ndt-om+chi2-density,c-ndt-om+share-all,c-ndt-om+no-ghosts,c-ndt-om+keep-new-occupants,ndt-om}

mapfile -t lifelong < <(datasets lifelong)
run_lifelong ablation-lifelong "$VARIANTS" "${lifelong[@]}"
mapfile -t dynamic < <(for d in $(datasets high-dynamic); do echo "$d/sequences/00"; done)
run_dynamic ablation-high-dynamic "$VARIANTS" "${dynamic[@]}"

life="$RESULTS/ablation-lifelong-summary.csv"
dyn="$RESULTS/dynamic-ablation-high-dynamic-summary.csv"
section="$RESULTS/section-ablation.md"
IFS=, read -ra variants <<<"$VARIANTS"
what() {
  case "$1" in
    c-ndt-om) echo "default: Beta-binomial membership, rules 1-3 on" ;;
    *+pearson) echo "membership: the paper's Pearson chi-square p-value" ;;
    *+chi2-density) echo "membership: the reference code's chi-square density" ;;
    *+share-all) echo "rule 1 off: all evidence shared, not only decisive" ;;
    *+no-ghosts) echo "rule 2 off: vacated members cleared at once" ;;
    *+keep-new-occupants) echo "rule 3 off: a new occupant stays in the old cluster" ;;
    ndt-om) echo "no clusters (NDT-OM)" ;;
    *) echo "" ;;
  esac
}
{
  echo "## Ablation: membership tests and the three update rules"
  echo
  echo "Lifelong columns on the \`lifelong\` scene (eta 0.2, objects pooled over the seeds), density and SA/DA on \`high-dynamic\`; mean ± sd over the seeds."
  echo
  echo "| variant | what changes | departed removed (seen) | scans to remove, median [range] | residual left | staying cells mapped before the update | staying cells falsely removed | worst moment of one staying object | density (cells/scan) | SA % | DA % |"
  echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
  for v in "${variants[@]}"; do
    med=$(summary_value "$life" "$v" scans_to_remove_median)
    scans="–"
    [ -n "$med" ] && scans="$med [$(summary_value "$life" "$v" scans_to_remove_min)–$(summary_value "$life" "$v" scans_to_remove_max)]"
    printf '| %s | %s | %s (%s) | %s | %.1f %% | %.0f | %s | %s | %s | %s | %s |\n' "$v" "$(what "$v")" \
      "$(summary_value "$life" "$v" removed)" "$(summary_value "$life" "$v" seen)" "$scans" \
      "$(awk -v f="$(summary_value "$life" "$v" residual_final_fraction)" 'BEGIN { print 100 * f }')" \
      "$(summary_value "$life" "$v" staying_cells_mean)" \
      "$(fmt_metric "$life" "$v" false_removed 1)" "$(staying_damage "$RESULTS/ablation-lifelong-objects.csv" "$v" | cut -d'|' -f1)" \
      "$(fmt_metric "$dyn" "$v" density 3)" \
      "$(fmt_metric "$dyn" "$v" sa 2)" "$(fmt_metric "$dyn" "$v" da 2)"
  done
  echo
  echo "![ablation](ablation.png)"
} >"$section"

if have_gnuplot; then
  data="$WORK/ablation.dat"
  : >"$data"
  for v in "${variants[@]}"; do
    echo "$v $(awk -v f="$(summary_value "$life" "$v" residual_final_fraction)" 'BEGIN { print 100 * f }') $(summary_value "$life" "$v" false_removed_mean) $(summary_value "$life" "$v" false_removed_sd) $(summary_value "$dyn" "$v" density_mean) $(summary_value "$dyn" "$v" density_min) $(summary_value "$dyn" "$v" density_max)" >>"$data"
  done
  gnuplot <<GP
set terminal $(png_terminal 900 420)
set output '$RESULTS/ablation.png'
set multiplot layout 1,3 title 'Ablation (lifelong and high-dynamic scenes)'
set style data histogram
set style fill solid 0.75 border -1
set boxwidth 0.8
set xtics rotate by 35 right font ',8'
set grid ytics
unset key
set yrange [0:*]
set style histogram clustered gap 1
set title 'departed cells left at the end (%)' font ',10'
plot '$data' using 2:xtic(1) lc 1
set style histogram errorbars gap 1 lw 1
set title 'staying cells falsely removed (+-sd)' font ',10'
plot '$data' using 3:4:xtic(1) lc 2
set title 'dynamic-cell density (min-max)' font ',10'
plot '$data' using 5:6:7:xtic(1) lc 3
unset multiplot
GP
fi
log "ablation: $section"
