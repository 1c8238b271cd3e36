#!/usr/bin/env python3
"""Python overhead of the map update: the same real KITTI scans inserted through the cndt_octomap module
and by the cndt command, in one run.

For every scan, the wall time of ``tree.insert_point_cloud(points, origin, labels)`` called from Python
(numpy arrays in: the copy into the library's point cloud, the labels, the GIL released and taken back)
is set against the update's own time measured inside C++ (``last_scan_stats().seconds_total``). As a
second C++ reference, `cndt map` maps the same scans and reports the time of its insertPointCloud calls
("map update"). The scans are read before timing; rounds alternate Python and the command and the
fastest round of each is taken (this machine is shared). A benchmark, not a test:

    PYTHONPATH=build/python python3 bench/bench_python.py [--frames 80] [--rounds 3] [--resolution 0.6]
"""

import argparse
import os
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile
import time

import cndt_octomap as cndt

ROOT = pathlib.Path(__file__).resolve().parents[1]
DEFAULT_SEQUENCE = ROOT.parent / "shared" / "data" / "kitti-raw-0005" / "sequences" / "00"


def python_round(scans, resolution, threads):
    tree = cndt.ClusteredNdtOcTree(resolution)
    tree.sensor_model = cndt.NdtSensorModel.kitti()
    tree.set_thread_count(threads)
    wall, inner = [], []
    for points, labels, pose in scans:
        origin = pose[:3, 3]
        start = time.perf_counter()
        tree.insert_point_cloud(points, origin, labels)
        wall.append(time.perf_counter() - start)
        inner.append(tree.last_scan_stats().seconds_total)
    return wall, inner, tree.to_bytes()


def cli_round(cli, sequence, frames, resolution, threads, out):
    result = subprocess.run([cli, "map", str(sequence), "--frames", f"0:{frames - 1}", "-r", str(resolution),
                             "--threads", str(threads), "-o", out], capture_output=True, text=True, check=True)
    match = re.search(r"map update ([0-9.]+) s", result.stdout)
    if not match:
        raise RuntimeError("cndt map printed no 'map update' time:\n" + result.stdout)
    return float(match.group(1)), pathlib.Path(out).read_bytes()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sequence", default=str(DEFAULT_SEQUENCE))
    parser.add_argument("--frames", type=int, default=80)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--resolution", type=float, default=0.6)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--cli", default=os.environ.get("CNDT_CLI", str(ROOT / "build" / "tools" / "cndt")))
    args = parser.parse_args()

    scans = [(p.copy(), None if l is None else l.copy(), T)
             for p, l, T in cndt.read_kitti_sequence(args.sequence, stop=args.frames)]
    points = sum(len(p) for p, _, _ in scans)
    print(f"{len(scans)} scans of {args.sequence} ({points / len(scans):.0f} points each, "
          f"{'labelled' if scans[0][1] is not None else 'unlabelled'}), c-ndt-om, {args.resolution} m, "
          f"{args.threads} thread(s), {args.rounds} rounds")
    best_py, best_cli = None, None
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(args.rounds):
            wall, inner, py_map = python_round(scans, args.resolution, args.threads)
            cli_s, cli_map = cli_round(args.cli, args.sequence, len(scans), args.resolution, args.threads,
                                       os.path.join(tmp, "map.ot"))
            same = "same map" if py_map == cli_map else "MAPS DIFFER"
            print(f"round {r + 1}: python {sum(wall):.3f} s (update inside C++ {sum(inner):.3f} s), "
                  f"cndt map update {cli_s:.2f} s; {same}")
            if best_py is None or sum(wall) < sum(best_py[0]):
                best_py = (wall, inner)
            best_cli = cli_s if best_cli is None else min(best_cli, cli_s)
    wall, inner = best_py
    overhead = [w - i for w, i in zip(wall, inner)]
    n = len(wall)
    print(f"per scan (fastest round): python call {1e3 * sum(wall) / n:.2f} ms, C++ update "
          f"{1e3 * sum(inner) / n:.2f} ms, overhead {1e3 * sum(overhead) / n:.3f} ms "
          f"(median {1e3 * statistics.median(overhead):.3f} ms)")
    print(f"python overhead / C++ update: {100.0 * sum(overhead) / sum(inner):.2f} % in total, "
          f"{100.0 * statistics.median(overhead) / statistics.median(inner):.2f} % per scan (medians)")
    print(f"python call / cndt map's update: {sum(wall) / best_cli:.3f} "
          f"({1e3 * sum(wall) / n:.2f} ms against {1e3 * best_cli / n:.2f} ms per scan)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
