#!/usr/bin/env bash
# Exports a cndt map as a coloured octomap::ColorOcTree and opens it in
# octovis, with the saved camera.
#
#   octovis-config/view.sh MAP.ot [--color label|cluster|membership|occupancy] [--all]
#                          [--state CAMERA.xml | --no-state]
#
#   --color     colouring of the cells (default label: SemanticKITTI colours, see legend.png)
#   --all       export free cells too (octovis: View > Free Octree Volumes shows them)
#   --state     a viewer state (camera, window) written by octovis's File > Save viewer
#               state, restored when octovis starts (default: screenshot-camera.xml beside
#               this script, above and behind a `cndt sim` street, looking along it)
#   --no-state  octovis's own start-up view (it looks at the map edge-on)
#
# The octovis run is $OCTOVIS if set, else build-octovis/octovis when
# setup-octovis.sh made it (Debian 12's own octovis draws a black view), else
# octovis from PATH, with a warning on Debian 12.
# The exported tree lives in a temporary folder that is removed afterwards.
# octovis runs inside it: its 3D view (libQGLViewer) restores its state
# from ./.qglviewer.xml when it starts, which is where the state goes.
# cndt is taken from $CNDT, then PATH, then the usual build folders.
set -euo pipefail

usage() { sed -n '2,22p' "$0" | sed 's/^# \{0,1\}//'; exit "${1:-2}"; }

map=""
color="label"
all=()
here="$(cd "$(dirname "$0")" && pwd)"
state="$here/screenshot-camera.xml"
while [ $# -gt 0 ]; do
  case "$1" in
    --color) color="${2:?--color needs a value}"; shift 2 ;;
    --color=*) color="${1#--color=}"; shift ;;
    --all) all=(--all); shift ;;
    --state) state="${2:?--state needs a file}"; shift 2 ;;
    --no-state) state=""; shift ;;
    -h|--help) usage 0 ;;
    -*) echo "view.sh: unknown option $1" >&2; usage ;;
    *) [ -z "$map" ] || { echo "view.sh: one map only" >&2; usage; }; map="$1"; shift ;;
  esac
done
[ -n "$map" ] || usage

cndt="${CNDT:-$(command -v cndt || true)}"
for candidate in "$here/../build/tools/cndt" "$here/../build-cli/tools/cndt"; do
  [ -n "$cndt" ] && break
  [ -x "$candidate" ] && cndt="$candidate"
done
[ -n "$cndt" ] || { echo "view.sh: cndt not found (set CNDT=/path/to/cndt or put it on PATH)" >&2; exit 1; }
octovis="${OCTOVIS:-}"
if [ -z "$octovis" ] && [ -x "$here/../build-octovis/octovis" ]; then octovis="$here/../build-octovis/octovis"; fi
if [ -z "$octovis" ]; then
  octovis="$(command -v octovis || true)"
  [ -n "$octovis" ] || { echo "view.sh: octovis is not installed (Debian: apt install octovis, then octovis-config/setup-octovis.sh)" >&2; exit 1; }
  if [ "$(readlink -f "$octovis")" = /usr/bin/octovis ] && grep -qs 'VERSION_CODENAME=bookworm' /etc/os-release; then
    echo "view.sh: $octovis is Debian 12's octovis, which draws a black view; octovis-config/setup-octovis.sh" >&2
    echo "         makes build-octovis/octovis, which draws, and which view.sh then uses" >&2
  fi
fi
[ -z "$state" ] || [ -f "$state" ] || { echo "view.sh: $state: no such state file" >&2; exit 1; }

work="$(mktemp -d "${TMPDIR:-/tmp}/cndt-view.XXXXXX")"
trap 'rm -rf "$work"' EXIT
name="$(basename "${map%.*}")-$color.ot"
"$cndt" export "$map" -o "$work/$name" --color "$color" "${all[@]}"
[ -z "$state" ] || cp "$state" "$work/.qglviewer.xml"
# The second argument is the tree depth to draw: octovis 1.9 otherwise
# starts at depth 1, a single 20 km cube.
echo "view.sh: $octovis $name 16${state:+ (camera: $state)}" >&2
(cd "$work" && exec "$octovis" "$name" 16)
