"""The baseline case in fmpy with dampingModel 0, 1 and 2 side by side.

Baseline (docs/model.md sec. 7): T1 = 300 N m, 2000 rpm, ATF at 50 degC.
dampingModel 0 is the classical constant damping ratio (zetaConstant, 0.05 by
default), 1 the EHL damping with pitch-point radii (LK2011 eq. 11c), 2 the EHL
damping with the actual radii of each pair (eq. 10c); for 1 and 2 the film
alone (zetaAdditional 0, not the default experiment's 0.02). Writes
docs/compare_damping_models.png (dte and meshForce over the last mesh cycles)
and prints the DTE and mesh-force statistics of each run.

usage: python examples/compare_damping_models.py [--fmu PATH] [--out PNG]
           [--stop-time S] [--output-interval S] [--cycles N]
"""

import argparse
import math
import os
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]

MODELS = [(0, "0: constant zeta"), (1, "1: EHL, pitch radii (11c)"), (2, "2: EHL, actual radii (10c)")]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    p.add_argument("--fmu", default=str(target / "fmu" / "gearpair.fmu"))
    p.add_argument("--out", default=str(ROOT / "docs" / "compare_damping_models.png"))
    p.add_argument("--stop-time", type=float, default=0.05, help="[s], default 0.05 (about 83 mesh cycles)")
    p.add_argument("--output-interval", type=float, default=1e-5, help="communication step [s]")
    p.add_argument("--cycles", type=int, default=5, help="mesh cycles shown")
    args = p.parse_args(argv)

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from fmpy import read_model_description, simulate_fmu

    md = read_model_description(args.fmu)
    start = {v.name: v.start for v in md.modelVariables}
    z1, omega = float(start["z1"]), float(start["nominalSpeed"])
    # Mesh period T_m = 2 pi / (z1 omega1).
    mesh_period = 2.0 * math.pi / (z1 * omega)

    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    for code, label in MODELS:
        res = simulate_fmu(args.fmu, stop_time=args.stop_time, output_interval=args.output_interval,
                           start_values={"dampingModel": code, "zetaAdditional": 0.0}, output=["dte", "meshForce", "contactState"])
        t = res["time"]
        shown = t >= t[-1] - args.cycles * mesh_period
        x = (t[shown] - t[shown][0]) / mesh_period
        axes[0].plot(x, res["dte"][shown] * 1e6, label=label)
        axes[1].plot(x, res["meshForce"][shown] * 1e-3, label=label)
        separated = np.mean(res["contactState"][shown] == 0)
        print(f"dampingModel {code}: dte {np.min(res['dte'][shown]) * 1e6:.1f}..{np.max(res['dte'][shown]) * 1e6:.1f} um, "
              f"meshForce {np.min(res['meshForce'][shown]):.0f}..{np.max(res['meshForce'][shown]):.0f} N, "
              f"separated {100 * separated:.0f}% of the shown time")
    axes[0].set_ylabel("dte [um]")
    axes[1].set_ylabel("meshForce [kN]")
    axes[1].set_xlabel("mesh cycles (last of a 0.05 s run)")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("gearpair baseline (300 N m, 2000 rpm, 50 degC): damping models")
    fig.tight_layout()
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
