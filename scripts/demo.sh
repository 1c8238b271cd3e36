#!/usr/bin/env bash
# The README's first command: installs what is needed (Debian 12 packages),
# builds the cndt command, simulates the `lifelong` preset (one street driven
# twice; between the traversals some parked cars leave and some arrive, one
# departing car is hidden behind a parked truck), builds a map of traversal
# 00 in each mode (octomap, ndt-om, c-ndt-om), updates it with traversal 01,
# and prints what is left of the cars that left and of the cars that stayed.
# Then it writes ColorOcTree exports for octovis and says how to open them.
#
#   scripts/demo.sh [--out DIR] [--seed N] [--scans N] [--cndt PATH]
#
#   --out DIR    where the scene, maps and exports go (default build/demo)
#   --seed N     simulator seed (default 1)
#   --scans N    scans per traversal (default 0: the preset's 120)
#   --cndt PATH  run this cndt and skip the package check and the build
#                (the test that keeps the README's copy of this output true)
#
# It also writes, per mode, a page for the browser that shows the map of 00
# and what the update with 01 removed and added (`cndt view`).
# The first build takes about 11 minutes on 2 cores (progress is shown), the
# rest about 1-2 minutes; the scene takes 0.6 GB.
set -euo pipefail
cd "$(dirname "$0")/.."

out=build/demo
seed=1
scans=0
cndt=""
usage() { sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//'; exit "${1:-2}"; }
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="${2:?--out needs a folder}"; shift 2 ;;
    --seed) seed="${2:?--seed needs a number}"; shift 2 ;;
    --scans) scans="${2:?--scans needs a number}"; shift 2 ;;
    --cndt) cndt="${2:?--cndt needs the path of a cndt binary}"; shift 2 ;;
    -h|--help) usage 0 ;;
    *) echo "demo.sh: unknown option $1 (try --help)" >&2; exit 2 ;;
  esac
done

if [ -z "$cndt" ]; then
  bash scripts/install-deps.sh
  # The first build compiles the library and PCL-heavy readers: about 11
  # minutes on 2 cores (seconds once built). cmake's percentages show it
  # moving; compiler messages pass through.
  build_start=$(date +%s)
  if [ -x build/tools/cndt ]; then
    echo "== building the cndt command (build/; up to date in seconds if nothing changed)"
  else
    echo "== building the cndt command (build/; the first build takes about 11 minutes on 2 cores)"
  fi
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build -j "$(nproc)" --target cndt 2>&1 | awk '
    /^\[ *[0-9]+%\]/ {
      match($0, /[0-9]+%/); p = substr($0, RSTART, RLENGTH)
      if (p != last) { last = p; rest = $0; sub(/^\[ *[0-9]+%\] */, "", rest); printf "   %4s  %s\n", p, rest; fflush() }
      next
    }
    /^(Consolidate|Scanning|Built target)/ { next }
    { print; fflush() }'
  build_s=$(( $(date +%s) - build_start ))
  echo "   built in $build_s s"
  cndt=build/tools/cndt
fi
modes=(octomap ndt-om c-ndt-om)
start=$(date +%s)
mkdir -p "$out"

echo "== simulating the lifelong street (seed $seed)"
scene="$out/lifelong"
rm -rf "$scene"
"$cndt" sim --preset lifelong --seed "$seed" --scans "$scans" -o "$scene" -q

# seconds_of LOG: the map update time of a `cndt map` summary.
seconds_of() { sed -n 's/.*map update \([0-9.]*\) s.*/\1/p' "$1"; }
declare -A ms_per_scan
for mode in "${modes[@]}"; do
  echo "== $mode: map of traversal 00, then updated with traversal 01"
  "$cndt" map "$scene/sequences/00" --mode "$mode" -o "$out/$mode-00.ot" -q
  "$cndt" map "$scene/sequences/01" --update "$out/$mode-00.ot" -o "$out/$mode-01.ot" >"$out/$mode-01.log" 2>/dev/null
  n=$(ls "$scene/sequences/01/velodyne" | wc -l)
  ms_per_scan[$mode]=$(awk -v s="$(seconds_of "$out/$mode-01.log")" -v n="$n" 'BEGIN { printf "%.0f", 1000 * s / n }')
  "$cndt" export "$out/$mode-01.ot" -o "$out/$mode-01-labels.ot" --color label -q
  "$cndt" view "$out/$mode-00.ot" "$out/$mode-01.ot" -o "$out/$mode-changes.html" -q
done

echo "== measuring against the ground truth (cndt eval lifelong)"
variants=$(IFS=,; echo "${modes[*]}")
"$cndt" eval lifelong "$scene" --variants "$variants" --per-object --jobs 2 --threads 1 -q \
  --csv "$out/lifelong.csv" >"$out/lifelong.md"

# col FILE NAME: the column number of NAME in the CSV header of FILE.
col() { head -1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1; }
runs="$out/lifelong.csv"
echo
echo "Cars that left between the traversals and cars that stayed, after the map of 00 was updated with 01:"
echo
echo "| mode | departed cars removed | their cells: before -> left | scans to remove (median) | staying cars' cells | wrongly removed | ms per scan |"
echo "|---|---:|---:|---:|---:|---:|---:|"
for mode in "${modes[@]}"; do
  awk -F, -v m="$mode" -v ms="${ms_per_scan[$mode]}" \
      -v cv="$(col "$runs" variant)" -v cm="$(col "$runs" departed_mapped)" -v cr="$(col "$runs" departed_removed)" \
      -v ci="$(col "$runs" residual_initial)" -v cf="$(col "$runs" residual_final)" \
      -v cs="$(col "$runs" scans_to_remove_median)" -v cst="$(col "$runs" staying_cells)" \
      -v cfr="$(col "$runs" false_removed_final)" '
    NR > 1 && $cv == m {
      med = ($cs < 0) ? "-" : $cs
      printf "| %s | %d of %d | %d -> %d | %s | %d | %d (%.1f %%) | %s |\n", m, $cr, $cm, $ci, $cf, med, $cst, $cfr, 100 * $cfr / ($cst > 0 ? $cst : 1), ms
    }' "$runs"
done
echo
echo "Per departed object (from $out/lifelong.md):"
echo
sed -n '/^| dataset | variant | departed object/,$p' "$out/lifelong.md" | sed "s#^| $scene |#| lifelong |#"
echo
echo "Scans to remove count from the first scan of 01 that sees the car's former place (>= 10 rays through"
echo "its cells); -1: not removed by the end. ms per scan: map update of traversal 01 (cndt map)."
echo
echo "Maps: $out/MODE-00.ot (traversal 00), $out/MODE-01.ot (updated with 01); cndt info MAP.ot describes one."
echo "In a browser (one self-contained page per mode, no server; removed cells red, added green; docs/viewer.md):"
echo "  $cndt view $out/c-ndt-om-00.ot $out/c-ndt-om-01.ot -o $out/c-ndt-om-changes.html"
echo "  written for every mode: open $out/octomap-changes.html, $out/ndt-om-changes.html, $out/c-ndt-om-changes.html"
# The viewer that draws on this machine first: octovis-config/view.sh
# opens an export with the saved camera, in build-octovis/octovis when
# setup-octovis.sh made it (Debian 12's own octovis draws a black view).
if [ -x build-octovis/octovis ]; then
  echo "In octovis (build-octovis/octovis, with the saved camera; SemanticKITTI label colours, legend: octovis-config/legend.png):"
  for mode in "${modes[@]}"; do echo "  octovis-config/view.sh $out/$mode-01.ot"; done
  echo "  octovis-config/view.sh $out/c-ndt-om-01.ot --color cluster      # one colour per object"
else
  echo "In octovis: Debian 12's octovis package draws a black view (a libQGLViewer mismatch); first run"
  echo "  octovis-config/setup-octovis.sh          # makes build-octovis/octovis, which draws"
  echo "then (with the saved camera; SemanticKITTI label colours, legend: octovis-config/legend.png):"
  for mode in "${modes[@]}"; do echo "  octovis-config/view.sh $out/$mode-01.ot"; done
  echo "  octovis-config/view.sh $out/c-ndt-om-01.ot --color cluster      # one colour per object"
fi
echo
echo "demo: done in $(( $(date +%s) - start )) s after the build"
