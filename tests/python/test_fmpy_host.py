"""gearpair.fmu in fmpy .

Oracles: the FMI 2.0.4 standard; docs/fmu.md (start values, names); the moment
balance T2 = T1 z2/z1 of the start values (no net acceleration, so omega1
stays at nominalSpeed on average).
"""

import json
import math
import pathlib
import subprocess
import sys
import threading

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu
from fmpy.fmi1 import FMICallException

from gearpair_host import STEP, Recorder, all_finite, initialize, run, slave

OUTPUTS = ["omega1", "omega2", "dte", "meshForce", "meshStiffness", "zeta", "meshDeflection"]


def test_fmpy_validate_reports_no_problem(fmu_path):
    assert validate_fmu(fmu_path) == []
    # The command line too: its exit code is the number of problems.
    fmpy_cli = pathlib.Path(sys.executable).with_name("fmpy")
    r = subprocess.run([str(fmpy_cli), "validate", fmu_path], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


def test_simulate_baseline_gives_finite_outputs_at_nominal_speed(fmu_path, model_description):
    result = simulate_fmu(fmu_path, output=OUTPUTS)
    stop = float(model_description.defaultExperiment.stopTime)
    assert result["time"][-1] == pytest.approx(stop)
    for name in OUTPUTS:
        assert np.all(np.isfinite(result[name])), name
    nominal = next(v for v in model_description.modelVariables if v.name == "nominalSpeed")
    # Balanced start torques: mean speed = nominalSpeed. 1% bounds the mean
    # of a mesh vibration whose speed ripple is ~0.1% (omega ripple ~
    # w_mesh * dte / r_b with dte ~ 1 um).
    assert np.mean(result["omega1"]) == pytest.approx(float(nominal.start), rel=1e-2)


def test_start_values_through_fmpy(fmu_path):
    """A user's start value (T1 = 200 N m and T2 to balance) is applied."""
    result = simulate_fmu(fmu_path, start_values={"T1": 200.0, "T2": 200.0}, stop_time=2e-3,
                          output=["omega1"])
    assert np.all(np.isfinite(result["omega1"]))


def test_fmu_state_get_set_continues_identically(model_description, unzipdir, vrs):
    """Checklist sec. 7 (FMPy tests/test_fmu_state.py pattern): save at t1,
    run on, restore, run on again: the two continuations are equal."""
    s = slave(model_description, unzipdir)
    initialize(s, vrs=vrs, damping_model=0)
    run(s, vrs, OUTPUTS, 20)
    t1 = 20 * STEP
    state = s.getFMUstate()
    first = run(s, vrs, OUTPUTS, 20, t0=t1)
    s.setFMUstate(state)
    second = run(s, vrs, OUTPUTS, 20, t0=t1)
    s.freeFMUstate(state)
    s.terminate()
    s.freeInstance()
    assert first == second


def test_serialized_state_continues_identically_in_a_fresh_instance(model_description, unzipdir, vrs):
    """Checklist sec. 7: bytes saved mid-run restore in a new instance and
    continue bit-identically."""
    a = slave(model_description, unzipdir, "a")
    initialize(a, vrs=vrs, damping_model=0)
    run(a, vrs, OUTPUTS, 20)
    state = a.getFMUstate()
    data = a.serializeFMUstate(state)
    a.freeFMUstate(state)
    b = slave(model_description, unzipdir, "b")
    restored = b.deSerializeFMUstate(data)
    b.setFMUstate(restored)
    b.freeFMUstate(restored)
    t1 = 20 * STEP
    assert run(a, vrs, OUTPUTS, 20, t0=t1) == run(b, vrs, OUTPUTS, 20, t0=t1)
    a.freeInstance()
    b.freeInstance()


@pytest.mark.parametrize("damping_model", [2, 1])
def test_serialized_state_continues_identically_in_another_process(
        model_description, unzipdir, vrs, tmp_path, damping_model):
    """"a versioned byte layout that a different instance, in
    another process, restores to continue bit-identically". With the EHL
    tables (dampingModel 2, the default: per-pair D_n and tractions; and 1,
    pitch-point radii) instance A runs to t1 and its serialized state goes
    to a file; a separate Python process (restore_state_child.py) restores
    it in a fresh instance and continues to t2 while A continues to t2 here.
    Oracle: determinism of the restored state; the outputs must be equal
    bit for bit (==, floats passed through json's round-trip repr)."""
    steps1, steps2 = 20, 30
    a = slave(model_description, unzipdir, f"a-{damping_model}")
    initialize(a, vrs=vrs, damping_model=damping_model)
    run(a, vrs, OUTPUTS, steps1)
    t1 = steps1 * STEP
    state = a.getFMUstate()
    state_file = tmp_path / "state.bin"
    state_file.write_bytes(a.serializeFMUstate(state))
    a.freeFMUstate(state)
    out_json = tmp_path / "child.json"
    child = pathlib.Path(__file__).with_name("restore_state_child.py")
    # The child runs while A continues here (.venv's python: sys.executable).
    proc = subprocess.Popen(
        [sys.executable, str(child), unzipdir, str(state_file), repr(t1), str(steps2), str(out_json)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    here = run(a, vrs, OUTPUTS, steps2, t0=t1)
    a.terminate()
    a.freeInstance()
    out, err = proc.communicate(timeout=600)
    assert proc.returncode == 0, out + err
    there = json.loads(out_json.read_text())
    assert len(there) == steps2
    assert [list(row) for row in here] == there
    # The EHL mesh damping acts in the restored run: zeta (LK2011 eq. 14,
    # from the table's D_n) > 0 wherever the teeth are in contact (mesh
    # force > 0; the small EHL damping lets the start transient separate
    # the teeth now and then, with zeta = 0 there).
    zeta, force = OUTPUTS.index("zeta"), OUTPUTS.index("meshForce")
    in_contact = [row for row in there if row[force] > 0.0]
    assert in_contact
    assert all(row[zeta] > 0.0 for row in in_contact)


def test_reset_loop_repeats_the_first_run(model_description, unzipdir, vrs):
    """FMI 2.0.4 sec. 2.1.6 (Reference-FMUs#204): reset, set, initialize,
    step, as a parameter sweep does; every pass equals a fresh instance."""
    torques = [100.0, 200.0, 300.0]
    fresh = []
    for t1 in torques:
        s = slave(model_description, unzipdir, f"fresh-{t1}")
        initialize(s, {"T1": t1}, vrs=vrs, damping_model=0)
        fresh.append(run(s, vrs, OUTPUTS, 10))
        s.freeInstance()
    s = slave(model_description, unzipdir, "sweep")
    for sweep in range(3):
        for t1, expected in zip(torques, fresh):
            initialize(s, {"T1": t1}, vrs=vrs, damping_model=0)
            assert run(s, vrs, OUTPUTS, 10) == expected, (sweep, t1)
            s.terminate()
            s.reset()
    s.freeInstance()


def test_several_instances_on_threads(model_description, unzipdir, vrs):
    """Independent instances (fmi-standard#2151): 4 threads stepping at once
    give the same results as the same runs one after the other."""
    torques = [100.0, 150.0, 250.0, 300.0]

    def one(t1, out, k):
        s = slave(model_description, unzipdir, f"thread-{k}")
        initialize(s, {"T1": t1}, vrs=vrs, damping_model=0)
        out[k] = run(s, vrs, OUTPUTS, 50)
        s.freeInstance()

    sequential = [None] * len(torques)
    for k, t1 in enumerate(torques):
        one(t1, sequential, k)
    parallel = [None] * len(torques)
    threads = [threading.Thread(target=one, args=(t1, parallel, k)) for k, t1 in enumerate(torques)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert parallel == sequential
    assert all(all_finite(rows) for rows in parallel)


def test_wrong_guid_fails_with_a_log_message(model_description, unzipdir):
    rec = Recorder()
    with pytest.raises(Exception, match="instantiate"):
        slave(model_description, unzipdir, "wrong", guid="{00000000-0000-0000-0000-000000000000}",
              recorder=rec)
    assert any("GUID" in m for _, _, m in rec.messages), rec.messages
    assert all(cat == "logStatusError" for _, cat, _ in rec.messages)


def test_errors_are_logged_and_leave_the_instance_usable(model_description, unzipdir, vrs):
    rec = Recorder()
    s = slave(model_description, unzipdir, "errors", recorder=rec)
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=STEP)
    assert "expected state StepComplete, was Instantiated" in rec.messages[-1][2]
    with pytest.raises(FMICallException):
        s.setReal([vrs["T1"]], [math.nan])
    assert "T1" in rec.messages[-1][2]
    initialize(s, vrs=vrs, damping_model=0)
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=1.0, communicationStepSize=STEP)
    assert "does not match" in rec.messages[-1][2]
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=STEP)
    s.freeInstance()


def test_display_units_convert_start_values(fmu_path):
    """UnitDefinitions: fmpy converts a start value given in a display unit
    with factor and offset (display = factor * SI + offset): 3000 rpm =
    3000 pi / 30 rad/s exactly as the definition of rpm; the mean speed of
    a balanced pair stays there (1%, as in the baseline test)."""
    result = simulate_fmu(fmu_path, start_values={"nominalSpeed": (3000.0, "rpm")}, stop_time=2e-3,
                          output=["omega1"])
    assert np.mean(result["omega1"]) == pytest.approx(3000.0 * math.pi / 30.0, rel=1e-2)


def test_oil_temperature_in_degc(model_description, unzipdir, vrs):
    """degC: offset -273.15 (ITS-90), so 75 degC is 348.15 K."""
    from fmpy.simulation import apply_start_values

    s = slave(model_description, unzipdir, "degc")
    apply_start_values(s, model_description, {"oilTemperature": (75.0, "degC")})
    assert s.getReal([vrs["oilTemperature"]])[0] == pytest.approx(348.15, abs=1e-9)
    s.freeInstance()
