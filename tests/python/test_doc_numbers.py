"""The numbers README.md and docs/*.md quote from runs are what the runs give
today (scripts/doc_numbers.py renders each quoted block from its run; a
block is stale when one of its printed digits differs).

- fmu-size: the built gearpair.fmu and its library;
- default-run: the default experiment in fmpy, exactly as
  `fmpy simulate gearpair.fmu` runs it (examples/simulate_baseline.py);
- two-stage: checked in tests/python/test_two_stage_gearbox.py, which runs
  the example anyway.

Regenerate the blocks with `python scripts/doc_numbers.py write`.
"""

import importlib.util
import math
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("doc_numbers", ROOT / "scripts" / "doc_numbers.py")
doc_numbers = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(doc_numbers)


def assert_quoted(name, rendered):
    quoted = doc_numbers.quoted_blocks().get(name, [])
    assert quoted, f"no document quotes the block {name}"
    stale = doc_numbers.differences(name, rendered)
    assert not stale, (
        f"block {name} is stale in {[str(p.relative_to(ROOT)) for p, _ in stale]}; the run gives\n"
        f"{rendered}\nrun: python scripts/doc_numbers.py write --only {name}")


def test_every_quoted_block_has_a_renderer():
    assert set(doc_numbers.quoted_blocks()) <= set(doc_numbers.BLOCKS)


def test_quoted_fmu_size_is_the_built_fmu(fmu_path):
    assert_quoted("fmu-size", doc_numbers.render_fmu_size(doc_numbers.fmu_size_data(fmu_path)))


def test_quoted_default_run_is_what_fmpy_simulate_gives(fmu_path):
    d = doc_numbers.default_run_data(fmu_path)
    # What the default experiment must show (README): the EHL film, the
    # mesh cycle resolved (<= 1/20 of the mesh period), a few dozen cycles,
    # a film zeta varying over the cycle (max/min > 10 over the last cycles:
    # the double-contact zones against the pitch point), the teeth in contact.
    assert d["dampingModel"] == 2
    assert d["points_per_mesh_cycle"] >= 20
    assert 20 <= d["mesh_cycles"] <= 60
    assert d["film_zeta_max"] > 10 * d["film_zeta_min"] > 0
    assert d["contact_states"] == [1]
    assert d["outputs_finite"]
    # The speed-held drive at nominalSpeed, 2000 rpm: within 0.1 % after
    # the start (drive time constant 11 ms, docs/drivetrain.md).
    assert math.isclose(d["omega1_mean_rpm"], 2000.0, rel_tol=1e-3)
    assert_quoted("default-run", doc_numbers.render_default_run(d))
