"""examples/map_simulated.py runs end to end and writes its plot."""

import subprocess
import sys

from conftest import SOURCE_DIR


def test_example_maps_a_simulated_sequence_and_plots_removal(tmp_path):
    plot, map_file = tmp_path / "removal.png", tmp_path / "map.ot"
    result = subprocess.run(
        [sys.executable, str(SOURCE_DIR / "examples" / "map_simulated.py"), "--preset", "high-dynamic", "--scans",
         "6", "-o", str(plot), "--map", str(map_file)],
        capture_output=True, text=True, check=True)
    lines = result.stdout.splitlines()
    assert lines[0].startswith("high-dynamic (seed 1), 6 scans, c-ndt-om at 0.6 m")
    rows = [line.split() for line in lines[2:8]]
    assert [int(r[0]) for r in rows] == list(range(6))
    assert any(int(r[1]) > 0 for r in rows), "the preset has moving objects"
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and map_file.stat().st_size > 1000
