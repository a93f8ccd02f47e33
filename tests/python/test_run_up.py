"""A short run-up in fmpy (issue 10, "Showing it"): the EHL damping follows
the operating point through the map, the frozen single-point table does not.

One FMU2Slave instance per case runs examples/run_up.py's drive: driveMode 1
(the speed-held drive), referenceSpeed ramped 500 -> 1500 rpm in 0.25 s
between holds of 0.025 s, T1 = T2 = 300 N m, oil at 50 degC, dampingModel 2
(EHL full), zetaAdditional 0.02 (the example's choice, so that the teeth stay
in contact; the film alone rattles from ~900 rpm, README "Frequency
response"). The film's zeta is zeta - zetaAdditional; its cycle mean is the
moving mean over the last mesh period (the pinion turning by 2 pi / z1).

Oracle: `gearpair study --model full --json` (a direct tooth pass) at the
run's cycle-mean speed and torque over that last mesh period.

Tolerance 5%, its parts:
  - the map's interpolation error against direct passes: zeta mean 0.33%,
    zeta max 2.12% at worst over 12 off-grid points (README "Operating map
    of the EHL damping", asserted at 3% by tests/operating_map.rs);
  - the tracker: the table moves when the operating point moved by more
    than 0.5% in ln(speed) (`TRACK_LOG_TOLERANCE`), and zeta ~ w1^-1.1
    (zeta mean 1.3e-3 at 500 rpm, 1.1e-4 at 4500 rpm), so <= 0.6% in zeta;
  - the sampled cycle mean: a trapezoid over 80 communication points per
    mesh period at 1500 rpm (h = 1e-5 s), across the two LPSTC/HPSTC jumps
    of zeta(t) per cycle.
Measured (the run below): within 1% for the map; the frozen table's mean
stays at its 500 rpm value, 2.9 times the study's at 1500 rpm.
"""

import math
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))

import run_up  # noqa: E402  (examples/run_up.py)

ZETA_ADDITIONAL = 0.02
TORQUE = 300.0
OIL_C = 50.0
#: Tolerance of the cycle-mean zeta against `gearpair study` (module docs).
TOLERANCE = 0.05


def gearpair_bin() -> pathlib.Path:
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    path = target / "release" / "gearpair"
    if not path.is_file():
        subprocess.run(["cargo", "build", "--release", "--bin", "gearpair"], cwd=ROOT, check=True)
    return path


@pytest.fixture(scope="module")
def schedule():
    return run_up.Schedule(500.0, 1500.0, TORQUE, TORQUE, ramp_time=0.25, hold=0.025)


@pytest.fixture(scope="module")
def runs(fmu_path, model_description, unzipdir, schedule):
    return {case: run_up.run_up(fmu_path, schedule, case == "frozen", ZETA_ADDITIONAL, OIL_C,
                                interval=1e-5, model_description=model_description,
                                unzipdir=unzipdir)
            for case in ("map", "frozen")}


def last_cycle(rec):
    """(cycle-mean speed [rpm], film zeta cycle mean) over the last mesh
    period, and the samples of that period."""
    t, phi = rec["time"], rec["phi1"]
    window = phi >= phi[-1] - 2.0 * math.pi / rec["z1"]
    w = run_up.rpm(run_up.cycle_mean(t, phi, rec["omega1"], rec["z1"])[-1])
    z = run_up.cycle_mean(t, phi, run_up.film_zeta(rec), rec["z1"])[-1]
    return w, z, window


def test_map_follows_the_run_up_and_the_frozen_table_keeps_the_start(runs, schedule):
    binary = gearpair_bin()
    results = {}
    for case, rec in runs.items():
        assert rec["time"][-1] == pytest.approx(schedule.stop_time)
        for name in run_up.RECORDED:
            assert np.all(np.isfinite(rec[name])), (case, name)
        w, z, window = last_cycle(rec)
        # The comparison holds in drive-side contact (the film's damping is
        # 0 while the teeth are apart): the run's precondition.
        assert np.all(rec["contactState"][window] == 1), case
        results[case] = (w, z)
    w_end = results["map"][0]
    # The drive reached the end speed (the held rigid-body speed follows the
    # reference to 5e-8 in steady state, README "In a drivetrain"; 0.5%
    # allows the 20 Hz drive mode's decay after the ramp and the mesh ripple).
    assert w_end == pytest.approx(1500.0, rel=5e-3)
    at_end = run_up.study_zeta_mean(binary, w_end, TORQUE, OIL_C)
    at_start = run_up.study_zeta_mean(binary, 500.0, TORQUE, OIL_C)
    z_map, z_frozen = results["map"][1], results["frozen"][1]
    print(f"end {w_end:.1f} rpm: study {at_end:.4e}, map {z_map:.4e} ({z_map / at_end - 1:+.2%}), "
          f"frozen {z_frozen:.4e} ({z_frozen / at_end - 1:+.2%}); study at 500 rpm {at_start:.4e} "
          f"(frozen {z_frozen / at_start - 1:+.2%})")
    assert z_map == pytest.approx(at_end, rel=TOLERANCE)
    assert z_frozen != pytest.approx(at_end, rel=TOLERANCE)
    # The frozen table keeps the start's damping (same tolerance: the start
    # table is a direct pass, the other two parts apply).
    assert z_frozen == pytest.approx(at_start, rel=TOLERANCE)


def test_frozen_table_logs_the_excursion_and_runs_on(runs):
    """A speed outside the map (here the collapsed range) is information,
    status fmi2OK, once per excursion (docs/fmu.md "Operating map"), and
    the run goes to the end (the first test checks the end time)."""
    log = runs["frozen"]["log"]
    assert log, "no logOperatingMap message"
    assert all(status == 0 for status, _, _ in log)
    assert any("pinion speed" in message and "speedMin..speedMax" in message for _, _, message in log)
