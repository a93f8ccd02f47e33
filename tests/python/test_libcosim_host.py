"""gearpair.fmu in libcosim (libcosimpy 0.0.6, which bundles the engine),
and the same steps in fmpy give the same outputs .

libcosim works in integer nanoseconds: a step of 100000 ns is h = 1e-4 s
up to the conversion to double, so the comparison allows 1e-9 relative
(the round-off of h, ~1e-16, amplified by at most a few hundred steps of a
stable linear-ish system stays far below that).
"""

import numpy as np
import pytest

from gearpair_host import STEP, initialize, run, slave

NAMES = ["omega1", "omega2", "dte", "meshForce", "theta1"]
STEPS = 100


def test_libcosim_runs_the_fmu_and_matches_fmpy(fmu_path, model_description, unzipdir, vrs):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    step_ns = round(STEP * 1e9)
    ex = CosimExecution.from_step_size(step_size=step_ns)
    index = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu_path, instance_name="gear1"))
    assert index >= 0
    ex.integer_initial_value(index, vrs["dampingModel"], 0)
    ex.real_initial_value(index, vrs["T1"], 250.0)
    ex.real_initial_value(index, vrs["T2"], 250.0)
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    refs = [vrs[n] for n in NAMES]
    cosim_rows = []
    for _ in range(STEPS):
        assert ex.step(step_count=1)
        cosim_rows.append(observer.last_real_values(slave_index=index, variable_references=refs))
    assert ex.status().current_time == STEPS * step_ns

    s = slave(model_description, unzipdir, "fmpy")
    initialize(s, {"T1": 250.0, "T2": 250.0}, vrs=vrs, damping_model=0)
    fmpy_rows = run(s, vrs, NAMES, STEPS)
    s.freeInstance()

    a, b = np.array(cosim_rows), np.array(fmpy_rows)
    assert np.all(np.isfinite(a))
    scale = np.maximum(np.abs(b).max(axis=0), 1e-300)
    assert np.max(np.abs(a - b) / scale) <= 1e-9, (a[-1], b[-1])
