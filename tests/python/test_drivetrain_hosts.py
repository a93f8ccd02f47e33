"""Hosts: fmpy and libcosim run the same cases to the end.

1. The default experiment extended to 1 s completes with at most a handful
   of log lines (a release once sent 225 warning lines in fmpy, 1,655 in the
   Compliance Checker, and fmusim stopped at t = 0.0615 s).
2. An overload is information, not an error: T1 = 4000 N m on the LK2011
   pair (T2 follows T1 z2/z1) gives a static mesh force T1/r_b1 =
   4000 / (0.075 cos 20 deg) = 56.76 kN, beyond the tooth-strength limit,
   from the first step. Every step still returns fmi2OK, overloadCount >= 1,
   peakMeshForce above the limit, and at most two logOverload lines (the
   first overload and the fmi2Terminate summary). A static overload rather
   than a dynamic one: with dissipative film forces on every flank the
   LK2011 baseline no longer rattles into overload (docs/hosts.md), and a
   case just below or above the limit would test the dynamics, not the
   host behaviour.

The tooth-strength limit of the LK2011 pair, 44283.7 N (F_lim = pi R b
p_lim^2 / E*, cosim module docs, with p_lim = 2.5 GPa), is the oracle for
peakMeshForce.
"""

import json
import pathlib
import subprocess
import sys

import pytest

from gearpair_host import STEP, Recorder, initialize, slave

HERE = pathlib.Path(__file__).resolve().parent
#: F_lim of the LK2011 pair [N] (module docs of cosim; value logged by the FMU).
FORCE_LIMIT = 44283.7
#: "a handful" of log lines for a 1 s run.
HANDFUL = 5


#: T1 of the overload case [N m]: its static mesh force T1/r_b1 = 56.76 kN
#: exceeds FORCE_LIMIT (module docs).
OVERLOAD_T1 = 4000.0
#: r_b1 of the LK2011 pair [m]: 75 mm cos 20 deg.
BASE_RADIUS1 = 0.075 * 0.9396926207859084


def fmpy_run(model_description, unzipdir, vrs, damping, stop=1.0, start_values=None,
             logging_on=False):
    rec = Recorder()
    s = slave(model_description, unzipdir, f"drivetrain-{damping}", recorder=rec,
              logging_on=logging_on)
    initialize(s, vrs=vrs, damping_model=damping, start_values=start_values)
    statuses = set()
    n = int(round(stop / STEP))
    for k in range(n):
        statuses.add(s.doStep(currentCommunicationPoint=k * STEP, communicationStepSize=STEP))
    ov, count = s.getInteger([vrs["overload"], vrs["overloadCount"]])
    peak, omega = s.getReal([vrs["peakMeshForce"], vrs["omega1"]])
    s.terminate()
    s.freeInstance()
    return rec.messages, statuses, {"overload": ov, "overloadCount": count,
                                    "peakMeshForce": peak, "omega1": omega}


def libcosim_run(fmu_path, damping, stop=1.0, start_values=None):
    extra = [f"{k}={v!r}" for k, v in (start_values or {}).items()]
    r = subprocess.run([sys.executable, str(HERE / "drivetrain_libcosim_child.py"), fmu_path,
                        str(stop), str(damping)] + extra, capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    text = r.stdout + r.stderr
    fmu_lines = [l for l in text.splitlines() if "[FMI status=" in l]
    result = json.loads(next(l for l in r.stdout.splitlines() if l.startswith("RESULT "))[7:])
    return fmu_lines, result


def test_fmpy_default_experiment_1s_is_quiet(model_description, unzipdir, vrs):
    messages, statuses, out = fmpy_run(model_description, unzipdir, vrs, damping=None)
    # fmpy's doStep raises on a status above fmi2Warning; none above OK here.
    assert statuses == {0} or statuses == {None}, statuses
    assert len(messages) <= HANDFUL, messages
    assert out["overloadCount"] == 0 and out["overload"] == 0, out
    assert out["peakMeshForce"] < FORCE_LIMIT


def test_libcosim_default_experiment_1s_is_quiet(fmu_path):
    lines, out = libcosim_run(fmu_path, damping=0)
    assert out["time"] == pytest.approx(1.0)
    assert len(lines) <= HANDFUL, lines
    assert out["overloadCount"] == 0, out


def test_overload_case_is_a_static_overload():
    assert OVERLOAD_T1 / BASE_RADIUS1 > FORCE_LIMIT


def test_fmpy_overload_is_information(model_description, unzipdir, vrs):
    # loggingOn: the overload lines are information (status fmi2OK), sent only
    # when the host turns logging on (FMI 2.0.4 sec. 2.1.5).
    messages, statuses, out = fmpy_run(model_description, unzipdir, vrs, damping=0,
                                       start_values={"T1": OVERLOAD_T1}, logging_on=True)
    assert statuses == {0} or statuses == {None}, statuses  # every doStep fmi2OK
    overload_lines = [m for m in messages if m[1] == "logOverload"]
    assert all(m[0] == 0 for m in overload_lines), overload_lines  # status fmi2OK
    assert len(overload_lines) == 2, overload_lines
    assert "fmi2Terminate" in overload_lines[1][2]
    assert len(messages) <= HANDFUL, messages
    assert out["overloadCount"] >= 1 and out["peakMeshForce"] > FORCE_LIMIT, out


def test_libcosim_overload_is_information(fmu_path):
    lines, out = libcosim_run(fmu_path, damping=0, start_values={"T1": OVERLOAD_T1})
    assert out["time"] == pytest.approx(1.0)
    overload_lines = [l for l in lines if "category=logOverload" in l]
    assert all("status=ok" in l for l in overload_lines), overload_lines
    assert len(overload_lines) == 2, overload_lines
    # libcosim at TRACE turns logging on, so the life-cycle lines (logEvents:
    # instantiate, initialize, reset, a fixed few) are sent too; the lines
    # of the run itself stay a handful.
    run_lines = [l for l in lines if "category=logEvents" not in l]
    assert len(run_lines) <= HANDFUL, lines
    assert out["overloadCount"] >= 1 and out["peakMeshForce"] > FORCE_LIMIT, out
