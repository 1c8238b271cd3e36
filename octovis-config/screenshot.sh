#!/usr/bin/env bash
# Takes a screenshot of octovis showing a map, on a virtual X server (Xvfb),
# with the camera from a libQGLViewer state file.
#
#   octovis-config/screenshot.sh OCTOVIS MAP.ot OUT.png [CAMERA.xml]
#
#   OCTOVIS     the octovis to run (one that draws: see setup-octovis.sh)
#   MAP.ot      an octomap::ColorOcTree, e.g. from `cndt export MAP.ot -o MAP-labels.ot`
#   CAMERA.xml  libQGLViewer state (default: screenshot-camera.xml beside this script)
#
# Environment: SIZE (window size, default 1200x800), DEPTH (tree depth, 16),
# WAIT (seconds to let it draw, default 10).
# Needs Xvfb, xdotool, xwd and ImageMagick's convert
# (apt-get install --no-install-recommends xvfb libgl1-mesa-dri xdotool x11-apps
# imagemagick).
set -euo pipefail

[ $# -ge 3 ] || { sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
octovis="$1"; map="$2"; out="$3"
here="$(cd "$(dirname "$0")" && pwd)"
state="${4:-$here/screenshot-camera.xml}"
size="${SIZE:-1200x800}"; depth="${DEPTH:-16}"; wait_s="${WAIT:-10}"
for f in "$map" "$state"; do [ -f "$f" ] || { echo "screenshot.sh: $f: no such file" >&2; exit 1; }; done
for c in Xvfb xdotool xwd convert; do
  command -v "$c" >/dev/null || { echo "screenshot.sh: $c is missing" >&2; exit 1; }
done
out="$(cd "$(dirname "$out")" && pwd)/$(basename "$out")"
case "$octovis" in */*) ;; *) octovis="$(command -v "$octovis" || true)" ;; esac
if [ ! -f "$octovis" ] || [ ! -x "$octovis" ]; then echo "screenshot.sh: $1: not an executable" >&2; exit 1; fi
octovis="$(cd "$(dirname "$octovis")" && pwd)/$(basename "$octovis")"

# octovis runs in a scratch folder: its 3D view restores ./.qglviewer.xml at
# start-up (and writes it back when it quits).
work="$(mktemp -d "${TMPDIR:-/tmp}/octovis-shot.XXXXXX")"
xpid=""; opid=""
cleanup() {
  [ -z "$opid" ] || kill "$opid" 2>/dev/null || true
  [ -z "$xpid" ] || kill "$xpid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
cp "$map" "$work/$(basename "$map")"
cp "$state" "$work/.qglviewer.xml"

# A screen exactly the window's size: with no window manager the window sits
# at 0,0, so the screen is the window. -displayfd picks a free display.
exec 3> "$work/display"
Xvfb -displayfd 3 -screen 0 "${size}x24" -nolisten tcp +extension GLX >"$work/xvfb.log" 2>&1 &
xpid=$!
for _ in $(seq 50); do [ -s "$work/display" ] && break; sleep 0.1; done
[ -s "$work/display" ] || { cat "$work/xvfb.log" >&2; echo "screenshot.sh: Xvfb did not start" >&2; exit 1; }
display="$(head -n1 "$work/display")"
export DISPLAY=":$display"

(cd "$work" && exec "$octovis" "$(basename "$map")" "$depth") >"$work/octovis.log" 2>&1 &
opid=$!
# The main window is named after the file it shows.
win="$(timeout 30 xdotool search --sync --onlyvisible --name "^$(basename "$map")\$" | head -n1 || true)"
[ -n "$win" ] || { cat "$work/octovis.log" >&2; echo "screenshot.sh: no octovis window" >&2; exit 1; }
xdotool windowsize "$win" "${size%x*}" "${size#*x}"
sleep "$wait_s"
kill -0 "$opid" 2>/dev/null || { cat "$work/octovis.log" >&2; echo "screenshot.sh: octovis quit" >&2; exit 1; }
xwd -root -silent | convert xwd:- -strip "$out"
echo "wrote $out"
