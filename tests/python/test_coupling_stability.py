"""The two-stage chain coupled explicitly in fmpy (examples/two_stage_coupling.py)
cannot run away silently (docs/drivetrain.md, "Communication step").

Oracles:
- stage 1's calculated parameter stableCommunicationStep is 2 shaftDamping /
  shaftStiffness (dynamics/flange.rs, F3 with J_b -> 0): 7.922e-5 s for the
  default shaft (c_s = 1.26 N m s/rad, k_s = 31808.6 N m/rad);
- at half of it the chain is stable: the shaft torque's oscillation does not
  grow over 0.05 s (growth <= 1.5), every step fmi2OK;
- at 5e-4 s and 1e-3 s (6 and 13 times it; the linear two-mass analysis,
  scripts/coupling_stability.py, puts the largest stable step at 1.2e-4 s)
  the run ends with fmi2Discard, whose log line names the unphysical state
  and, for the FMU that owns the shaft, the stable step; no single
  fmi2DoStep takes more than a second.
"""

import importlib.util
import math
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("two_stage_coupling",
                                               ROOT / "examples" / "two_stage_coupling.py")
coupling = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(coupling)

SAFE = 2 * 1.26 / 31808.62561759665


def test_half_the_stable_step_is_stable(model_description, unzipdir):
    row = coupling.run(model_description, unzipdir, SAFE / 2, 0.05)
    assert math.isclose(row["stableCommunicationStep"], SAFE, rel_tol=1e-12), row
    assert row["status"] == "stable", row
    assert row["growth"] <= 1.5, row
    assert row["max_step_s"] < 1.0, row


@pytest.mark.parametrize("h", [5e-4, 1e-3])
def test_a_runaway_is_discarded_with_the_cause_and_the_safe_step(model_description, unzipdir, h):
    row = coupling.run(model_description, unzipdir, h, 0.1)
    assert row["status"] == "discard", row
    assert "unphysical state" in row["message"], row
    assert "Likely cause" in row["message"], row
    assert row["max_step_s"] < 1.0, row
    if "coupling of the shaft (loadMode 1" in row["message"]:
        # The step as the FMU writes it (Rust's 7.922e-5).
        assert f"{SAFE:.3e}".replace("e-05", "e-5") in row["message"], row
