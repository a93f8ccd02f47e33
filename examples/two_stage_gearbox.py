"""A two-stage spur gearbox in libcosim: two gearpair instances coupled
through an intermediate shaft (docs/drivetrain.md, "Two-stage gearbox").

The system is described in examples/two_stage_gearbox/OspSystemStructure.xml
(libcosim's system-structure file): stage 1 (25/50, speed-held drive at
2000 rpm on its pinion, loadMode 1: its gear drives a 30 mm x 200 mm steel
shaft), stage 2 (30/60, driven by the shaft torque, load T2 = 1200 N.m on
its gear). libcosim steps both instances with its fixed-step algorithm; this
script only starts the execution, observes it and evaluates the steady
state over a window that holds whole mesh cycles of both stages.

Writes
  OUT/two_stage.json   speed_ratio (stage 2 gear over stage 1 pinion,
                       cycle mean), expected_ratio (z1 z3 / (z2 z4)),
                       power_in (drive), power_out (load), mesh_losses
                       (both meshes), balance_error, the shaft's powers
                       [W, -], all cycle means over the window
  OUT/two_stage.csv    the observed variables at every step
  FIGURE               both stages' dte and meshForce (default
                       docs/two_stage_gearbox.png)

usage: python examples/two_stage_gearbox.py --out OUT [--fmu PATH]
           [--stop-time S] [--window S] [--damping-model N] [--figure PATH]
"""

import argparse
import json
import os
import pathlib
import shutil
import sys
import xml.etree.ElementTree as ET

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
SYSTEM = ROOT / "examples" / "two_stage_gearbox" / "OspSystemStructure.xml"
NS = {"osp": "http://opensimulationplatform.com/MSMI/OSPSystemStructure"}

STAGE1 = ["omega1", "omega2", "phi1", "phi2", "driveTorque", "loadTorque", "meshPowerLoss",
          "dte", "meshForce", "driveWork", "loadWork", "meshLossEnergy", "peakMeshForce"]
STAGE2 = ["omega1", "omega2", "phi1", "phi2", "T1", "T2", "meshPowerLoss", "dte", "meshForce",
          "driveWork", "loadWork", "meshLossEnergy", "peakMeshForce"]


def system_values(path):
    """Tooth numbers, step size and the shaft damping from the system file."""
    root = ET.parse(path).getroot()
    step = float(root.find("osp:BaseStepSize", NS).text)
    teeth = {}
    for sim in root.find("osp:Simulators", NS):
        name = sim.get("name")
        for iv in sim.find("osp:InitialValues", NS):
            if iv.get("variable") in ("z1", "z2"):
                teeth[(name, iv.get("variable"))] = int(iv[0].get("value"))
    return step, teeth


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    p.add_argument("--out", required=True, help="output directory")
    p.add_argument("--fmu", default=str(target / "fmu" / "gearpair.fmu"))
    p.add_argument("--stop-time", type=float, default=0.3, help="[s], default 0.3")
    p.add_argument("--window", type=float, default=0.12,
                   help="steady-state window at the end [s], default 0.12 (20 x 6 ms: 100 mesh "
                        "cycles of stage 1, 60 of stage 2)")
    p.add_argument("--damping-model", type=int, default=None,
                   help="dampingModel of both stages (default: the system file's, 0)")
    p.add_argument("--figure", default=str(ROOT / "docs" / "two_stage_gearbox.png"))
    args = p.parse_args(argv)

    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    out = pathlib.Path(args.out)
    system_dir = out / "system"
    system_dir.mkdir(parents=True, exist_ok=True)
    shutil.copy(SYSTEM, system_dir / "OspSystemStructure.xml")
    shutil.copy(args.fmu, system_dir / "gearpair.fmu")
    step, teeth = system_values(SYSTEM)

    ex = CosimExecution.from_osp_config_file(str(system_dir))
    index = {ex.slave_index_from_instance_name(n): n for n in ("stage1", "stage2")}
    s1 = ex.slave_index_from_instance_name("stage1")
    s2 = ex.slave_index_from_instance_name("stage2")
    refs = {}
    for s in (s1, s2):
        refs[s] = {v.name.decode() if isinstance(v.name, bytes) else v.name: v.reference
                   for v in ex.slave_variables(s)}
    if args.damping_model is not None:
        for s in (s1, s2):
            ex.integer_initial_value(s, refs[s]["dampingModel"], args.damping_model)
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    vr1 = [refs[s1][n] for n in STAGE1]
    vr2 = [refs[s2][n] for n in STAGE2]
    n_steps = int(round(args.stop_time / step))
    rows = []
    for k in range(n_steps):
        if not ex.step(step_count=1):
            sys.exit(f"libcosim stopped at step {k}")
        a = observer.last_real_values(slave_index=s1, variable_references=vr1)
        b = observer.last_real_values(slave_index=s2, variable_references=vr2)
        rows.append([(k + 1) * step] + list(a) + list(b))
    overloads = sum(
        observer.last_integer_values(slave_index=s, variable_references=[refs[s]["overloadCount"]])[0]
        for s in (s1, s2))
    data = np.array(rows)
    cols = ["time"] + [f"stage1.{n}" for n in STAGE1] + [f"stage2.{n}" for n in STAGE2]
    col = {c: data[:, i] for i, c in enumerate(cols)}
    np.savetxt(out / "two_stage.csv", data, delimiter=",", header=",".join(cols), comments="")

    # Steady-state window: the last `window` seconds, a whole number of steps.
    n_win = int(round(args.window / step))
    a, b = len(data) - n_win - 1, len(data) - 1
    span = col["time"][b] - col["time"][a]
    sl = slice(a + 1, b + 1)
    # Cycle-mean speeds from the absolute angles at the window's ends.
    w_in = (col["stage1.phi1"][b] - col["stage1.phi1"][a]) / span
    w_out = (col["stage2.phi2"][b] - col["stage2.phi2"][a]) / span
    expected = teeth[("stage1", "z1")] * teeth[("stage2", "z1")] / (
        teeth[("stage1", "z2")] * teeth[("stage2", "z2")])
    # Cycle-mean powers, exactly: the change of the integrated works over
    # the window (the FMU integrates them with its internal steps; a mean of
    # samples would miss the contact events between them).
    def mean_power(name):
        return float((col[name][b] - col[name][a]) / span)

    power_in = mean_power("stage1.driveWork")
    power_out = mean_power("stage2.loadWork")
    mesh_losses = mean_power("stage1.meshLossEnergy") + mean_power("stage2.meshLossEnergy")
    # The shaft between the stages: the power stage 1's gear gives it and
    # the power stage 2's pinion takes from it; their difference is the
    # shaft damper's loss plus the co-simulation's coupling error.
    shaft_in = mean_power("stage1.loadWork")
    shaft_out = mean_power("stage2.driveWork")
    result = {
        "speed_ratio": w_out / w_in,
        "expected_ratio": expected,
        "power_in": power_in,
        "power_out": power_out,
        "mesh_losses": mesh_losses,
        "balance_error": (power_in - power_out - mesh_losses) / power_in,
        "mesh_losses_stage1": mean_power("stage1.meshLossEnergy"),
        "mesh_losses_stage2": mean_power("stage2.meshLossEnergy"),
        "shaft_power_in": shaft_in,
        "shaft_power_out": shaft_out,
        "peak_mesh_force_stage1": float(col["stage1.peakMeshForce"][-1]),
        "peak_mesh_force_stage2": float(col["stage2.peakMeshForce"][-1]),
        "overload_count": int(overloads),
        "input_speed_rpm": w_in * 30.0 / np.pi,
        "output_speed_rpm": w_out * 30.0 / np.pi,
        "window_s": span,
        "step_s": step,
        "stop_time_s": float(col["time"][-1]),
    }
    (out / "two_stage.json").write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result, indent=2))

    if args.figure:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        show = slice(len(data) - int(round(0.012 / step)), len(data))
        t_ms = col["time"][show] * 1e3
        fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
        for stage, style in (("stage1", "-"), ("stage2", "--")):
            label = {"stage1": "stage 1 (25/50)", "stage2": "stage 2 (30/60)"}[stage]
            ax[0].plot(t_ms, col[f"{stage}.dte"][show] * 1e6, style, label=label)
            ax[1].plot(t_ms, col[f"{stage}.meshForce"][show] * 1e-3, style, label=label)
        ax[0].set_ylabel("dte [um]")
        ax[1].set_ylabel("mesh force [kN]")
        ax[1].set_xlabel("time [ms]")
        ax[0].legend(loc="upper right")
        ax[0].set_title(
            f"Two-stage gearbox in libcosim: speed ratio {result['speed_ratio']:.6f} "
            f"(expected {expected:.6f}),\npower balance error {result['balance_error']:.2e}",
            fontsize=10)
        for a_ in ax:
            a_.grid(True, alpha=0.3)
        fig.tight_layout()
        pathlib.Path(args.figure).parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(args.figure, dpi=110)
    return result


if __name__ == "__main__":
    main()
