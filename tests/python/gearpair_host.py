"""Small helpers to drive gearpair.fmu through fmpy's FMU2Slave."""

import math
import os
import pathlib
import subprocess

from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackFunctions,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackLoggerTYPE,
)
from fmpy import calloc, free

#: DefaultExperiment stepSize of modelDescription.xml [s].
STEP = 1e-4

ROOT = pathlib.Path(__file__).resolve().parents[2]


def gearpair_bin() -> pathlib.Path:
    """The `gearpair` command-line binary (release build, following
    CARGO_TARGET_DIR), built if it is not there."""
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    path = target / "release" / "gearpair"
    if not path.is_file():
        subprocess.run(["cargo", "build", "--release", "--bin", "gearpair"], cwd=ROOT, check=True)
    return path


class Recorder:
    """A logger callback that keeps every message (fmpy formats the
    variadic arguments natively, through its logger proxy)."""

    def __init__(self):
        self.messages = []
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        from fmpy.logging import addLoggerProxy
        from ctypes import byref

        addLoggerProxy(byref(self.callbacks))

    def _log(self, env, instance, status, category, message):
        self.messages.append((status, category.decode(), message.decode()))


def slave(model_description, unzipdir, name="gearpair", guid=None, recorder=None,
          logging_on=False):
    """An instantiated FMU2Slave (state Instantiated); logging_on is loggingOn
    of fmi2Instantiate (the information categories are sent only with it)."""
    s = FMU2Slave(
        guid=guid or model_description.guid,
        unzipDirectory=unzipdir,
        modelIdentifier=model_description.coSimulation.modelIdentifier,
        instanceName=name,
    )
    s.instantiate(callbacks=recorder.callbacks if recorder else None, loggingOn=logging_on)
    return s


def initialize(s, start_values=None, vrs=None, damping_model=None, integers=None):
    """SetupExperiment(0) + start values + Enter/ExitInitializationMode."""
    s.setupExperiment(startTime=0.0)
    if damping_model is not None:
        s.setInteger([vrs["dampingModel"]], [damping_model])
    for name, value in (integers or {}).items():
        s.setInteger([vrs[name]], [value])
    for name, value in (start_values or {}).items():
        s.setReal([vrs[name]], [value])
    s.enterInitializationMode()
    s.exitInitializationMode()


def run(s, vrs, names, steps, t0=0.0, h=STEP):
    """Steps `steps` times from t0 and returns the rows of `names` after each."""
    rows = []
    refs = [vrs[n] for n in names]
    for n in range(steps):
        s.doStep(currentCommunicationPoint=t0 + n * h, communicationStepSize=h)
        rows.append(s.getReal(refs))
    return rows


def all_finite(rows):
    return all(math.isfinite(x) for row in rows for x in row)
