#!/usr/bin/env python3
"""Load time and frame time of a `cndt view` page in headless Chromium.

  bench/viewer_frames.py PAGE.html [--frames 30] [--width 1280 --height 800]

Prints the page's own timing (decode: base64 + inflate + columns; build:
levels, chunks, colours, first frame) and, for three camera positions (the
start view with the whole map, a street-level view, a close view), the boxes
drawn and the time per frame, each frame waited for (a pixel read back), so
the figure includes the GPU work. Headless Chromium here renders WebGL with
SwiftShader, on the CPU: the frame times are an upper bound for any GPU.
"""

import argparse
import base64
import os
import re
import sys
import time
import zlib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "view"))
from chromium import Chromium  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("page")
    parser.add_argument("--frames", type=int, default=30)
    parser.add_argument("--width", type=int, default=1280)
    parser.add_argument("--height", type=int, default=800)
    args = parser.parse_args()
    size = os.path.getsize(args.page)
    # A reference for the page's decoding, in the same minutes: Python's
    # base64 and zlib on the same bytes.
    with open(args.page) as f:
        html = f.read()
    t = time.monotonic()
    raw = [zlib.decompress(base64.b64decode(m)) for m in
           re.findall(r'<script type="application/octet-stream" id="cndt-map-\d+">(.*?)</script>', html, re.S)]
    reference = time.monotonic() - t
    del html, raw
    with Chromium(width=args.width, height=args.height, timeout=900) as b:
        start = time.monotonic()
        b.open("file://" + os.path.abspath(args.page))
        b.wait_for("window.cndtViewer && (window.cndtViewer.ready || window.cndtViewer.error)", 900)
        wall = time.monotonic() - start
        error = b.evaluate("window.cndtViewer.error || ''")
        if error:
            print("the page failed:", error)
            return 1
        header = b.evaluate("window.cndtViewer.header.maps.map(m => [m.name, m.occupied])")
        cells = sum(n for _, n in header)
        t = b.evaluate("window.cndtViewer.timing()")
        print(f"page: {args.page}, {size / 1048576:.1f} MiB, {cells} occupied cells, {size / max(cells, 1):.1f} bytes per cell")
        software = b.evaluate("document.getElementById('stats').textContent.includes('software')")
        print(f"load: {t['ready'] / 1000:.1f} s from navigation to the first frame ({wall:.1f} s seen from here): "
              f"three.js {t['three'] / 1000:.1f} s, decode {t['decode'] / 1000:.1f} s (base64 {t['base64'] / 1000:.1f}, "
              f"inflate {t['inflate'] / 1000:.1f}, columns {t['columns'] / 1000:.1f}), boxes and chunks "
              f"{t['layers'] / 1000:.1f} s, colours and panels {t['viewer'] / 1000:.1f} s, first frame "
              f"{t['firstFrame'] / 1000:.1f} s{'; software WebGL' if software else ''}")
        print(f"reference: Python's base64 and zlib decode the same data in {reference:.1f} s")
        bounds = b.evaluate("window.cndtViewer.bounds()")
        centre = [(bounds["min"][a] + bounds["max"][a]) / 2 for a in range(3)]
        start_view = b.evaluate("window.cndtViewer.view()")
        views = [("start view (whole map)", start_view),
                 ("street level, 60 m away", {"target": [centre[0], centre[1], bounds["min"][2]], "distance": 60,
                                              "azimuth": -60, "elevation": 25}),
                 ("close, 15 m away", {"target": [centre[0], centre[1], bounds["min"][2]], "distance": 15,
                                       "azimuth": -60, "elevation": 35})]
        for detail in (2, 4):
            b.evaluate(f"window.cndtViewer.setDetail({detail})")
            print(f"boxes at least {detail} px wide{' (the default on a GPU)' if detail == 2 else ' (the default on software WebGL)'}:")
            for name, view in views:
                b.evaluate(f"window.cndtViewer.setView({view!r})".replace("'", '"'))
                m = b.evaluate(f"window.cndtViewer.measureFrames({args.frames})", timeout=900)
                print(f"  {name}: {m['drawn']} boxes in {m['chunks']} chunks; per frame: script and draw calls "
                      f"{m['cpuMedian']:.1f} ms, whole frame {m['median']:.1f} ms median ({1000 / m['median']:.1f} fps), "
                      f"90th percentile {m['p90']:.1f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
