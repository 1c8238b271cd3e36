"""The simulator from Python: presets, deterministic scans, the files `cndt sim` writes."""

import numpy as np

import cndt_octomap as cndt


def test_presets_and_scenarios():
    presets = cndt.scenario_presets()
    assert {"tiny", "high-dynamic", "low-dynamic", "lifelong", "parking-lot"} <= set(presets)
    scenario = cndt.make_scenario("lifelong", 1, 4)
    assert scenario.traversal_count == 2 and scenario.sequence(1) == "01" and scenario.scan_count(0) == 4
    assert len(scenario.ground_truth_poses(0)) == 4


def test_scans_are_deterministic_and_in_the_world_frame():
    scenario = cndt.make_scenario("tiny", 3, 5)
    a = cndt.simulate_scan(scenario, 0, 4)
    b = cndt.simulate_scan(cndt.make_scenario("tiny", 3, 5), 0, 4)
    np.testing.assert_array_equal(a.points, b.points)
    np.testing.assert_array_equal(a.labels, b.labels)
    assert len(a) == len(a.labels) == len(a.intensity) > 1000
    np.testing.assert_allclose(a.origin, a.pose[:3, 3])
    ranges = np.linalg.norm(a.points - a.origin, axis=1)
    assert ranges.max() < 121.0 and ranges.min() > 0.5
    scans = list(cndt.simulate_sequence(scenario, 0, start=3))
    assert len(scans) == 2
    np.testing.assert_array_equal(scans[1][0], a.points)


def test_written_scenario_reads_back_as_the_simulated_scans(tmp_path):
    scenario = cndt.make_scenario("tiny", 2, 3)
    cndt.write_scenario(scenario, str(tmp_path))
    source = cndt.KittiSequence(str(tmp_path / "sequences" / "00"))
    assert len(source) == 3 and source.has_labels()
    for k, (points, labels, pose) in enumerate(cndt.read_kitti_sequence(str(tmp_path / "sequences" / "00"))):
        simulated = cndt.simulate_scan(scenario, 0, k)
        np.testing.assert_array_equal(labels, simulated.labels)
        np.testing.assert_allclose(pose, simulated.pose, atol=1e-6)
        np.testing.assert_allclose(points, simulated.points, atol=2e-4)


def test_a_moving_car_leaves_no_trail_in_the_map():
    # tiny: one car drives along the street. Every cell it was seen in was occupied when seen; the map
    # keeps only the few it is in now.
    scenario = cndt.make_scenario("tiny", 1, 20)
    resolution = 0.6
    tree = cndt.ClusteredNdtOcTree(resolution)
    tree.sensor_model = cndt.NdtSensorModel.kitti()
    trail = set()
    for points, labels, pose in cndt.simulate_sequence(scenario, 0):
        tree.insert_point_cloud(points, pose[:3, 3], labels)
        moving = (labels & 0xFFFF) >= 252
        trail |= set(map(tuple, np.floor(points[moving] / resolution).astype(np.int64)))
    cells = tree.occupied_cells()
    still_there = np.count_nonzero((cells["label"] & 0xFFFF) >= 252)
    assert len(trail) > 100 and still_there < 0.2 * len(trail)
