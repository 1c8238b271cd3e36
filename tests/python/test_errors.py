"""Bad input raises the library's typed exceptions, with the library's messages."""

import numpy as np
import pytest

import cndt_octomap as cndt
from conftest import run_cli


def test_exception_classes():
    assert issubclass(cndt.Error, RuntimeError)
    for cls in (cndt.FileError, cndt.InputError, cndt.MapFormatError):
        assert issubclass(cls, cndt.Error)


def test_array_shapes_and_label_values_are_checked():
    tree = cndt.ClusteredNdtOcTree(0.5)
    with pytest.raises(ValueError, match=r"points: expected an \(N, 3\) array, got shape \(10, 2\)"):
        tree.insert_point_cloud(np.zeros((10, 2)), (0, 0, 0))
    with pytest.raises(ValueError, match="origin: expected three numbers"):
        tree.insert_point_cloud(np.ones((10, 3)), (0, 0))
    with pytest.raises(ValueError, match=r"labels: expected shape \(10,\), one per point, got \(9,\)"):
        tree.insert_point_cloud(np.ones((10, 3)), (0, 0, 0), np.zeros(9, np.uint32))
    with pytest.raises(ValueError, match=r"labels\[3\] = -1"):
        tree.insert_point_cloud(np.ones((10, 3)), (0, 0, 0), np.array([0, 0, 0, -1, 0, 0, 0, 0, 0, 0]))
    with pytest.raises(TypeError, match="expected integers"):
        tree.insert_point_cloud(np.ones((10, 3)), (0, 0, 0), np.zeros(10))
    with pytest.raises(TypeError, match="expected integers"):
        tree.insert_point_cloud(np.ones((3, 3)), (0, 0, 0), [1, 2, "a"])
    with pytest.raises(ValueError, match="points"):
        tree.insert_point_cloud(None, (0, 0, 0))
    with pytest.raises(ValueError, match="pose: the bottom row"):
        cndt.PoseRefiner().refine(tree, np.ones((10, 3)), (0, 0, 0), np.zeros((4, 4)))
    assert tree.scan_count == 0, "nothing was inserted"


def test_settings_out_of_range_are_value_errors():
    tree = cndt.ClusteredNdtOcTree(0.5)
    model = cndt.NdtSensorModel()
    model.eta = 0.9
    with pytest.raises(ValueError, match="eta"):
        tree.sensor_model = model
    with pytest.raises(ValueError, match="eta"):
        model.validate()
    with pytest.raises(ValueError):
        tree.set_thread_count(0)
    with pytest.raises(ValueError, match="octomap"):
        cndt.update_mode_from_string("bogus")
    with pytest.raises(ValueError, match="tiny"):
        cndt.make_scenario("no-such-preset")
    with pytest.raises(ValueError, match="threads"):
        settings = cndt.ClassifySettings()
        settings.threads = 0
        tree.classify_points(np.zeros((1, 3)), settings)


def test_missing_map_is_a_file_error_with_the_cli_message(tmp_path, cli):
    missing = tmp_path / "missing.ot"
    with pytest.raises(cndt.FileError) as caught:
        cndt.ClusteredNdtOcTree.from_file(str(missing))
    assert caught.value.path == str(missing)
    result = run_cli(cli, "info", missing, check=False)
    assert result.returncode != 0 and str(caught.value) in result.stderr


def test_corrupt_map_is_a_map_format_error_with_the_cli_message(tmp_path, cli, box_scan):
    points, labels, origin = box_scan
    tree = cndt.ClusteredNdtOcTree(0.5)
    tree.insert_point_cloud(points, origin, labels)
    data = tree.to_bytes()
    path = tmp_path / "truncated.ot"
    path.write_bytes(data[: len(data) // 2])
    with pytest.raises(cndt.MapFormatError) as caught:
        cndt.ClusteredNdtOcTree.from_file(str(path))
    assert str(path) in str(caught.value)
    result = run_cli(cli, "info", path, check=False)
    assert result.returncode != 0 and str(caught.value) in result.stderr
    with pytest.raises(cndt.MapFormatError):
        cndt.ClusteredNdtOcTree.from_bytes(b"# Octomap OcTree file\nid Nonsense\n")


def test_readers_raise_input_errors_naming_the_file(tmp_path):
    with pytest.raises(cndt.InputError) as caught:
        cndt.read_kitti_sequence(str(tmp_path / "nowhere"))  # raised at the call, not at the first scan
    assert "nowhere" in str(caught.value)
    sequence = tmp_path / "seq"
    (sequence / "velodyne").mkdir(parents=True)
    (sequence / "velodyne" / "000000.bin").write_bytes(b"\0" * 17)
    scans = cndt.read_kitti_sequence(str(sequence), pose="identity")
    with pytest.raises(cndt.InputError) as caught:
        next(scans)
    assert caught.value.path.endswith("000000.bin") and "16" in caught.value.problem
    with pytest.raises(cndt.InputError, match="poses.txt"):
        cndt.KittiSequence(str(sequence))
    bad_pcd = tmp_path / "bad.pcd"
    bad_pcd.write_text("not a pcd\n")
    with pytest.raises(cndt.InputError, match="bad.pcd"):
        next(cndt.read_pcd(str(bad_pcd)))
    with pytest.raises(IndexError):
        cndt.KittiSequence(str(sequence), pose="identity").read(5)


def test_unwritable_output_is_a_file_error(tmp_path):
    tree = cndt.ClusteredNdtOcTree(0.5)
    with pytest.raises(cndt.FileError):
        tree.write(str(tmp_path / "no" / "such" / "folder" / "map.ot"))
    with pytest.raises(cndt.FileError):
        cndt.write_point_cloud_pcd(str(tmp_path / "no" / "x.pcd"), np.zeros((1, 3)))
