"""The tree from Python: settings with the C++ defaults, the update, files, queries."""

import copy

import numpy as np
import pytest

import cndt_octomap as cndt


def test_settings_have_the_cpp_defaults():
    m = cndt.NdtSensorModel()
    assert (m.eta, m.prob_hit, m.prob_miss, m.sensor_noise_m) == (0.2, 0.6, 0.4, 0.06)
    assert (m.clamp_max_log_odds, m.clamp_min_log_odds, m.min_points_for_gaussian) == (255.0, -10.0, 3)
    assert m.min_range_m == 0.0 and m.max_range_m == float("inf")
    k = cndt.NdtSensorModel.kitti()
    assert (k.min_range_m, k.max_range_m) == (2.5, 120.0)
    c = cndt.NdtSensorModel.cleaning()
    assert (c.prob_miss, c.clamp_min_log_odds) == (0.49, -30.0)
    p = cndt.NdtSensorModel.paper()
    assert p.clamp_min_log_odds == -255.0 and not p.decisive_needs_free_evidence
    s = cndt.ClusteringSettings()
    assert s.enabled and not s.instance_aware and s.membership_test == cndt.MembershipTest.BetaBinomial
    assert (s.membership_prior, s.leave_threshold, s.evidence_decay) == (0.9, 0.05, 0.8)
    assert s.clusterable_classes == cndt.default_clusterable_classes() and s.is_clusterable(10)
    r = cndt.ClassifySettings.recommended()
    assert (r.max_mahalanobis, r.noise_floor_m) == (3.0, 0.03)
    assert cndt.ClassifySettings().max_mahalanobis == 0.0
    assert cndt.update_mode_from_string("ndt-om") == cndt.UpdateMode.NdtOm
    assert cndt.to_string(cndt.UpdateMode.ClusteredNdtOm) == "c-ndt-om"


def test_tree_settings_round_trip_through_the_tree():
    tree = cndt.ClusteredNdtOcTree(0.5)
    assert tree.update_mode == cndt.UpdateMode.ClusteredNdtOm and tree.resolution == 0.5
    model = cndt.NdtSensorModel.kitti()
    model.eta = 0.3
    tree.sensor_model = model
    assert tree.sensor_model == model
    settings = tree.clustering_settings
    settings.instance_aware = True
    tree.set_clustering_settings(settings)
    assert tree.clustering_settings.instance_aware
    tree.set_thread_count(2)
    assert tree.thread_count == 2
    tree.update_mode = cndt.UpdateMode.OctoMap
    assert tree.update_mode == cndt.UpdateMode.OctoMap


def test_insert_builds_labelled_clusters(box_scan):
    points, labels, origin = box_scan
    tree = cndt.ClusteredNdtOcTree(0.4)
    tree.insert_point_cloud(points, origin, labels)
    stats = tree.last_scan_stats()
    assert stats.points_in == len(points) == stats.points_used
    assert tree.scan_count == 1
    cells = tree.occupied_cells()
    assert len(cells) > 100
    assert cells.dtype.names == ("centre", "size", "mean", "covariance", "label", "cluster_id", "membership",
                                 "occupancy", "point_count", "has_gaussian")
    assert np.all(cells["occupancy"] >= 0.5)  # isNodeOccupied: at or above the threshold
    car = cells[(cells["label"] & 0xFFFF) == 10]
    assert len(car) > 0 and np.all(car["label"] >> 16 == 7)
    assert np.all(car["cluster_id"] > 0), "parked cars are clusterable"
    assert np.all(cells[(cells["label"] & 0xFFFF) == 50]["cluster_id"] == 0), "buildings are not"
    assert tree.cluster_count() >= 1
    # Every row is the cell search() finds there.
    for row in cells[:: max(1, len(cells) // 50)]:
        cell = tree.search(row["centre"])
        assert cell is not None and cell.occupied and cell.label == row["label"]
        assert cell.cluster_id == row["cluster_id"]
        np.testing.assert_allclose(cell.centre, row["centre"])
        if row["point_count"] > 0:
            np.testing.assert_allclose(cell.mean, row["mean"])
    lo, hi = tree.bounding_box()
    assert np.all(lo <= -4.5) and np.all(hi >= 4.5)
    assert tree.memory_usage() > 0 and tree.payload_cell_count() >= len(cells)


def test_any_real_dtype_and_layout_gives_the_same_map(box_scan):
    points, labels, origin = box_scan
    a = cndt.ClusteredNdtOcTree(0.4)
    a.insert_point_cloud(points, origin, labels)
    b = cndt.ClusteredNdtOcTree(0.4)
    doubled = np.asfortranarray(points.astype(np.float64))
    b.insert_point_cloud(doubled, list(origin), labels.astype(np.int64))
    assert a == b and a.to_bytes() == b.to_bytes()
    c = cndt.ClusteredNdtOcTree(0.4)
    c.insert_point_cloud(np.hstack([points, points])[:, :3], origin, labels)  # a strided view
    assert c == a


def test_thread_count_does_not_change_the_map(box_scan):
    points, labels, origin = box_scan
    maps = []
    for threads in (1, 2):
        tree = cndt.ClusteredNdtOcTree(0.3)
        tree.set_thread_count(threads)
        tree.insert_point_cloud(points, origin, labels)
        tree.insert_point_cloud(points[::2] + 0.05, origin, labels[::2])
        maps.append(tree.to_bytes())
    assert maps[0] == maps[1]


def test_files_round_trip(tmp_path, box_scan):
    points, labels, origin = box_scan
    tree = cndt.ClusteredNdtOcTree(0.4)
    tree.sensor_model = cndt.NdtSensorModel.cleaning()
    tree.insert_point_cloud(points, origin, labels)
    path = tmp_path / "map.ot"
    tree.write(str(path))
    assert path.read_bytes() == tree.to_bytes()
    again = cndt.ClusteredNdtOcTree.from_file(str(path))
    assert again == tree and again.sensor_model == cndt.NdtSensorModel.cleaning()
    assert again.scan_count == 1 and cndt.ClusteredNdtOcTree.from_bytes(tree.to_bytes()) == tree
    copied = copy.copy(tree)
    copied.insert_point_cloud(points, origin, labels)
    assert copied != tree and tree.scan_count == 1
    bt = tmp_path / "map.bt"
    tree.write_binary_const(str(bt))
    occupancy = cndt.ClusteredNdtOcTree.from_file(str(bt))
    assert occupancy.update_mode == cndt.UpdateMode.OctoMap and occupancy.num_leaf_nodes() > 0


def test_classify_points_kept_removed_unknown(box_scan):
    points, labels, origin = box_scan
    tree = cndt.ClusteredNdtOcTree(0.4)
    tree.insert_point_cloud(points, origin, labels)
    free = np.array([[1.0, 1.0, 0.0], [-2.0, 1.5, 0.5]], np.float32)  # on rays to the walls
    outside = np.array([[40.0, 40.0, 40.0]], np.float32)
    decision = tree.classify_points(np.vstack([points, free, outside]))
    assert decision.dtype == np.uint8 and len(decision) == len(points) + 3
    assert list(decision[-3:]) == [cndt.REMOVED, cndt.REMOVED, cndt.UNKNOWN]
    kept = decision[: len(points)] == cndt.KEPT
    assert kept.mean() > 0.8
    # Occupancy alone (the default): kept exactly where the cell is occupied.
    for p, k in zip(points[::97], kept[::97]):
        assert tree.search(p).occupied == bool(k)
    gated = tree.classify_points(points, cndt.ClassifySettings.recommended())
    assert np.all(gated[gated == cndt.KEPT] == decision[: len(points)][gated == cndt.KEPT])


def test_scan_arrays_are_views_not_copies():
    scenario = cndt.make_scenario("tiny", 1, 3)
    scan = cndt.simulate_scan(scenario, 0, 0)
    a, b = scan.points, scan.points
    assert a.dtype == np.float32 and a.shape == (len(scan), 3)
    assert np.shares_memory(a, b) and np.shares_memory(scan.labels, scan.labels)
    del scan
    assert np.isfinite(a).all(), "the view keeps its scan alive"


def test_the_update_releases_the_gil():
    # A Python thread counts while the main thread is inside insert_point_cloud: it can only run if the
    # update let go of the GIL. A long switch interval keeps the interpreter from handing the GIL to the
    # counter between the call's return and the reading of the count; the counter sleeps between ticks,
    # which lets the main thread take the GIL back at once.
    import sys
    import threading
    import time

    rng = np.random.default_rng(3)
    points = rng.uniform(-15, 15, size=(60_000, 3)).astype(np.float32)
    tree = cndt.ClusteredNdtOcTree(0.5)
    ticks = [0]
    stop = threading.Event()
    started = threading.Event()

    def count():
        started.set()
        while not stop.is_set():
            ticks[0] += 1
            time.sleep(0.0002)

    interval = sys.getswitchinterval()
    sys.setswitchinterval(30.0)
    worker = threading.Thread(target=count)
    try:
        worker.start()
        started.wait()
        before = ticks[0]
        tree.insert_point_cloud(points, (0, 0, 0))
        during = ticks[0] - before
    finally:
        stop.set()
        worker.join()
        sys.setswitchinterval(interval)
    assert tree.scan_count == 1
    assert during > 0


def test_exports_are_the_files_of_cndt_export(tmp_path, cli, box_scan):
    from conftest import run_cli

    points, labels, origin = box_scan
    tree = cndt.ClusteredNdtOcTree(0.4)
    tree.insert_point_cloud(points, origin, labels)
    map_file = tmp_path / "map.ot"
    tree.write(str(map_file))
    for name, write in (("cells.pcd", cndt.write_cells_pcd), ("cells.ply", cndt.write_cells_ply)):
        write(tree, str(tmp_path / ("py-" + name)))
        run_cli(cli, "export", map_file, "-o", tmp_path / ("cli-" + name))
        assert (tmp_path / ("py-" + name)).read_bytes() == (tmp_path / ("cli-" + name)).read_bytes()
    cndt.write_color_octree(tree, str(tmp_path / "py-colors.ot"), "cluster")
    run_cli(cli, "export", map_file, "-o", tmp_path / "cli-colors.ot", "--color", "cluster")
    assert (tmp_path / "py-colors.ot").read_bytes() == (tmp_path / "cli-colors.ot").read_bytes()
    with pytest.raises(ValueError, match="label"):
        cndt.write_color_octree(tree, str(tmp_path / "x.ot"), "rainbow")
