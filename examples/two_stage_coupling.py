"""The two-stage gearbox coupled explicitly in fmpy, at several
communication steps: where the coupling is stable, where it runs away, and
what the FMU says when it does (docs/drivetrain.md, "Communication step").

The two stages are those of examples/two_stage_gearbox/OspSystemStructure.xml
(the same initial values, read from that file), stepped by a plain Jacobi
loop as a user writes it with fmpy's FMU2Slave: at each communication point
both FMUs get the other's outputs of that point (stage 2's phi1 and omega1
into stage 1's flangeAngle and flangeSpeed, stage 1's loadTorque into stage
2's T1), then both step by h.

For each step h it reports
  status      "stable" (the shaft torque's oscillation about its mean did not
              grow from the first to the last quarter of the run), "grows",
              or "discard" (an fmi2DoStep returned fmi2Discard: the FMU saw an
              unphysical state), with the time and the FMU's log line;
  growth      the ratio of the torque oscillation's amplitude (last quarter /
              first quarter);
  max_step_s  the longest single fmi2DoStep call (wall time);
and the FMU's calculated parameter stableCommunicationStep.

--derivatives exact|secant adds first-order input derivatives
(fmi2SetRealInputDerivatives): the other FMU's output derivatives
(fmi2GetRealOutputDerivatives) or the change of its outputs over the last
step divided by the step.

usage: python examples/two_stage_coupling.py [--fmu PATH] [--steps H ...]
           [--stop-time S] [--derivatives] [--json PATH]
"""

import argparse
import json
import math
import os
import pathlib
import shutil
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
SYSTEM = ROOT / "examples" / "two_stage_gearbox" / "OspSystemStructure.xml"
NS = {"osp": "http://opensimulationplatform.com/MSMI/OSPSystemStructure"}
DEFAULT_STEPS = [2e-5, 5e-5, 1e-4, 1.5e-4, 2e-4, 5e-4, 1e-3]


def initial_values(path=SYSTEM):
    """{stage name: {variable: (type, value)}} of the system file."""
    root = ET.parse(path).getroot()
    out = {}
    for sim in root.find("osp:Simulators", NS):
        values = {}
        for iv in sim.find("osp:InitialValues", NS):
            typed = iv[0]
            kind = typed.tag.split("}")[-1]
            values[iv.get("variable")] = (kind, typed.get("value"))
        out[sim.get("name")] = values
    return out


class Stage:
    """One FMU2Slave with its log lines collected (logging on)."""

    def __init__(self, md, unzipdir, name, values):
        from ctypes import byref

        from fmpy import calloc, free
        from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
        from fmpy.logging import addLoggerProxy

        self.messages = []
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(
            lambda env, inst, status, cat, msg: self.messages.append(msg.decode(errors="replace")))
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(self.callbacks))
        self.s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                           modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.s.instantiate(loggingOn=True, callbacks=self.callbacks)
        self.s.setupExperiment(startTime=0.0)
        for var, (kind, value) in values.items():
            if kind == "Integer":
                self.s.setInteger([self.vr[var]], [int(value)])
            else:
                self.s.setReal([self.vr[var]], [float(value)])
        self.s.enterInitializationMode()
        self.s.exitInitializationMode()

    def get(self, *names):
        return self.s.getReal([self.vr[n] for n in names])

    def set(self, **values):
        self.s.setReal([self.vr[n] for n in values], list(values.values()))


def run(md, unzipdir, h, stop, derivatives=False):
    """The Jacobi loop at step h (module docs); returns the row of the table."""
    values = initial_values()
    a = Stage(md, unzipdir, "stage1", values["stage1"])
    b = Stage(md, unzipdir, "stage2", values["stage2"])
    safe = a.get("stableCommunicationStep")[0]
    n = int(round(stop / h))
    torque, longest, status, at, message = [], 0.0, "stable", None, ""
    t = 0.0
    try:
        for k in range(n):
            phi1, omega1 = b.get("phi1", "omega1")
            (load,) = a.get("loadTorque")
            a.set(flangeAngle=phi1, flangeSpeed=omega1)
            b.set(T1=load)
            if derivatives == "exact":
                (alpha1,) = b.s.getRealOutputDerivatives([b.vr["omega1"]], [1])
                (dload,) = a.s.getRealOutputDerivatives([a.vr["loadTorque"]], [1])
            elif derivatives == "secant" and k > 0:
                alpha1, dload = (omega1 - last[0]) / h, (load - last[1]) / h
            else:
                alpha1, dload = 0.0, 0.0
            if derivatives:
                a.s.setRealInputDerivatives([a.vr["flangeSpeed"]], [1], [alpha1])
                b.s.setRealInputDerivatives([b.vr["T1"]], [1], [dload])
            last = (omega1, load)
            torque.append(load)
            for stage in (a, b):
                w0 = time.perf_counter()
                try:
                    stage.s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                finally:
                    longest = max(longest, time.perf_counter() - w0)
            t = (k + 1) * h
    except Exception as e:  # fmpy raises on fmi2Discard / fmi2Error
        status, at = "discard", t
        lines = [m for stage in (a, b) for m in stage.messages if "unphysical" in m or "Discard" in m]
        message = lines[-1] if lines else str(e)
    q = len(torque) // 4
    growth = float("nan")
    if q >= 4:
        x = np.asarray(torque)
        first, last = x[:q] - np.mean(x[:q]), x[-q:] - np.mean(x[-q:])
        growth = float(np.max(np.abs(last)) / max(np.max(np.abs(first)), 1e-300))
        if status == "stable" and growth > 1.5:
            status = "grows"
    row = {"h": h, "status": status, "discard_time_s": at, "growth": growth,
           "max_step_s": longest, "stableCommunicationStep": safe, "message": message}
    for stage in (a, b):
        try:
            stage.s.terminate()
        except Exception:
            pass
        stage.s.freeInstance()
    return row


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    p.add_argument("--fmu", default=os.environ.get("GEARPAIR_FMU", str(target / "fmu" / "gearpair.fmu")))
    p.add_argument("--steps", type=float, nargs="*", default=DEFAULT_STEPS)
    p.add_argument("--stop-time", type=float, default=0.1, help="[s], default 0.1")
    p.add_argument("--derivatives", choices=["exact", "secant"], default=None,
                   help="input derivatives: the other FMU's output derivatives (exact) or the "
                        "change of its outputs over the last step (secant)")
    p.add_argument("--json", default=None)
    args = p.parse_args(argv)

    from fmpy import extract, read_model_description

    md = read_model_description(args.fmu)
    unzipdir = tempfile.mkdtemp(prefix="gearpair-two-stage-")
    try:
        extract(args.fmu, unzipdir)
        rows = [run(md, unzipdir, h, args.stop_time, args.derivatives) for h in args.steps]
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)
    print(f"stableCommunicationStep of stage 1: {rows[0]['stableCommunicationStep']:.3e} s; "
          f"input derivatives: {args.derivatives}")
    for r in rows:
        print(f"h = {r['h']:.1e} s: {r['status']:8s} growth {r['growth']:.3g}, longest doStep "
              f"{r['max_step_s'] * 1e3:.1f} ms" + (f", discard at t = {r['discard_time_s']:.4g} s"
                                                   if r["status"] == "discard" else ""))
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(rows, indent=2) + "\n")
    return rows


if __name__ == "__main__":
    main()
    sys.exit(0)
