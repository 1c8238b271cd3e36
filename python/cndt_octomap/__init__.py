"""The Clustered NDT Occupancy Map (C-NDT-OM) from Python.

The compiled bindings live in ``cndt_octomap._core``; everything is
re-exported here, plus the readers and the simulator as generators of
``(points, labels, pose)``: points (N, 3) float32 in the world frame, labels
(N,) uint32 or None, pose the (4, 4) sensor-to-world transform (its last
column is the sensor origin to pass to ``insert_point_cloud``).

    import cndt_octomap as cndt
    tree = cndt.ClusteredNdtOcTree(0.6)
    tree.sensor_model = cndt.NdtSensorModel.kitti()
    for points, labels, pose in cndt.read_kitti_sequence("sequences/00"):
        tree.insert_point_cloud(points, pose[:3, 3], labels)
    tree.write("map.ot")
"""

from typing import Iterator, Optional, Tuple

import numpy as np

from ._core import *  # noqa: F401,F403  (the bindings are the public API)
from ._core import KittiSequence, PcdSource, Scenario, ScanSource, make_scenario, open_scan_source, simulate_scan

ScanTuple = Tuple[np.ndarray, Optional[np.ndarray], np.ndarray]


def _scans(source: ScanSource, start: int, stop: Optional[int]) -> Iterator[ScanTuple]:
    for i in range(start, len(source) if stop is None else min(stop, len(source))):
        scan = source.read(i)
        yield scan.points, scan.labels, scan.pose


def read_kitti_sequence(folder: str, use_labels: bool = True, pose: str = "source", start: int = 0,
                        stop: Optional[int] = None) -> Iterator[ScanTuple]:
    """The scans start..stop-1 of a SemanticKITTI / KITTI sequence folder (velodyne/, optional labels/,
    poses.txt, calib.txt), one ``(points, labels, pose)`` at a time, read lazily. The folder is opened
    (and poses.txt checked) now: InputError is raised here, not at the first scan. pose="identity" takes
    every scan in its own sensor frame (a sequence without poses.txt)."""
    return _scans(KittiSequence(folder, use_labels, pose), start, stop)


def read_pcd(path: str, use_labels: bool = True, pose: str = "source", start: int = 0,
             stop: Optional[int] = None) -> Iterator[ScanTuple]:
    """The scans of a .pcd file, a folder of them or a folder holding pcd/ (DynamicMap Benchmark layout):
    points as stored (world frame), pose from each file's VIEWPOINT, labels from a "label" field."""
    return _scans(PcdSource(path, use_labels, pose), start, stop)


def read_scans(path: str, use_labels: bool = True, pose: str = "source", start: int = 0,
               stop: Optional[int] = None) -> Iterator[ScanTuple]:
    """Any log `cndt map` takes (KITTI sequence, PCD, .graph, log2graph, x y z), opened as it opens it."""
    return _scans(open_scan_source(path, use_labels, pose), start, stop)


def simulate_sequence(scenario: Scenario, traversal: int = 0, start: int = 0,
                      stop: Optional[int] = None) -> Iterator[ScanTuple]:
    """The simulated scans of one traversal of a scenario (make_scenario), world frame, in order."""
    count = scenario.scan_count(traversal)
    for k in range(start, count if stop is None else min(stop, count)):
        scan = simulate_scan(scenario, traversal, k)
        yield scan.points, scan.labels, scan.pose


def simulate_preset(preset: str, seed: int = 1, traversal: int = 0,
                    scans_per_traversal: int = 0) -> Iterator[ScanTuple]:
    """make_scenario(preset, seed, scans_per_traversal) and its traversal's scans, as simulate_sequence."""
    return simulate_sequence(make_scenario(preset, seed, scans_per_traversal), traversal)


from ._core import __version__  # noqa: E402,F401  (the library version the bindings were built with)
