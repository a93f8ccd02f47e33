"""A short run-up in fmpy: the EHL damping follows
the operating point through the map, the frozen single-point table does not.

One FMU2Slave instance per case runs examples/run_up.py's drive: driveMode 1
(the speed-held drive), referenceSpeed ramped 500 -> 1500 rpm in 0.25 s
between holds of 0.025 s, T1 = T2 = 300 N m, oil at 50 degC, dampingModel 2
(EHL full), zetaAdditional 0.02 (the example's choice, so that the teeth stay
in contact; the film alone rattles from ~900 rpm, docs/frequency_response.md "Frequency
response"). The film's zeta is zeta - zetaAdditional; its cycle mean is the
moving mean over the last mesh period (the pinion turning by 2 pi / z1).

Oracle: `gearpair study --model full --json` (a direct tooth pass) at the
run's cycle-mean speed and torque over that last mesh period.

Tolerance 5%, its parts:
  - the map's interpolation error against direct passes: zeta mean 0.33%,
    zeta max 2.12% at worst over 12 off-grid points (docs/operating_map.md "Operating map
    of the EHL damping", asserted at 3% by tests/operating_map.rs);
  - the tracker: the table moves when the rigid-body speed moved by more
    than 0.5% in ln(speed) (`TRACK_LOG_TOLERANCE`), and zeta ~ w^-0.95 at
    300 N m (study: 1.43e-3, 7.43e-4, 3.83e-4 at 500, 1000, 2000 rpm), so
    <= 0.5%;
  - the sampled cycle mean: a trapezoid over 320 communication points per
    mesh period at 1500 rpm (h = 2.5e-6 s) across the narrow peak of
    zeta(t) at the end of single-pair contact (at 1e-5 s the single-cycle
    mean scatters by 6% at 1500 rpm, 15% low at 4000 rpm: examples/run_up.py).
Measured (this run, 1504.1 rpm at the end): map -0.23% from the study; the
frozen table +185% (2.85 times), and -0.02% from the study at 500 rpm, its
start. The frozen table is asserted outside the 5% (it keeps the 500 rpm
damping) and within 5% of the start's study.
"""

import math
import sys

import numpy as np
import pytest

from gearpair_host import ROOT, gearpair_bin

sys.path.insert(0, str(ROOT / "examples"))

import run_up  # noqa: E402  (examples/run_up.py)

ZETA_ADDITIONAL = 0.02
TORQUE = 300.0
OIL_C = 50.0
#: Communication step [s]: 320 points per mesh period at 1500 rpm (the film's
#: zeta(t) has a narrow peak at the end of single-pair contact, ~5% of the
#: cycle; examples/run_up.py).
INTERVAL = 2.5e-6
#: Tolerance of the cycle-mean zeta against `gearpair study` (module docs).
TOLERANCE = 0.05


@pytest.fixture(scope="module")
def schedule():
    # base_rpm at the end speed: T1 = TORQUE throughout.
    return run_up.Schedule(500.0, 1500.0, TORQUE, base_rpm=1500.0, ramp_time=0.25, hold=0.025)


@pytest.fixture(scope="module")
def runs(fmu_path, model_description, unzipdir, schedule):
    return {case: run_up.run_up(fmu_path, schedule, case == "frozen", ZETA_ADDITIONAL, OIL_C,
                                interval=INTERVAL, model_description=model_description,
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


@pytest.fixture(scope="module")
def drive(model_description):
    """(w_d [rad/s], zeta_d) of the speed-held drive (start values)."""
    start = {v.name: v.start for v in model_description.modelVariables}
    return 2.0 * math.pi * float(start["driveFrequency"]), float(start["driveDampingRatio"])


def rec_window_times(rec):
    return rec["time"][last_cycle(rec)[2]]


def drive_response(schedule, drive, t):
    """Rigid-body speed W(t) [rad/s] of the held drive after the ramp's end
    (the start transient has decayed by exp(-zeta_d w_d ramp_time), 1e-10)."""
    w_d, zeta = drive
    w_dd = w_d * math.sqrt(1.0 - zeta**2)
    a = (schedule.w1 - schedule.w0) / schedule.ramp_time
    tau = np.asarray(t) - (schedule.hold + schedule.ramp_time)
    error = -(a / w_dd) * np.exp(-zeta * w_d * tau) * np.sin(w_dd * tau)
    return schedule.w1 - error


def test_map_follows_the_run_up_and_the_frozen_table_keeps_the_start(runs, schedule, drive):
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
    # Precondition: the drive reached the end speed. Oracle: the speed-held
    # drive's closed loop on the rigid-body speed W (docs/drivetrain.md "In a
    # drivetrain": (2 zeta_d w_d s + w_d^2) / (s^2 + 2 zeta_d w_d s + w_d^2)
    # from referenceSpeed), whose error after the ramp's end is
    # -(a / w_dd) exp(-zeta_d w_d t) sin(w_dd t), w_dd = w_d sqrt(1 - zeta_d^2),
    # a the ramp's acceleration; averaged over the same last mesh period.
    expected = run_up.rpm(np.mean(drive_response(schedule, drive, rec_window_times(runs["map"]))))
    # 1e-4: the mean of the mesh vibration in omega1 over the window
    # (omega1 - W, ~ the change of dte' over the period / (2 r_b1)) and the
    # torque disturbances of the EHL tractions; measured 7e-7.
    print(f"end speed {w_end:.3f} rpm, analytic drive response {expected:.3f} rpm")
    assert w_end == pytest.approx(expected, rel=1e-4)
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
    the run goes to the end (the first test checks the end time). The map
    run stays inside the range the example sets (the start speed to 1.25 x
    the end speed; it starts at the edge, within the tracking tolerance)
    and logs nothing.

    The map's torque is the quasi-static mesh torque of the applied torques
    (docs/fmu.md "Operating map"): during the ramp it exceeds T2 by J2 dW/dt,
    so the frozen range (300 N m) may also see a torque excursion; the speed
    leaves it exactly once."""
    log = runs["frozen"]["log"]
    assert all(status == 0 for status, _, _ in log), log
    speed = [m for _, _, m in log if "pinion speed" in m]
    assert len(speed) == 1, log  # one excursion: the speed leaves 500 rpm once
    assert "speedMin..speedMax" in speed[0]
    for _, _, m in log:
        assert "pinion speed" in m or "pinion torque" in m, m
    assert runs["map"]["log"] == []
