#!/usr/bin/env bash
# Exports a cndt map as a coloured octomap::ColorOcTree and opens it in
# octovis (Debian: apt install octovis).
#
#   octovis-config/view.sh MAP.ot [--color label|cluster|membership|occupancy] [--all]
#                          [--state CAMERA.xml]
#
#   --color  colouring of the cells (default label: SemanticKITTI colours, see legend.png)
#   --all    export free cells too (octovis: View > Free Octree Volumes shows them)
#   --state  a viewer state (camera, window) written by octovis's
#            File > Save viewer state, restored when octovis starts
#
# The exported tree lives in a temporary folder that is removed afterwards.
# octovis runs inside it: its 3D view (libQGLViewer) restores its state
# from ./.qglviewer.xml when it starts, which is where --state goes.
# cndt is taken from $CNDT, then PATH, then the usual build folders.
set -euo pipefail

usage() { sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit "${1:-2}"; }

map=""
color="label"
all=()
state=""
while [ $# -gt 0 ]; do
  case "$1" in
    --color) color="${2:?--color needs a value}"; shift 2 ;;
    --color=*) color="${1#--color=}"; shift ;;
    --all) all=(--all); shift ;;
    --state) state="${2:?--state needs a file}"; shift 2 ;;
    -h|--help) usage 0 ;;
    -*) echo "view.sh: unknown option $1" >&2; usage ;;
    *) [ -z "$map" ] || { echo "view.sh: one map only" >&2; usage; }; map="$1"; shift ;;
  esac
done
[ -n "$map" ] || usage

here="$(cd "$(dirname "$0")" && pwd)"
cndt="${CNDT:-$(command -v cndt || true)}"
for candidate in "$here/../build/tools/cndt" "$here/../build-cli/tools/cndt"; do
  [ -n "$cndt" ] && break
  [ -x "$candidate" ] && cndt="$candidate"
done
[ -n "$cndt" ] || { echo "view.sh: cndt not found (set CNDT=/path/to/cndt or put it on PATH)" >&2; exit 1; }
command -v octovis >/dev/null || { echo "view.sh: octovis is not installed (Debian: apt install octovis)" >&2; exit 1; }
[ -z "$state" ] || [ -f "$state" ] || { echo "view.sh: $state: no such state file" >&2; exit 1; }

work="$(mktemp -d "${TMPDIR:-/tmp}/cndt-view.XXXXXX")"
trap 'rm -rf "$work"' EXIT
name="$(basename "${map%.*}")-$color.ot"
"$cndt" export "$map" -o "$work/$name" --color "$color" "${all[@]}"
[ -z "$state" ] || cp "$state" "$work/.qglviewer.xml"
# The second argument is the tree depth to draw: octovis 1.9 otherwise
# starts at depth 1, a single 20 km cube.
(cd "$work" && octovis "$name" 16)
