#!/usr/bin/env python3
"""Maps a simulated street with C-NDT-OM and plots, scan by scan, what the map removes.

After each scan is inserted, that scan's points are classified by the map as it now is (the decision of
`cndt clean`): points of moving objects (SemanticKITTI classes 252-259) should be removed, the static
world kept. The plot shows the share removed of each, and the occupied cells that left the map with that
scan.

    PYTHONPATH=build/python python3 examples/map_simulated.py --preset high-dynamic --scans 40 -o removal.png
"""

import argparse
import sys
import time

import numpy as np

import cndt_octomap as cndt

MOVING_CLASSES = (252, 259)  # SemanticKITTI's moving-* classes


def occupied_keys(tree: cndt.ClusteredNdtOcTree) -> set:
    centres = tree.occupied_cells()["centre"]
    return set(map(tuple, np.round(centres / tree.resolution).astype(np.int64)))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--preset", default="high-dynamic", choices=cndt.scenario_presets())
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--scans", type=int, default=40, help="scans of the first traversal (0: the preset's)")
    parser.add_argument("--mode", default="c-ndt-om", choices=["octomap", "ndt-om", "c-ndt-om"])
    parser.add_argument("-r", "--resolution", type=float, default=0.6)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("-o", "--output", default="removal.png", help="the plot (any matplotlib format)")
    parser.add_argument("--map", help="also write the final map here (.ot)")
    args = parser.parse_args()

    scenario = cndt.make_scenario(args.preset, args.seed, args.scans)
    tree = cndt.ClusteredNdtOcTree(args.resolution)
    tree.update_mode = cndt.update_mode_from_string(args.mode)
    tree.sensor_model = cndt.NdtSensorModel.kitti()
    tree.set_thread_count(args.threads)

    rows = []  # scan, moving removed %, static removed %, cells that left the map
    before = set()
    start = time.perf_counter()
    for k, (points, labels, pose) in enumerate(cndt.simulate_sequence(scenario, 0)):
        tree.insert_point_cloud(points, pose[:3, 3], labels)
        kept = tree.classify_points(points) == cndt.KEPT
        classes = labels & 0xFFFF
        moving = (classes >= MOVING_CLASSES[0]) & (classes <= MOVING_CLASSES[1])
        now = occupied_keys(tree)
        left = len(before - now)
        before = now
        share = lambda mask: 100.0 * np.count_nonzero(~kept & mask) / max(1, np.count_nonzero(mask))  # noqa: E731
        rows.append((k, share(moving), share(~moving), left, np.count_nonzero(moving)))
    seconds = time.perf_counter() - start

    print(f"{args.preset} (seed {args.seed}), {len(rows)} scans, {args.mode} at {args.resolution} m "
          f"in {seconds:.1f} s; {tree.cluster_count()} clusters, {len(before)} occupied cells")
    print("scan  moving pts  moving removed %  static removed %  cells left the map")
    for k, moving_removed, static_removed, left, n_moving in rows:
        print(f"{k:4d}  {n_moving:10d}  {moving_removed:16.1f}  {static_removed:16.1f}  {left:18d}")
    if args.map:
        tree.write(args.map)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    data = np.array(rows, dtype=float)
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    top.plot(data[:, 0], data[:, 1], label="moving objects' points", color="tab:red")
    top.plot(data[:, 0], data[:, 2], label="static points", color="tab:blue")
    top.set_ylabel("removed by the map (%)")
    top.set_ylim(-2, 102)
    top.legend()
    top.set_title(f"{args.mode}, {args.preset} (seed {args.seed}), {args.resolution} m")
    bottom.bar(data[:, 0], data[:, 3], color="tab:gray")
    bottom.set_ylabel("occupied cells removed")
    bottom.set_xlabel("scan")
    fig.tight_layout()
    fig.savefig(args.output)
    print(f"plot: {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
