#!/usr/bin/env bash
# The localization experiment (the paper's third): do
# maps built with C-NDT-OM localize a vehicle as well as NDT-OM's?
#
# For every seed: simulate the `lifelong` preset (traversals 00 and 01 of one
# boulevard; parked cars leave and arrive in between), build a map of
# traversal 00 in each mode, and localize traversal 01 in it with NDT-MCL
# and noisy simulated odometry, from two starts:
#   known   the start pose known to +-1 m and +-0.1 rad (--init-box 2
#           --init-yaw-range 0.2), TRACK_PARTICLES particles;
#   global  the default initialisation: uniform over 20 m x 20 m and all
#           headings, GLOBAL_PARTICLES particles (10x as many drawn).
# Then the filter's speed on one map: updates per second with 250 and 1000
# particles on 1 and 2 threads.
#
#   experiments/localization/run.sh
#
# Settings (environment):
#   CNDT              the cndt binary (build/tools/cndt)
#   SEEDS             simulator seeds, one dataset each ("1 2 3 4 5")
#   SCANS             scans per traversal (0: the preset's 120)
#   MODES             map modes ("octomap ndt-om c-ndt-om")
#   THREADS           threads of every run (2)
#   TRACK_PARTICLES   particles of the known-start runs (250)
#   GLOBAL_PARTICLES  particles of the global-start runs (1000)
#   SPEED             1: also measure updates/s (1)
#   WORK              simulated data, about 0.6 GB per seed at a time
#                     (a fresh folder in ${TMPDIR:-/tmp}); removed unless KEEP_WORK=1
#   RESULTS           where the CSV, Markdown and PNG go (experiments/localization/results)
#
# Outputs: localization.csv (one row per run), localization.md (the table),
# localization-ate.png (box plot of the unaligned ATE RMSE per mode),
# speed.csv. The defaults take about 6 minutes on 2 cores.
set -euo pipefail

HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
PROJECT_DIR=$(cd "$HERE/../.." && pwd)
CNDT=${CNDT:-$PROJECT_DIR/build/tools/cndt}
SEEDS=${SEEDS:-"1 2 3 4 5"}
SCANS=${SCANS:-0}
MODES=${MODES:-"octomap ndt-om c-ndt-om"}
THREADS=${THREADS:-2}
TRACK_PARTICLES=${TRACK_PARTICLES:-250}
GLOBAL_PARTICLES=${GLOBAL_PARTICLES:-1000}
SPEED=${SPEED:-1}
KEEP_WORK=${KEEP_WORK:-0}
RESULTS=${RESULTS:-$HERE/results}
SETTLED_M=0.5  # a run has settled from the first scan after which its error stays below this
LOST_M=2.0

if [ ! -x "$CNDT" ]; then
  echo "localization experiment: no cndt binary at $CNDT; build it (cmake --build build --target cndt) or set CNDT" >&2
  exit 1
fi
if [ -z "${WORK:-}" ]; then
  WORK=$(mktemp -d "${TMPDIR:-/tmp}/cndt-localization.XXXXXX")
fi
mkdir -p "$WORK" "$RESULTS"
cleanup() { [ "$KEEP_WORK" = 1 ] || rm -rf "$WORK"; }
trap cleanup EXIT

log() { echo "[$(date +%H:%M:%S)] $*" >&2; }
start_s=$(date +%s)

# value KEY FILE: the number after KEY in a `cndt localize` ATE file.
value() { awk -v k="$1" '$1 == k { print $2 }' "$2"; }

# settling ERRORS_FILE: "settled_scan rmse_after final_error" from the
# per-scan errors (settled_scan = scans when the last error is above SETTLED_M).
settling() {
  awk -v lim="$SETTLED_M" '
    !/^#/ { e[n++] = $4 }
    END {
      s = n
      for (k = n - 1; k >= 0 && e[k] <= lim; --k) s = k
      sum = 0
      for (k = s; k < n; ++k) sum += e[k] * e[k]
      printf "%d %s %.6f\n", s, (s < n ? sprintf("%.6f", sqrt(sum / (n - s))) : "NA"), e[n - 1]
    }' "$1"
}

csv="$RESULTS/localization.csv"
echo "seed,mode,start,particles,scans,rmse_m,aligned_rmse_m,mean_m,median_m,max_m,lost_scans,lost_fraction,settled_scan,rmse_after_settling_m,final_error_m,odometry_rmse_m,updates_per_s,map_gaussians" >"$csv"

for seed in $SEEDS; do
  sim="$WORK/sim-$seed"
  log "seed $seed: simulating lifelong ($([ "$SCANS" = 0 ] && echo "default" || echo "$SCANS") scans per traversal)"
  "$CNDT" sim --preset lifelong --seed "$seed" --scans "$SCANS" -o "$sim" -q >/dev/null
  for mode in $MODES; do
    map="$WORK/map-$seed-$mode.ot"
    log "seed $seed: map of traversal 00, $mode"
    "$CNDT" map "$sim/sequences/00" --mode "$mode" -o "$map" --threads "$THREADS" -q
    for start in known global; do
      if [ "$start" = known ]; then
        particles=$TRACK_PARTICLES
        init=(--init-box 2 --init-yaw-range 0.2)
      else
        particles=$GLOBAL_PARTICLES
        init=()
      fi
      run="$WORK/run-$seed-$mode-$start"
      log "seed $seed: localizing traversal 01 in the $mode map, $start start, $particles particles"
      "$CNDT" localize --map "$map" "$sim/sequences/01" -o "$run.txt" --ate-out "$run.ate.txt" \
        --errors-out "$run.errors.txt" --particles "$particles" "${init[@]}" --threads "$THREADS" \
        --seed "$seed" --odom-seed "$seed" --lost-threshold "$LOST_M" >"$run.out" 2>"$run.log"
      gaussians=$(sed -n 's/^map: .*m, \([0-9]*\) Gaussians.*/\1/p' "$run.out")
      read -r settled after final < <(settling "$run.errors.txt")
      a="$run.ate.txt"
      echo "$seed,$mode,$start,$particles,$(value poses "$a"),$(value rmse_m "$a"),$(value aligned_rmse_m "$a"),$(value mean_m "$a"),$(value median_m "$a"),$(value max_m "$a"),$(value lost "$a"),$(value lost_fraction "$a"),$settled,$after,$final,$(value odometry_rmse_m "$a"),$(value updates_per_s "$a"),$gaussians" >>"$csv"
    done
  done
  # Keep the first seed's data for the speed runs.
  if [ "$SPEED" != 1 ] || [ "$seed" != "$(echo "$SEEDS" | awk '{ print $1 }')" ]; then
    [ "$KEEP_WORK" = 1 ] || rm -rf "$sim"
  fi
done

# ---- speed ---------------------------------------------------------------------
speed_csv="$RESULTS/speed.csv"
if [ "$SPEED" = 1 ]; then
  first=$(echo "$SEEDS" | awk '{ print $1 }')
  echo "particles,threads,updates_per_s,scans" >"$speed_csv"
  mode=$(echo "$MODES" | awk '{ print $NF }')
  for particles in 250 1000; do
    for threads in 1 2; do
      log "speed: $particles particles, $threads threads ($mode map, seed $first)"
      run="$WORK/speed-$particles-$threads"
      "$CNDT" localize --map "$WORK/map-$first-$mode.ot" "$WORK/sim-$first/sequences/01" -o "$run.txt" \
        --ate-out "$run.ate.txt" --particles "$particles" --init-box 2 --init-yaw-range 0.2 \
        --threads "$threads" -q
      echo "$particles,$threads,$(value updates_per_s "$run.ate.txt"),$(value poses "$run.ate.txt")" >>"$speed_csv"
    done
  done
  [ "$KEEP_WORK" = 1 ] || rm -rf "$WORK/sim-$first"
fi

# ---- the table -------------------------------------------------------------------
md="$RESULTS/localization.md"
nseeds=$(echo "$SEEDS" | wc -w)
{
  echo "Localization of traversal 01 of the \`lifelong\` preset in maps of traversal 00, NDT-MCL with noisy"
  echo "simulated odometry (5 % of each increment, 0.001 rad/m of yaw drift), seeds $SEEDS ($nseeds runs per row),"
  echo "resolution 0.6 m, $THREADS threads. ATE = 2D translation error against the ground truth, RMSE over all scans"
  echo "(mean over the seeds, worst seed in brackets); lost = scans with error > $LOST_M m; settled = first scan after"
  echo "which the error stays below $SETTLED_M m; lost runs = runs whose last scan is > $LOST_M m off."
  echo
  echo "| start | map | particles | ATE RMSE (m) | aligned RMSE (m) | median (m) | max (m) | lost scans | lost runs | settled after (scans) | RMSE after settling (m) | odometry alone RMSE (m) | updates/s |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
  for start in known global; do
    for mode in $MODES; do
      awk -F, -v s="$start" -v m="$mode" -v lost_m="$LOST_M" '
        $2 == m && $3 == s {
          n++; p = $4; scans += $5
          r += $6; if ($6 > rmax) rmax = $6
          al += $7; med += $9; if ($10 > mx) mx = $10
          lost += $11; if ($15 > lost_m) lruns++
          st += $13; if ($13 > stmax) stmax = $13
          if ($14 != "NA") { aft += $14; na++ }
          odo += $16; ups += $17
        }
        END {
          if (n == 0) exit
          printf "| %s | %s | %d | %.3f [%.3f] | %.3f | %.3f | %.3f | %d / %d | %d / %d | %.1f [%d] | %s | %.3f | %.1f |\n",
            s, m, p, r / n, rmax, al / n, med / n, mx, lost, scans, lruns, n, st / n, stmax,
            (na ? sprintf("%.3f", aft / na) : "–"), odo / n, ups / n
        }' "$csv"
    done
  done
  if [ "$SPEED" = 1 ]; then
    echo
    echo "Filter speed (updates per second of \`NdtMcl::update\`, scan reading excluded; known start, $(echo "$MODES" | awk '{ print $NF }') map, seed $(echo "$SEEDS" | awk '{ print $1 }')):"
    echo
    echo "| particles | 1 thread | 2 threads |"
    echo "|---|---|---|"
    for particles in 250 1000; do
      awk -F, -v p="$particles" '$1 == p && $2 == 1 { one = $3 } $1 == p && $2 == 2 { two = $3 }
        END { printf "| %d | %.1f | %.1f |\n", p, one, two }' "$speed_csv"
    done
  fi
  echo
  echo "Generated by \`experiments/localization/run.sh\` on $(date -u +%Y-%m-%d) ($(nproc) cores) in $(( $(date +%s) - start_s )) s."
} >"$md"

# ---- the box plot ------------------------------------------------------------------
png="$RESULTS/localization-ate.png"
if command -v gnuplot >/dev/null; then
  gnuplot <<EOF
set terminal pngcairo size 1000,480 font ",11"
set output "$png"
set datafile separator ","
modes = "$MODES"
n = words(modes)
set multiplot layout 1,2 title "NDT-MCL in maps of lifelong traversal 00, localizing 01 (seeds $SEEDS)"
set style fill solid 0.35 border -1
set style boxplot outliers pointtype 7
set style data boxplot
set boxwidth 0.5
set xrange [0.4:n + 0.6]
set xtics () nomirror
do for [i=1:n] { set xtics add (word(modes, i) i) }
set ylabel "ATE RMSE, unaligned (m)"
set grid ytics
set yrange [0:*]
set title "known start (±1 m, ±0.1 rad), $TRACK_PARTICLES particles"
plot for [i=1:n] "$csv" every ::1 using (i):((strcol(2) eq word(modes, i) && strcol(3) eq "known") ? column(6) : 1/0) \
     notitle lc i
set title "global start (20 m x 20 m, all headings), $GLOBAL_PARTICLES particles"
plot for [i=1:n] "$csv" every ::1 using (i):((strcol(2) eq word(modes, i) && strcol(3) eq "global") ? column(6) : 1/0) \
     notitle lc i
unset multiplot
EOF
else
  log "gnuplot not found: no box plot"
fi

log "done in $(( $(date +%s) - start_s )) s: $md, $csv, $png"
cat "$md"
