"""Child process of test_drivetrain_hosts.py: runs gearpair.fmu in libcosim
for STOP seconds (argv: fmu path, stop time, dampingModel) with libcosim's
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
# optional 4th argument: stiffnessModel (the overload case runs the simple PEM);
# optional 5th: zetaAdditional (the overload case runs the film alone, 0)
stiffness_model = int(sys.argv[4]) if len(sys.argv) > 4 else None
zeta_additional = float(sys.argv[5]) if len(sys.argv) > 5 else None
log_output_level(CosimLogLevel.TRACE)
step_ns = 100_000  # 1e-4 s, the DefaultExperiment stepSize
ex = CosimExecution.from_step_size(step_size=step_ns)
s = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu, instance_name="gear"))
refs = {v.name.decode() if isinstance(v.name, bytes) else v.name: v.reference
        for v in ex.slave_variables(s)}
ex.integer_initial_value(s, refs["dampingModel"], damping)
if stiffness_model is not None:
    ex.integer_initial_value(s, refs["stiffnessModel"], stiffness_model)
if zeta_additional is not None:
    ex.real_initial_value(s, refs["zetaAdditional"], zeta_additional)
obs = CosimObserver.create_last_value()
ex.add_observer(obs)
assert ex.simulate_until(target_time=int(round(stop * 1e9)))
ints = obs.last_integer_values(slave_index=s, variable_references=[refs["overload"], refs["overloadCount"]])
reals = obs.last_real_values(slave_index=s, variable_references=[refs["peakMeshForce"], refs["omega1"]])
print("RESULT " + json.dumps({"time": ex.status().current_time * 1e-9, "overload": ints[0],
                              "overloadCount": ints[1], "peakMeshForce": reals[0], "omega1": reals[1]}))
