"""Child process of test_drivetrain_hosts.py: runs gearpair.fmu in libcosim
for STOP seconds (argv: fmu path, stop time, dampingModel, then NAME=VALUE start values) with libcosim's
log at TRACE, so every FMU logger message reaches stdout/stderr as a
"[FMI status=..., category=...]" line, and prints the final overload
outputs as one JSON line."""

import json
import sys

from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

fmu, stop, damping = sys.argv[1], float(sys.argv[2]), int(sys.argv[3])
# optional further arguments NAME=VALUE: start values of Real parameters or
# inputs (the overload case sets T1)
start_reals = dict((k, float(v)) for k, v in (a.split("=", 1) for a in sys.argv[4:]))
log_output_level(CosimLogLevel.TRACE)
step_ns = 100_000  # 1e-4 s, the DefaultExperiment stepSize
ex = CosimExecution.from_step_size(step_size=step_ns)
s = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu, instance_name="gear"))
refs = {v.name.decode() if isinstance(v.name, bytes) else v.name: v.reference
        for v in ex.slave_variables(s)}
ex.integer_initial_value(s, refs["dampingModel"], damping)
for name, value in start_reals.items():
    ex.real_initial_value(s, refs[name], value)
obs = CosimObserver.create_last_value()
ex.add_observer(obs)
assert ex.simulate_until(target_time=int(round(stop * 1e9)))
ints = obs.last_integer_values(slave_index=s, variable_references=[refs["overload"], refs["overloadCount"]])
reals = obs.last_real_values(slave_index=s, variable_references=[refs["peakMeshForce"], refs["omega1"]])
print("RESULT " + json.dumps({"time": ex.status().current_time * 1e-9, "overload": ints[0],
                              "overloadCount": ints[1], "peakMeshForce": reals[0], "omega1": reals[1]}))
