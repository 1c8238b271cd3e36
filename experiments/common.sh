# Shared by the experiment scripts (sourced, not run). Settings come from
# the environment, with defaults that fit experiments/run_all.sh into 20
# minutes on 2 cores:
#
#   CNDT     the cndt binary (default: the first of build*/tools/cndt found)
#   SEEDS    simulator seeds, one dataset each ("1 2 3")
#   SCANS    scans per traversal (0: each preset's default, 120 or 100)
#   JOBS     runs at a time (2); each run is one map on one thread
#   WORK     where simulated datasets go (${TMPDIR:-/tmp}/cndt-experiments);
#            about 0.6 GB per preset and seed
#   RESULTS  where CSV, Markdown and PNG files go (experiments/results)
#   FRAMES   FIRST:LAST[:STEP] passed to `cndt eval --frames` (all scans)
#   DYNAMIC_SCORING  scoring options of `cndt eval dynamic`; the default is
#            the definition the published tables were made with (cell rule,
#            2.5-120 m, classes 0 and 1 left out, occupancy alone); ""
#            scores by the DynamicMap Benchmark's definition (both rules,
#            50 m, every class) with the Gaussian gate of `cndt eval`

EXPERIMENTS_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
PROJECT_DIR=$(dirname "$EXPERIMENTS_DIR")

if [ -z "${CNDT:-}" ]; then
  for candidate in "$PROJECT_DIR"/build/tools/cndt "$PROJECT_DIR"/build*/tools/cndt; do
    if [ -x "$candidate" ]; then CNDT=$candidate; break; fi
  done
fi
if [ -z "${CNDT:-}" ] || [ ! -x "$CNDT" ]; then
  echo "experiments: no cndt binary; build the project (cmake -S . -B build && cmake --build build) or set CNDT" >&2
  exit 1
fi
SEEDS=${SEEDS:-"1 2 3"}
SCANS=${SCANS:-0}
JOBS=${JOBS:-2}
WORK=${WORK:-${TMPDIR:-/tmp}/cndt-experiments}
RESULTS=${RESULTS:-$EXPERIMENTS_DIR/results}
FRAMES=${FRAMES:-}
DYNAMIC_SCORING=${DYNAMIC_SCORING---rules cell --score-min-range 2.5 --score-max-range 120 --ignore-classes 0,1 --gaussian-gate 0}
mkdir -p "$WORK" "$RESULTS"

log() { echo "[$(date +%H:%M:%S)] $*" >&2; }

# eval_args: the options every `cndt eval` call of the experiments shares.
eval_args() {
  local args=(--jobs "$JOBS" --threads 1 -q)
  [ -n "$FRAMES" ] && args+=(--frames "$FRAMES")
  printf '%s\n' "${args[@]}"
}

# dataset_dir PRESET SEED: where the simulated dataset of (preset, seed,
# scans) lives (DIR/sequences/NN); materialize makes it.
dataset_dir() { echo "$WORK/$1-s$2-n$SCANS"; }

# materialize PATH...: simulates every dataset under $WORK that the paths
# name and that is missing or older than the binary (the same preset, seed
# and scans give the same files).
materialize() {
  local p dir name preset seed
  for p in "$@"; do
    case "$p" in "$WORK"/*) ;; *) continue ;; esac
    name=${p#"$WORK"/}
    name=${name%%/*}
    dir="$WORK/$name"
    [ -f "$dir/.complete" ] && [ ! "$CNDT" -nt "$dir/.complete" ] && continue
    preset=${name%-s*-n*}
    seed=${name#"$preset"-s}
    seed=${seed%-n*}
    rm -rf "$dir"
    log "simulating $preset, seed $seed"
    "$CNDT" sim --preset "$preset" --seed "$seed" --scans "$SCANS" -o "$dir" -q >/dev/null
    touch "$dir/.complete"
  done
}

# datasets PRESET: the dataset folder of each seed, one per line (not yet simulated).
datasets() {
  local seed
  for seed in $SEEDS; do dataset_dir "$1" "$seed"; done
}

# Results of `cndt eval` are reused by a later script when they were made
# with the same binary and settings, within one run_all.sh (RUN_ID) or
# between scripts run by hand (density.sh and accuracy.sh share their
# maps). KEY is what makes them the same.
# REUSE=1 also takes results of an earlier run_all.sh (to rewrite the pages
# after editing a script, without recomputing).
key_file() { echo "$(dirname "$1")/.keys/$(basename "$1").key"; }
fresh() {  # fresh CSV KEY: true when CSV exists, is newer than the binary and has KEY
  local csv=$1 key=$2 have
  [ -f "$csv" ] && [ -f "$(key_file "$csv")" ] && [ "$csv" -nt "$CNDT" ] || return 1
  have=$(cat "$(key_file "$csv")")
  if [ -n "${REUSE:-}" ]; then
    [ "${have%|*}" = "${key%|*}" ]
  else
    [ "$have" = "$key" ]
  fi
}
remember() {
  mkdir -p "$(dirname "$1")/.keys"
  printf '%s' "$2" >"$(key_file "$1")"
}

# gnuplot terminal: pngcairo where the build has it (anti-aliased), png otherwise.
png_terminal() {
  if gnuplot -e "set terminal pngcairo" >/dev/null 2>&1; then
    echo "pngcairo size ${1:-760},${2:-440} font 'Sans,10'"
  else
    echo "png size ${1:-760},${2:-440}"
  fi
}
have_gnuplot() {
  if command -v gnuplot >/dev/null; then return 0; fi
  log "gnuplot not found (Debian: gnuplot-nox); skipping plots"
  return 1
}

# column CSV NAME: 1-based index of a header field.
column() {
  head -1 "$1" | tr ',' '\n' | grep -nx -- "$2" | cut -d: -f1 || true
}

# summary_value CSV VARIANT FIELD: a field of a -summary.csv row.
summary_value() {
  local c
  c=$(column "$1" "$3")
  [ -n "$c" ] || return 0
  awk -F, -v v="$2" -v c="$c" '$1 == v { print $c; exit }' "$1"
}

# in_work CMD...: runs CMD in $WORK with the paths below it made relative
# (so that the CSV files name datasets, not temporary folders) and other
# paths absolute. Arguments that are not existing paths pass unchanged.
in_work() {
  local args=() a
  for a in "$@"; do
    case "$a" in
      "$WORK"/*) args+=("${a#"$WORK"/}") ;;
      /*) args+=("$a") ;;
      *) if [ -e "$a" ]; then args+=("$(cd "$(dirname "$a")" && pwd)/$(basename "$a")"); else args+=("$a"); fi ;;
    esac
  done
  (cd "$WORK" && "${args[@]}")
}

# run_eval KIND NAME VARIANTS INPUT...: `cndt eval KIND` (dynamic or
# lifelong) into $RESULTS/NAME.csv (+ the files beside it) and its table
# into $RESULTS/NAME.md, unless a fresh result is there already.
run_eval() {
  local kind=$1 name=$2 variants=$3
  shift 3
  local scoring=()
  [ "$kind" = dynamic ] && read -ra scoring <<<"$DYNAMIC_SCORING"
  local csv="$RESULTS/$name.csv" key="$kind|$variants|$*|$FRAMES|${scoring[*]}|${RUN_ID:-}"
  if fresh "$csv" "$key"; then
    log "reusing $csv"
    return
  fi
  materialize "$@"
  log "cndt eval $kind: $name, $# inputs, variants $variants"
  local common
  mapfile -t common < <(eval_args)
  in_work "$CNDT" eval "$kind" "$@" --variants "$variants" "${common[@]}" "${scoring[@]}" --csv "$csv" >"$RESULTS/$name.md"
  remember "$csv" "$key"
}

# run_dynamic NAME VARIANTS INPUT...: results in $RESULTS/dynamic-NAME.*.
run_dynamic() { run_eval dynamic "dynamic-$1" "${@:2}"; }

# run_lifelong NAME VARIANTS DATASET...: results in $RESULTS/NAME.*.
run_lifelong() { run_eval lifelong "$@"; }

# split_curve CSV VARIANT OUT: rows of one variant of a -curve-mean.csv as
# "since_seen mean min max" (gnuplot data).
split_curve() {
  awk -F, -v v="$2" 'NR > 1 && $1 == v { print $2, $4, $5, $6 }' "$1" >"$3"
}

# staying_damage OBJECTS_CSV VARIANT: "worst% k/N" over the staying objects
# with at least 10 cells before the update: the largest share of one
# object's cells lost at any one scan, and how many lost at least half at
# some scan.
staying_damage() {
  awk -F, -v v="$2" 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
    $(col["kind"]) == "staying" && $(col["variant"]) == v && $(col["initial_cells"]) >= 10 {
      n++; f = $(col["max_removed_cells"]) / $(col["initial_cells"])
      if (f > worst) { worst = f; what = $(col["class"]) " " $(col["instance"]) }
      if (f >= 0.5) half++ }
    END { printf "%.0f %% (%s) | %d of %d", 100 * worst, n ? what : "-", half, n }' "$1"
}

# fmt_metric SUMMARY VARIANT PREFIX DIGITS: "m ± sd [min–max]" of a
# dynamic -summary.csv metric (density) or "m ± sd" (others).
fmt_metric() {
  local summary=$1 variant=$2 prefix=$3 digits=${4:-2}
  local m s lo hi
  m=$(summary_value "$summary" "$variant" "${prefix}_mean")
  s=$(summary_value "$summary" "$variant" "${prefix}_sd")
  lo=$(summary_value "$summary" "$variant" "${prefix}_min")
  hi=$(summary_value "$summary" "$variant" "${prefix}_max")
  if [ -n "$lo" ] && [ -n "$hi" ]; then
    awk -v m="$m" -v s="$s" -v lo="$lo" -v hi="$hi" -v d="$digits" \
      'BEGIN { printf "%.*f ± %.*f [%.*f–%.*f]", d, m, d, s, d, lo, d, hi }'
  else
    awk -v m="$m" -v s="$s" -v d="$digits" 'BEGIN { printf "%.*f ± %.*f", d, m, d, s }'
  fi
}

# run_dynamic_groups VARIANTS [SEQUENCE...]: `cndt eval dynamic` on the
# sequences given (group "real"), or else on the simulated high-dynamic and
# low-dynamic scenes, one per seed. Sets `groups` to the groups it ran.
run_dynamic_groups() {
  local variants=$1 preset
  shift
  if [ $# -gt 0 ]; then
    groups=(real)
    run_dynamic real "$variants" "$@"
  else
    groups=(high-dynamic low-dynamic)
    for preset in "${groups[@]}"; do
      mapfile -t inputs < <(for d in $(datasets "$preset"); do echo "$d/sequences/00"; done)
      run_dynamic "$preset" "$variants" "${inputs[@]}"
    done
  fi
}
