"""Shared fixtures: the real data folder, the cndt command, small scans."""

import os
import pathlib
import shutil
import subprocess

import numpy as np
import pytest


SOURCE_DIR = pathlib.Path(os.environ.get("CNDT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
DATA_DIR = pathlib.Path(os.environ.get("CNDT_DATA_DIR", SOURCE_DIR.parent / "shared" / "data"))


def data_path(*parts: str) -> pathlib.Path:
    path = DATA_DIR.joinpath(*parts)
    if not path.exists():
        pytest.skip(f"{path}: the real data is not here")
    return path


@pytest.fixture
def cli() -> str:
    """The cndt command of the same build."""
    # ctest names the build's own (empty when it has none); run by hand, the one on PATH.
    path = os.environ["CNDT_CLI"] if "CNDT_CLI" in os.environ else shutil.which("cndt")
    if not path:
        pytest.skip("the cndt command was not built (CNDT_BUILD_TOOLS=OFF)")
    return path


def run_cli(cli: str, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    return subprocess.run([cli, *map(str, args)], capture_output=True, text=True, check=check)


@pytest.fixture
def box_scan():
    """A synthetic scan: the walls of a 10 m box around the sensor, labelled as a building, with a
    parked car (class 10) in front of it; points, labels, origin."""
    rng = np.random.default_rng(7)
    n = 4000
    walls = rng.uniform(-5, 5, size=(n, 3)).astype(np.float32)
    side = rng.integers(0, 3, size=n)
    walls[np.arange(n), side] = np.where(rng.random(n) < 0.5, -5.0, 5.0)
    car = (rng.uniform(-0.8, 0.8, size=(500, 3)) + np.array([3.0, 0.0, -0.5])).astype(np.float32)
    points = np.vstack([walls, car])
    labels = np.concatenate([np.full(n, 50, np.uint32), np.full(500, 10 | (7 << 16), np.uint32)])
    return points, labels, np.zeros(3)
