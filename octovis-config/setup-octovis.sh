#!/usr/bin/env bash
# Makes an octovis that draws on Debian 12 (bookworm), in DIR (default build-octovis/).
#
#   octovis-config/setup-octovis.sh [DIR]      (as root: it runs apt-get)
#
# Why: bookworm's octovis 1.9.7+dfsg-3+b1 was compiled against libQGLViewer
# 2.6/2.7, whose viewer is a QGLWidget, but bookworm ships libQGLViewer 2.8,
# whose viewer is a QOpenGLWidget (same soname, libQGLViewer-qt5.so.2). The
# binary starts, but its calls into QGLWidget go to the wrong class and the 3D
# view stays black (`nm -DC /usr/bin/octovis | grep 'U QGLWidget::'` shows
# them).
#
# What: the library octovis was built for is still in Debian's archive:
# bullseye's libqglviewer2-qt5 2.6.3+dfsg2-9. This script fetches that one
# .deb from deb.debian.org, checks its SHA-256 (from bullseye's Packages
# index), unpacks it into DIR (nothing is installed system-wide but the
# bookworm octovis package itself) and writes DIR/octovis, a wrapper that runs
# /usr/bin/octovis with that library first on LD_LIBRARY_PATH. Every symbol
# octovis needs from libQGLViewer is in 2.6.3 (checked below with ldd -r).
#
# (Rebuilding octovis from Debian's source package against libQGLViewer 2.8
# was the first plan, but the machine this was made on could not fetch that
# package's tarballs, so that route is untried.)
set -euo pipefail

dir="${1:-build-octovis}"
deb="libqglviewer2-qt5_2.6.3+dfsg2-9_amd64.deb"
url="http://deb.debian.org/debian/pool/main/libq/libqglviewer/$deb"
sha256="58601508bfde230aad6276a0de287ebd4f469248180807593c503b5e57f6e24f"

[ "$(dpkg --print-architecture)" = amd64 ] || { echo "setup-octovis.sh: amd64 only" >&2; exit 1; }

# octovis itself (and its Qt 5 / liboctomap dependencies), plus curl.
need=()
[ -x /usr/bin/octovis ] || need+=(octovis)
command -v curl >/dev/null || need+=(curl)
if [ ${#need[@]} -gt 0 ]; then
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${need[@]}"
fi

mkdir -p "$dir"
dir="$(cd "$dir" && pwd)"
lib="$dir/qglviewer-2.6.3/usr/lib/x86_64-linux-gnu"

# The old library, unpacked (not installed) into DIR.
if [ ! -e "$lib/libQGLViewer-qt5.so.2" ]; then
  [ -f "$dir/$deb" ] || curl -fsSL -o "$dir/$deb" "$url"
  echo "$sha256  $dir/$deb" | sha256sum -c --quiet -
  dpkg-deb -x "$dir/$deb" "$dir/qglviewer-2.6.3"
fi

# Every undefined symbol of octovis must resolve against the old library.
if LD_LIBRARY_PATH="$lib" ldd -r /usr/bin/octovis 2>&1 | grep -E 'undefined symbol|not found'; then
  echo "setup-octovis.sh: /usr/bin/octovis does not link against libQGLViewer 2.6.3" >&2; exit 1
fi

cat > "$dir/octovis" <<EOF
#!/bin/sh
# Debian's octovis with the libQGLViewer it was compiled for (see setup-octovis.sh).
LD_LIBRARY_PATH="$lib\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH}" exec /usr/bin/octovis "\$@"
EOF
chmod +x "$dir/octovis"
echo "octovis: $dir/octovis"
