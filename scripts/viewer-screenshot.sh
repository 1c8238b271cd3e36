#!/usr/bin/env bash
# Makes docs/images/viewer.png, the picture of `cndt view` in the README: the
# browser test of the suite (tests/view/test_viewer.py) on a longer stretch
# of the lifelong street, which saves what headless Chromium shows of the
# two-map page (traversal 00 and the same map updated with 01; removed cells
# red, added green, the inspector open on a removed cell).
#
#   scripts/viewer-screenshot.sh [--scans N] [--out PNG]
#
#   --scans N   scans per traversal (default 40)
#   --out PNG   where the picture goes (default docs/images/viewer.png)
set -euo pipefail
cd "$(dirname "$0")/.."

scans=40
out=docs/images/viewer.png
while [ $# -gt 0 ]; do
  case "$1" in
    --scans) scans="${2:?--scans needs a number}"; shift 2 ;;
    --out) out="${2:?--out needs a file}"; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "viewer-screenshot.sh: unknown option $1 (try --help)" >&2; exit 2 ;;
  esac
done

bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)" --target cndt >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 tests/view/test_viewer.py make-maps --cndt build/tools/cndt --work "$work/maps" --scans "$scans"
mkdir -p "$(dirname "$out")"
python3 tests/view/test_viewer.py diff --work "$work/maps" --screenshot "$out"
echo "wrote $out"
