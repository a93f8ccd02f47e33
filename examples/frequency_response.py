"""Frequency response of the example pair (LK2011) from `gearpair sweep`.

Runs four sweeps of the binary, 500-4500 rpm up and down at 300 N m and
50 degC: constant zeta 0.05 and the EHL damping (full model, the tables of
one operating map over the sweep's speeds), and plots the dynamic factor and the RMS of the alternating DTE
against the mesh frequency, up and down, with the points at which the teeth
separate marked, f_n and ISO 6336-1's n_E1 drawn. Writes
docs/frequency_response.png (and the two JSON reports next to it with
--keep-json).

    python examples/frequency_response.py [--bin target/release/gearpair]
        [--out docs/frequency_response.png] [--steps 41] [--threads 2]
        [--keep-json]

About a minute: the EHL sweep settles the film's light damping (zeta
~ 1e-4 to 1e-3) over thousands of mesh cycles per point.
"""

import argparse
import json
import pathlib
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent


def sweep(binary, model, args):
    cmd = [
        str(binary), "sweep",
        "--from-rpm", str(args.from_rpm), "--to-rpm", str(args.to_rpm),
        "--steps", str(args.steps), "--torque", str(args.torque),
        "--oil-temp", str(args.oil_temp), "--model", model,
        "--direction", "both", "--threads", str(args.threads), "--json",
    ]
    if model == "const":
        cmd += ["--zeta", str(args.zeta)]
    print("running:", " ".join(cmd), file=sys.stderr)
    out = subprocess.run(cmd, check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def branches(report):
    """(direction, f_mesh, dynamic factor, dte rms, separated) per valid point."""
    rows = {"up": [], "down": []}
    for p in report["points"]:
        if p["dynamic_factor"] is None:
            continue
        separated = (p["separation_fraction"] or 0) > 0 or (p["backside_fraction"] or 0) > 0
        rows[p["direction"]].append(
            (p["mesh_frequency"], p["dynamic_factor"], p["dte_rms"], separated)
        )
    for d in rows:
        rows[d].sort()
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default=str(ROOT / "target/release/gearpair"))
    ap.add_argument("--out", default=str(ROOT / "docs/frequency_response.png"))
    ap.add_argument("--from-rpm", type=float, default=500.0)
    ap.add_argument("--to-rpm", type=float, default=4500.0)
    ap.add_argument("--steps", type=int, default=41)
    ap.add_argument("--torque", type=float, default=300.0)
    ap.add_argument("--oil-temp", type=float, default=50.0)
    ap.add_argument("--zeta", type=float, default=0.05)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--keep-json", action="store_true")
    args = ap.parse_args()
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    reports = {
        f"constant zeta {args.zeta}": sweep(args.bin, "const", args),
        "EHL film (full model)": sweep(args.bin, "full", args),
    }
    if args.keep_json:
        for name, r in zip(["const", "ehl"], reports.values()):
            (out.parent / f"frequency_response_{name}.json").write_text(json.dumps(r))
    first = next(iter(reports.values()))
    f_n = first["natural_frequency"]
    f_iso = first["iso"]["mesh_frequency"]
    fig, axes = plt.subplots(2, 1, figsize=(9, 8), sharex=True)
    colors = {list(reports)[0]: "tab:blue", list(reports)[1]: "tab:red"}
    styles = {"up": "-", "down": "--"}
    for name, report in reports.items():
        for direction, rows in branches(report).items():
            if not rows:
                continue
            f = [r[0] for r in rows]
            for ax, k in ((axes[0], 1), (axes[1], 2)):
                y = [r[k] * (1e6 if k == 2 else 1.0) for r in rows]
                ax.plot(f, y, styles[direction], color=colors[name],
                        label=f"{name}, {direction}")
                fs = [r[0] for r in rows if r[3]]
                ys = [r[k] * (1e6 if k == 2 else 1.0) for r in rows if r[3]]
                ax.plot(fs, ys, "o" if direction == "up" else "s", color=colors[name],
                        mfc="none", ms=5)
    for ax in axes:
        ax.axvline(f_n, color="k", lw=0.8)
        ax.axvline(f_n / 2, color="k", lw=0.8, ls=":")
        ax.axvline(f_iso, color="tab:green", lw=0.8)
        ax.set_yscale("log")
        ax.grid(True, which="both", alpha=0.3)
    top = axes[0].get_ylim()[1]
    axes[0].text(f_n, top, " f_n", va="top")
    axes[0].text(f_n / 2, top, " f_n/2", va="top")
    axes[0].text(f_iso, top, " ISO n_E1", va="top", color="tab:green")
    axes[0].set_ylabel("dynamic factor (max |F| / static)")
    axes[1].set_ylabel("DTE RMS of the alternating part [um]")
    axes[1].set_xlabel("mesh frequency [Hz]")
    axes[0].legend(fontsize=8, loc="upper left")
    axes[0].set_title(
        f"gearpair sweep: example pair, {args.torque:g} N m, {args.oil_temp:g} degC "
        "(open markers: teeth separate or touch back flanks)", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
