"""examples/design_map_dask.py on a dask.distributed LocalCluster:
`--grid 2x2 --workers 2 --out DIR` writes DIR/design_map.json and
DIR/design_map.png, one `gearpair sweep` per grid point.

Checks: the JSON's axes and 2x2 grid of peak dynamic factors, each equal to
the largest dynamic factor of the same sweep run directly (the Dask path
changes nothing: same binary, same arguments, a deterministic sweep), and a
PNG file. The binary is $CARGO_TARGET_DIR/release/gearpair (built here if
missing).
"""

import json
import subprocess
import sys

from gearpair_host import ROOT, gearpair_bin


def test_design_map_2x2_on_a_local_cluster(tmp_path):
    binary = gearpair_bin()
    steps = "11"
    out = subprocess.run(
        [sys.executable, str(ROOT / "examples/design_map_dask.py"),
         "--grid", "2x2", "--workers", "2", "--out", str(tmp_path),
         "--bin", str(binary), "--steps", steps],
        capture_output=True, text=True, timeout=300,
    )
    assert out.returncode == 0, out.stderr[-2000:]
    data = json.loads((tmp_path / "design_map.json").read_text())
    png = (tmp_path / "design_map.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    assert data["tip_relief_um"] == [0.0, 30.0]
    assert data["torque_nm"] == [100.0, 400.0]
    grid = data["peak_dynamic_factor"]
    assert len(grid) == 2 and all(len(row) == 2 for row in grid)
    for i, relief in enumerate(data["tip_relief_um"]):
        for j, torque in enumerate(data["torque_nm"]):
            direct = subprocess.run(
                [str(binary), "sweep", "--from-rpm", "1000", "--to-rpm", "5000",
                 "--steps", steps, "--torque", str(torque), "--oil-temp", "50",
                 "--model", "const", "--zeta", "0.05", "--direction", "both",
                 "--tip-relief", str(relief), "--threads", "1", "--json"],
                capture_output=True, text=True, check=True,
            )
            points = json.loads(direct.stdout)["points"]
            peak = max(p["dynamic_factor"] for p in points)
            assert grid[i][j] == peak, (relief, torque, grid[i][j], peak)
