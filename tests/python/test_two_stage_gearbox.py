"""examples/two_stage_gearbox.py: two gearpair instances and the
shaft between them in libcosim, described by its OspSystemStructure.xml.

Oracles: the kinematics of two stages, speed ratio = (z1/z2)(z3/z4) =
(25/50)(30/60) = 0.25, within 1e-3 (cycle means over whole mesh cycles of
both stages; the shaft's twist change over the window is the only
deviation); the power balance power_in = power_out + mesh_losses within
1 % of power_in (cycle means of the integrated works; the residual is the
co-simulation coupling of the shaft and the work the prescribed k(s), e(s)
of the lumped mesh model do, docs/drivetrain.md "Two-stage gearbox").
"""

import importlib.util
import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("doc_numbers", ROOT / "scripts" / "doc_numbers.py")
doc_numbers = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(doc_numbers)


def test_two_stage_gearbox_ratio_and_power_balance(fmu_path, tmp_path):
    r = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "two_stage_gearbox.py"), "--out", str(tmp_path),
         "--fmu", fmu_path, "--figure", str(tmp_path / "fig.png")],
        capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    res = json.loads((tmp_path / "two_stage.json").read_text())
    assert res["expected_ratio"] == 25 / 50 * 30 / 60
    assert abs(res["speed_ratio"] / res["expected_ratio"] - 1) < 1e-3, res
    balance = res["power_in"] - res["power_out"] - res["mesh_losses"]
    assert abs(balance) < 0.01 * res["power_in"], res
    assert res["mesh_losses"] > 0, res
    assert (tmp_path / "fig.png").stat().st_size > 0
    # docs/drivetrain.md quotes this run's table (scripts/doc_numbers.py).
    rendered = doc_numbers.render_two_stage(res)
    stale = doc_numbers.differences("two-stage", rendered)
    assert doc_numbers.quoted_blocks().get("two-stage") and not stale, (
        f"docs/drivetrain.md's two-stage table is stale; the run gives\n{rendered}\n"
        "run: python scripts/doc_numbers.py write --only two-stage")
