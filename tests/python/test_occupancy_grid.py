"""The 2D occupancy grid from Python: the same grid and the same files as `cndt export MAP.ot -o MAP.pgm`."""

import numpy as np
import pytest

import cndt_octomap as cndt
from conftest import run_cli

BAND = (-1.5, 1.5)  # metres: the box scan's car (z -1.3..0.3) and walls, not its floor or ceiling


def box_map(box_scan):
    points, labels, origin = box_scan
    tree = cndt.ClusteredNdtOcTree(0.4)
    tree.insert_point_cloud(points, origin, labels)
    return tree


def band_settings():
    settings = cndt.GridProjectionSettings()
    settings.z_min, settings.z_max = BAND
    return settings


def state_at(grid, x, y):
    pixel = grid.pixel_of(x, y)
    assert pixel is not None, (x, y)
    return grid.at(*pixel)


def test_settings_have_the_cpp_defaults():
    s = cndt.GridProjectionSettings()
    assert s.z_min is None and s.z_max is None
    assert s.occupied_threshold is None and s.free_threshold is None
    assert s.min_height_above_ground_m == pytest.approx(0.3) and s.max_height_above_ground_m == pytest.approx(2.0)


def test_the_car_blocks_its_columns_and_the_space_before_it_is_free(box_scan):
    grid = cndt.project_to_grid(box_map(box_scan), band_settings())
    assert (grid.z_min, grid.z_max) == BAND and grid.ground_z is None
    assert grid.resolution == pytest.approx(0.4)
    assert state_at(grid, 3.0, 0.0) == cndt.GridCellState.Occupied   # the parked car
    assert state_at(grid, 1.0, 0.0) == cndt.GridCellState.Free       # between the sensor and the car
    assert state_at(grid, 4.9, 2.5) == cndt.GridCellState.Occupied   # a wall
    assert grid.pixel_of(50.0, 0.0) is None


def test_cells_and_occupancy_are_read_only_views_that_agree_with_the_counts(box_scan):
    grid = cndt.project_to_grid(box_map(box_scan), band_settings())
    cells = grid.cells
    assert cells.shape == (grid.height, grid.width) and cells.dtype == np.uint8
    assert not cells.flags.writeable and cells.base is not None  # a view of the grid, not a copy
    for state in (cndt.GridCellState.Unknown, cndt.GridCellState.Free, cndt.GridCellState.Occupied):
        assert np.count_nonzero(cells == int(state)) == grid.count(state)
    x, y = grid.pixel_of(3.0, 0.0)
    assert cells[y, x] == int(cndt.GridCellState.Occupied)
    occupancy = grid.occupancy
    assert occupancy.shape == cells.shape and occupancy.dtype == np.float32
    unknown = cells == int(cndt.GridCellState.Unknown)
    assert np.all(np.isnan(occupancy[unknown])) and not np.any(np.isnan(occupancy[~unknown]))
    assert occupancy[y, x] >= 0.5
    with pytest.raises(ValueError):
        cells[0, 0] = 1
    del grid  # the arrays keep the grid alive
    assert cells[y, x] == int(cndt.GridCellState.Occupied)


def test_files_are_byte_for_byte_those_of_cndt_export(tmp_path, cli, box_scan):
    map_file = tmp_path / "map.ot"
    box_map(box_scan).write(str(map_file))
    (tmp_path / "py").mkdir()
    (tmp_path / "cli").mkdir()
    tree = cndt.ClusteredNdtOcTree.from_file(str(map_file))
    cndt.write_map_server_map(cndt.project_to_grid(tree, band_settings()), str(tmp_path / "py" / "grid.pgm"))
    run_cli(cli, "export", map_file, "-o", tmp_path / "cli" / "grid.pgm", "--z-min", str(BAND[0]),
            "--z-max", str(BAND[1]), "-q")
    for name in ("grid.pgm", "grid.yaml"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    assert cndt.map_server_yaml_path(str(tmp_path / "py" / "grid.pgm")) == str(tmp_path / "py" / "grid.yaml")


def test_default_band_follows_the_ground(box_scan):
    tree = box_map(box_scan)
    ground = cndt.estimate_ground_height(tree)
    assert ground is not None
    grid = cndt.project_to_grid(tree)
    assert grid.ground_z == pytest.approx(ground)
    assert grid.z_min == pytest.approx(ground + 0.3) and grid.z_max == pytest.approx(ground + 2.0)
    assert cndt.estimate_ground_height(cndt.ClusteredNdtOcTree(0.4)) is None


def test_bad_bands_and_empty_grids_raise(box_scan):
    tree = box_map(box_scan)
    settings = cndt.GridProjectionSettings()
    settings.z_min, settings.z_max = 1.0, 0.5
    with pytest.raises(ValueError):
        cndt.project_to_grid(tree, settings)
    settings.z_min, settings.z_max = 100.0, 101.0
    with pytest.raises(cndt.EmptyGridError):
        cndt.project_to_grid(tree, settings)
    assert issubclass(cndt.EmptyGridError, cndt.Error)
    with pytest.raises(cndt.EmptyGridError):
        cndt.project_to_grid(cndt.ClusteredNdtOcTree(0.4))
