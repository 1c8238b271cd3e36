#!/usr/bin/env bash
# octovis-config/view.sh picks the octovis that draws and gives it the saved
# camera: build-octovis/octovis (made by setup-octovis.sh) before octovis on
# PATH, and screenshot-camera.xml as ./.qglviewer.xml unless --no-state.
# The octovis run here is a stand-in that records how it was started.
#
#   view_sh_test.sh CNDT SOURCE_DIR TINY_SEQUENCE
set -euo pipefail
cndt="$1"; src="$2"; seq="$3"
work="$(mktemp -d "${TMPDIR:-/tmp}/cndt-view-sh.XXXXXX")"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# A copy of the repository's layout: octovis-config/ beside build-octovis/.
mkdir -p "$work/repo/octovis-config" "$work/repo/build-octovis" "$work/bin"
cp "$src/octovis-config/view.sh" "$src/octovis-config/screenshot-camera.xml" "$work/repo/octovis-config/"
fake() {  # fake NAME: an octovis that writes who it is, its arguments and its camera into $work/NAME.log
  cat > "$2" <<FAKE
#!/bin/sh
{ echo "$1 \$*"; if [ -f .qglviewer.xml ]; then cmp -s .qglviewer.xml "$work/repo/octovis-config/screenshot-camera.xml" && echo camera; fi; } > "$work/run.log"
FAKE
  chmod +x "$2"
}
fake built "$work/repo/build-octovis/octovis"
fake path "$work/bin/octovis"

"$cndt" map "$seq" --pose identity -o "$work/m.ot" -q
export CNDT="$cndt" PATH="$work/bin:$PATH"

"$work/repo/octovis-config/view.sh" "$work/m.ot" 2>"$work/err"
[ "$(head -1 "$work/run.log")" = "built m-label.ot 16" ] || fail "build-octovis/octovis not used: $(cat "$work/run.log")"
grep -qx camera "$work/run.log" || fail "the saved camera was not given to octovis"

"$work/repo/octovis-config/view.sh" "$work/m.ot" --no-state --color cluster 2>"$work/err"
[ "$(cat "$work/run.log")" = "built m-cluster.ot 16" ] || fail "--no-state: $(cat "$work/run.log")"

rm -r "$work/repo/build-octovis"
"$work/repo/octovis-config/view.sh" "$work/m.ot" 2>"$work/err"
[ "$(head -1 "$work/run.log")" = "path m-label.ot 16" ] || fail "octovis from PATH not used: $(cat "$work/run.log")"
echo "view.sh: ok"
