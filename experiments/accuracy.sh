#!/usr/bin/env bash
# Static and dynamic accuracy as the DynamicMap Benchmark defines them,
# point-wise over every labelled point of the sequence: SA = static points
# inside an occupied cell / static points, DA = moving-class points not
# inside one / moving-class points, AA = sqrt(SA * DA). Measured on the same
# maps as density.sh (reused when density.sh ran first with the same settings).
#
#   experiments/accuracy.sh               simulated high-dynamic and low-dynamic scenes
#   experiments/accuracy.sh SEQUENCE...   labelled sequences
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
VARIANTS=${DENSITY_VARIANTS:-octomap,ndt-om,c-ndt-om}

run_dynamic_groups "$VARIANTS" "$@"

section="$RESULTS/section-accuracy.md"
IFS=, read -ra variants <<<"$VARIANTS"
{
  echo "## Static and dynamic accuracy (DynamicMap Benchmark, point-wise)"
  echo
  echo "Every labelled point of the sequence in the world frame; kept if an occupied cell contains it. SA = kept static points / static points, DA = removed moving-class points / moving-class points, AA = √(SA·DA); in %, mean ± sd over the inputs. The paper reports no SA/DA."
  echo
  echo "| scene | variant | SA % | DA % | AA % |"
  echo "|---|---|---:|---:|---:|"
  for g in "${groups[@]}"; do
    s="$RESULTS/dynamic-$g-summary.csv"
    for v in "${variants[@]}"; do
      printf '| %s | %s | %s | %s | %s |\n' "$g" "$v" "$(fmt_metric "$s" "$v" sa 2)" "$(fmt_metric "$s" "$v" da 2)" "$(fmt_metric "$s" "$v" aa 2)"
    done
  done
  echo
  echo "![SA, DA and AA](accuracy.png)"
} >"$section"

if have_gnuplot; then
  data="$WORK/accuracy.dat"
  : >"$data"
  for g in "${groups[@]}"; do
    s="$RESULTS/dynamic-$g-summary.csv"
    for v in "${variants[@]}"; do
      echo "$g/$v $(summary_value "$s" "$v" sa_mean) $(summary_value "$s" "$v" sa_sd) $(summary_value "$s" "$v" da_mean) $(summary_value "$s" "$v" da_sd) $(summary_value "$s" "$v" aa_mean) $(summary_value "$s" "$v" aa_sd)" >>"$data"
    done
  done
  gnuplot <<GP
set terminal $(png_terminal 760 400)
set output '$RESULTS/accuracy.png'
set title 'Point-wise accuracy (bars: mean, whiskers: +-1 sd over seeds)'
set ylabel '%'
set style data histogram
set style histogram errorbars gap 2 lw 1
set style fill solid 0.75 border -1
set yrange [0:105]
set xtics rotate by 25 right font ',8'
set key outside top center horizontal
set grid ytics
plot '$data' using 2:3:xtic(1) title 'SA', '' using 4:5 title 'DA', '' using 6:7 title 'AA'
GP
fi
log "accuracy: $section"
