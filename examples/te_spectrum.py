"""The loaded transmission error of the example pair and its spectrum in mesh
orders, for unmodified teeth and with a tip relief (fmpy).

loadedTransmissionError is dte - b along the line of action, + where the
gear lags the pinion: zero where the drive flanks of rigid, unmodified
teeth touch (docs/parameters.md; the dynamics module docs, "Transmission
error"). The spectrum is an order analysis: the samples are resampled onto
a uniform grid of mesh cycles, m = z1 phi1 / (2 pi), so the orders stay
exact while the speed moves, and transformed over a whole number of mesh
cycles; order k is the k-th mesh harmonic (k z1 per pinion revolution).

Runs (2000 rpm, 300 N m, 50 degC, the speed-held drive; by default the
constant damping ratio 0.05, dampingModel 0, so that both profiles have the
same damping: --damping-model 2 selects the EHL film, whose damping itself
changes with the profile): 0.02 s to settle, then CYCLES mesh cycles; the
communication step is 1/64 of the mesh period.
  - unmodified teeth;
  - a linear tip relief of RELIEF on both gears, starting at the highest
    point of single-tooth contact (HPSTC) of each tooth's own flank, the
    classical relief for this load (its single-pair zone then carries the
    load without a jump).

Writes FIGURE (default docs/te_spectrum.png: the loaded TE over four mesh
cycles and its amplitude spectrum, one-sided, in um) and prints the
amplitudes of orders 1 to 5.

usage: python examples/te_spectrum.py [--fmu PATH] [--figure PATH]
           [--cycles N] [--relief UM] [--json PATH]
"""

import argparse
import json
import math
import os
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
SETTLE = 0.02
POINTS_PER_CYCLE = 64


def hpstc_roll_angles(start):
    """Roll angles [rad] of the HPSTC on the pinion's and the gear's flank
    (docs/model.md sec. 4: positions along the line of action from the
    pinion's tangency point T1; the standard centre distance of the example,
    so the operating pressure angle is the generating one)."""
    z1, z2 = int(start["z1"]), int(start["z2"])
    m, alpha = float(start["module"]), float(start["pressureAngle"])
    # 0 = derived from the pair (ISO 21771, no profile shift here): the
    # standard centre distance and tips m (z + 2).
    ra1 = float(start["outsideDiameter1"]) / 2 or m * (z1 + 2) / 2
    ra2 = float(start["outsideDiameter2"]) / 2 or m * (z2 + 2) / 2
    rb1, rb2 = m * z1 / 2 * math.cos(alpha), m * z2 / 2 * math.cos(alpha)
    a = float(start["centerDistance"]) or m * (z1 + z2) / 2
    alpha_w = math.acos((rb1 + rb2) / a)
    t1t2 = a * math.sin(alpha_w)
    pb = math.pi * m * math.cos(alpha)
    s_sap = t1t2 - math.sqrt(ra2 ** 2 - rb2 ** 2)   # the gear's tip on the pinion's root
    s_tip = math.sqrt(ra1 ** 2 - rb1 ** 2)          # the pinion's tip
    s_hpstc, s_lpstc = s_sap + pb, s_tip - pb
    # The pinion's tip relief starts at the HPSTC; the gear's at the LPSTC
    # (its own highest point of single contact), measured on the gear.
    return s_hpstc / rb1, (t1t2 - s_lpstc) / rb2


def run(fmu, start, cycles, relief, damping_model):
    from fmpy import simulate_fmu

    z1, omega = float(start["z1"]), float(start["nominalSpeed"])
    period = 2 * math.pi / (z1 * omega)
    start_values = {"dampingModel": damping_model}
    if relief > 0:
        roll1, roll2 = hpstc_roll_angles(start)
        start_values.update({"tipRelief1": relief, "tipRelief2": relief,
                             "tipReliefStart1": roll1, "tipReliefStart2": roll2})
    stop = SETTLE + (cycles + 2) * period
    r = simulate_fmu(fmu, start_values=start_values, stop_time=stop,
                     output_interval=period / POINTS_PER_CYCLE,
                     output=["loadedTransmissionError", "phi1", "contactState"])
    keep = r["time"] >= SETTLE
    mesh_cycles = z1 * r["phi1"][keep] / (2 * math.pi)
    te = r["loadedTransmissionError"][keep]
    grid = mesh_cycles[0] + np.arange(cycles * POINTS_PER_CYCLE) / POINTS_PER_CYCLE
    te_grid = np.interp(grid, mesh_cycles, te)
    spectrum = np.fft.rfft(te_grid - te_grid.mean())
    amplitude = 2 * np.abs(spectrum) / len(te_grid)
    orders = np.arange(len(amplitude)) / cycles
    return {"grid": grid - grid[0], "te": te_grid, "orders": orders, "amplitude": amplitude,
            "mean": float(te_grid.mean()), "contact": sorted({int(c) for c in r["contactState"][keep]})}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    p.add_argument("--fmu", default=os.environ.get("GEARPAIR_FMU", str(target / "fmu" / "gearpair.fmu")))
    p.add_argument("--figure", default=str(ROOT / "docs" / "te_spectrum.png"))
    p.add_argument("--cycles", type=int, default=64, help="mesh cycles analysed, default 64")
    p.add_argument("--relief", type=float, default=10.0, help="tip relief [um], default 10")
    p.add_argument("--json", default=None, help="write the order amplitudes here")
    p.add_argument("--damping-model", type=int, default=0, help="dampingModel, default 0 (zeta 0.05)")
    args = p.parse_args(argv)

    from fmpy import read_model_description

    md = read_model_description(args.fmu)
    start = {v.name: v.start for v in md.modelVariables}
    cases = [("unmodified", run(args.fmu, start, args.cycles, 0.0, args.damping_model)),
             (f"tip relief {args.relief:g} um from the HPSTC",
              run(args.fmu, start, args.cycles, args.relief * 1e-6, args.damping_model))]
    table = {}
    for name, c in cases:
        at = {k: float(c["amplitude"][k * args.cycles] * 1e6) for k in range(1, 6)}
        table[name] = {"mean_um": c["mean"] * 1e6, "orders_um": at, "contact_states": c["contact"]}
        print(f"{name}: mean loaded TE {c['mean'] * 1e6:.3f} um; orders 1-5 [um]: "
              + ", ".join(f"{at[k]:.4f}" for k in at))
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(table, indent=2) + "\n")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax0, ax1) = plt.subplots(2, 1, figsize=(8, 7))
    for (name, c), color in zip(cases, ["C0", "C3"]):
        shown = c["grid"] < 4
        ax0.plot(c["grid"][shown], c["te"][shown] * 1e6, color=color, label=name)
        sel = c["orders"] <= 10
        ax1.vlines(c["orders"][sel], 0, c["amplitude"][sel] * 1e6, color=color, lw=1.5, alpha=0.8)
        ax1.plot([], [], color=color, label=name)
    ax0.set_xlabel("mesh cycles")
    ax0.set_ylabel("loadedTransmissionError [um]")
    ax0.legend(fontsize=8)
    ax1.set_xlabel("mesh order")
    ax1.set_ylabel("amplitude [um] (one-sided)")
    ax1.set_yscale("log")
    ax1.set_ylim(1e-4, None)
    ax1.legend(fontsize=8)
    for ax in (ax0, ax1):
        ax.grid(True, alpha=0.3)
    fig.suptitle(f"loaded transmission error, {float(start['nominalSpeed']) * 30 / math.pi:.0f} rpm, "
                 f"{float(start['T1']):.0f} N m ({args.cycles} mesh cycles, order analysis)", fontsize=10)
    fig.tight_layout()
    pathlib.Path(args.figure).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.figure, dpi=110)
    print(f"wrote {args.figure}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
