"""Real KITTI scans: a labelled frame, and the same map and decisions from Python as from the cndt command."""

import itertools

import numpy as np
import pytest

import cndt_octomap as cndt
from conftest import data_path, run_cli

FRAMES = 3  # kitti-raw-0005 scans 0-2: real poses and labels, a second each


def python_map(sequence, resolution=0.6, model=None, labels=True, refine=False):
    tree = cndt.ClusteredNdtOcTree(resolution)
    tree.sensor_model = model or cndt.NdtSensorModel.kitti()
    refiner = cndt.PoseRefiner(cndt.ScanMatchSettings.for_map(tree)) if refine else None
    for points, scan_labels, pose in cndt.read_kitti_sequence(str(sequence), use_labels=labels, stop=FRAMES):
        origin = pose[:3, 3]
        if refiner:
            points, origin, pose, _ = refiner.refine(tree, points, origin, pose)
        tree.insert_point_cloud(points, origin, scan_labels)
    if refiner:
        assert refiner.scans_refined() >= 1, "the refinement was exercised"
    return tree


def test_labelled_real_frame_maps_its_moving_car():
    sequence = data_path("semantickitti", "sequences", "07")
    source = cndt.KittiSequence(str(sequence), pose="identity")
    assert len(source) == 1 and source.has_labels()
    scan = source[0]
    assert scan.points.shape == (120485, 3) and scan.labels.dtype == np.uint32
    assert np.count_nonzero((scan.labels & 0xFFFF) == 252) == 1110
    tree = cndt.ClusteredNdtOcTree(0.6)
    tree.sensor_model = cndt.NdtSensorModel.kitti()
    tree.set_thread_count(2)
    tree.insert_point_cloud(scan.points, scan.origin, scan.labels)
    cells = tree.occupied_cells()
    moving = cells[(cells["label"] & 0xFFFF) == 252]
    assert len(moving) > 10 and np.all(moving["cluster_id"] > 0)
    assert tree.cluster_count() > 5 and tree.largest_cluster_size() >= len(np.unique(moving["cluster_id"]))
    # The car's points are kept by the map that holds them.
    car_points = scan.points[(scan.labels & 0xFFFF) == 252]
    assert np.mean(tree.classify_points(car_points) == cndt.KEPT) > 0.5


@pytest.mark.parametrize("mode,args", [("c-ndt-om", []), ("ndt-om", ["--no-labels"]), ("octomap", [])])
def test_python_map_is_byte_identical_to_cndt_map(tmp_path, cli, mode, args):
    sequence = data_path("kitti-raw-0005", "sequences", "00")
    cli_map = tmp_path / "cli.ot"
    run_cli(cli, "map", sequence, "--frames", f"0:{FRAMES - 1}", "--mode", mode, *args, "-q", "-o", cli_map)
    tree = cndt.ClusteredNdtOcTree(0.6)
    tree.update_mode = cndt.update_mode_from_string(mode)
    tree.sensor_model = cndt.NdtSensorModel.kitti()
    for points, labels, pose in cndt.read_kitti_sequence(str(sequence), use_labels=not args, stop=FRAMES):
        tree.insert_point_cloud(points, pose[:3, 3], labels)
    py_map = tmp_path / "py.ot"
    tree.write(str(py_map))
    assert py_map.read_bytes() == cli_map.read_bytes()


def test_cleaning_map_with_pose_refinement_is_byte_identical(tmp_path, cli):
    sequence = data_path("kitti-raw-0005", "sequences", "00")
    cli_map = tmp_path / "cli.ot"
    run_cli(cli, "map", sequence, "--frames", f"0:{FRAMES - 1}", "--cleaning", "-r", "0.6", "-q", "-o", cli_map)
    tree = python_map(sequence, 0.6, cndt.NdtSensorModel.cleaning(), refine=True)
    assert tree.to_bytes() == cli_map.read_bytes()


def test_classify_points_is_the_decision_of_cndt_clean(tmp_path, cli):
    sequence = data_path("kitti-raw-0005", "sequences", "00")
    tree = python_map(sequence)
    map_file = tmp_path / "map.ot"
    tree.write(str(map_file))
    kept_file, removed_file = tmp_path / "kept.pcd", tmp_path / "removed.pcd"
    run_cli(cli, "clean", sequence, "--frames", f"0:{FRAMES - 1}", "--map", map_file, "-q", "-o", kept_file,
            "--dynamic", removed_file)
    kept, removed = [], []
    for points, labels, _ in cndt.read_kitti_sequence(str(sequence), stop=FRAMES):
        decision = tree.classify_points(points, cndt.ClassifySettings.recommended())
        kept.append(points[decision == cndt.KEPT])
        removed.append(points[decision != cndt.KEPT])
    cli_kept, cli_labels, _ = cndt.read_point_cloud_pcd(str(kept_file))
    cli_removed, _, _ = cndt.read_point_cloud_pcd(str(removed_file))
    np.testing.assert_array_equal(np.vstack(kept), cli_kept)
    np.testing.assert_array_equal(np.vstack(removed), cli_removed)
    assert cli_labels is not None and len(cli_removed) > 0


def test_pcd_reader_yields_points_labels_pose():
    scans = list(itertools.islice(cndt.read_pcd(str(data_path("pcd", "251370668.pcd"))), 2))
    assert len(scans) == 1
    points, labels, pose = scans[0]
    assert points.dtype == np.float32 and points.shape[1] == 3 and len(points) > 60000
    assert labels is None and pose.shape == (4, 4)
