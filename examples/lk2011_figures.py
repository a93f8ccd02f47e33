#!/usr/bin/env python3
"""Draw the LK2011 damping study from gearpair's own results.

Every curve comes from the `gearpair study` / `gearpair profiles` commands
(docs/fmu.md); no published curve is copied in. Writes PNG files and a markdown
table of the zeta statistics into the output folder (default out/study).

    python examples/lk2011_figures.py [--bin target/release/gearpair] [--out out/study] [--set NAME=VALUE]...

(`--set eyringStressLaw=1` draws them with the pressure-dependent Eyring
stress of Li and Kahraman 2010: docs/efficiency.md sec. 4.)

Figures (LK2011 sec. 3):
  damping_vs_speed.png   sum D_n vs pinion roll angle, 300 N m, 50 degC, 500..2000 rpm
  zeta_vs_speed.png      zeta(t) for the same cases
  zeta_vs_temperature.png zeta at 2000 rpm, 300 N m, 25/50/75 degC
  zeta_vs_torque.png     zeta at 2000 rpm, 50 degC, 100/200/300 N m
  contact_points.png     Hertz pressure and |SRR| along the path, then p(x),
                         h(x), eta*(x) at SAP, SAP-LPSTC, LPSTC, pitch, HPSTC
"""

import argparse
import json
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SPEEDS_RPM = [500, 1000, 1500, 2000]
TEMPS_C = [25, 50, 75]
TORQUES_NM = [100, 200, 300]


# --set NAME=VALUE options given to every command (the FMU's parameters).
EXTRA = []


def run_json(binary, args):
    """Runs the gearpair command line and parses its JSON stdout."""
    proc = subprocess.run([binary, *args, *EXTRA, "--json"], capture_output=True, text=True)
    if proc.returncode != 0:
        sys.exit(f"gearpair {' '.join(args)} failed ({proc.returncode}):\n{proc.stderr}")
    return json.loads(proc.stdout)


def study(binary, speed_rpm, torque_nm, oil_temp_c, model):
    return run_json(
        binary,
        [
            "study",
            "--speed-rpm", str(speed_rpm),
            "--torque", str(torque_nm),
            "--oil-temp", str(oil_temp_c),
            "--model", model,
        ],
    )


def cycle_series(result, key, periods=2):
    """One study's cycle repeated over `periods` mesh periods, so the HPSTC
    jump (at the period boundary: the newest pair's roll angle is the SAP's
    again) shows inside the plot. Returns roll angle [deg] and values."""
    cyc = result["cycle"]
    roll = [c["roll_angle"] for c in cyc]
    step = roll[1] - roll[0]
    span = step * len(cyc)  # one base pitch of pinion roll
    xs, ys = [], []
    for k in range(periods):
        xs += [math.degrees(r + k * span) for r in roll]
        ys += [c[key] for c in cyc]
    return xs, ys


def zone_marks(ax, result, periods=2):
    """Dashed lines at the LPSTC (first single-pair sample), the pitch
    point (the peak of zeta) and the HPSTC (period boundary)."""
    cyc = result["cycle"]
    step = cyc[1]["roll_angle"] - cyc[0]["roll_angle"]
    span = step * len(cyc)
    lpstc = next(c["roll_angle"] for c in cyc if c["pairs"] == 1)
    pitch = max(cyc, key=lambda c: c["zeta"])["roll_angle"]
    for k in range(periods):
        for r, name in [(lpstc, "LPSTC"), (pitch, "pitch"), (cyc[0]["roll_angle"] + span, "HPSTC")]:
            x = math.degrees(r + k * span)
            ax.axvline(x, color="0.6", ls="--", lw=0.8)
            if k == 0:
                ax.text(x, 1.0, name, transform=ax.get_xaxis_transform(), ha="center", va="bottom", fontsize=7)


def plot_family(results, labels, key, ylabel, title, path, scale=1.0, log=True):
    fig, ax = plt.subplots(figsize=(7.5, 4.4))
    for res, lab in zip(results, labels):
        x, y = cycle_series(res, key)
        ax.plot(x, [v * scale for v in y], label=lab)
    zone_marks(ax, results[0])
    ax.set_xlabel("pinion roll angle of the newest pair [deg] (two mesh periods)")
    ax.set_ylabel(ylabel)
    if log:
        ax.set_yscale("log")
    ax.set_title(title, pad=14)
    ax.grid(True, alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_contact_points(binary, out):
    """LK2011's contact-point figure: along the path (one tooth pair, SAP to
    tip), then p(x), h(x), eta*(x) at the five positions."""
    prof = run_json(binary, ["profiles", "--speed-rpm", "2000", "--torque", "300", "--oil-temp", "50"])
    path = prof["path"]
    fig, axes = plt.subplots(2, 3, figsize=(15, 8))
    roll = [math.degrees(q["roll_angle"]) for q in path]
    ax = axes[0][0]
    ax.plot(roll, [q["hertz_pressure"] / 1e9 for q in path], "b-")
    ax2 = ax.twinx()
    ax2.plot(roll, [abs(q["slide_to_roll"]) for q in path], "r--")
    ax.set_xlabel("pinion roll angle [deg]")
    ax.set_ylabel("Hertz pressure p_H [GPa] (solid)", color="b")
    ax2.set_ylabel("|slide-to-roll ratio| (dashed)", color="r")
    ax.set_title("along the path (300 N m, 2000 rpm, 50 degC)")
    ax.grid(True, alpha=0.3)
    ax = axes[0][1]
    ax.semilogy(roll, [q["damping"] for q in path], "k-", label="D_n [N s/m]")
    ax.semilogy(roll, [q["max_effective_viscosity"] for q in path], "g-", label="max eta* [Pa s]")
    ax.set_xlabel("pinion roll angle [deg]")
    ax.set_title("one tooth pair: damping and effective viscosity")
    ax.grid(True, alpha=0.3, which="both")
    ax.legend(fontsize=8)
    ax = axes[0][2]
    ax.plot(roll, [1e6 * q["central_film"] for q in path], "m-")
    ax.set_xlabel("pinion roll angle [deg]")
    ax.set_ylabel("central film h_c [um]")
    ax.set_title("one tooth pair: central film")
    ax.grid(True, alpha=0.3)
    for snap in prof["snapshots"]:
        axes[0][1].axvline(math.degrees(snap["roll_angle"]), color="0.7", ls=":", lw=0.8)
    for key, axis, ylabel, scale in [
        ("p", axes[1][0], "p [GPa]", 1e-9),
        ("h", axes[1][1], "h [um]", 1e6),
        ("eta_star", axes[1][2], "eta* [Pa s]", 1.0),
    ]:
        for snap in prof["snapshots"]:
            xs = [v * 1e3 for v in snap["x"]]
            side = {"left": " (left limit)", "right": " (right limit)"}.get(snap["side"], "")
            if snap["label"] == "SAP":
                side = ""
            axis.plot(xs, [v * scale for v in snap[key]], label=snap["label"] + side)
        axis.set_xlabel("x [mm]")
        axis.set_ylabel(ylabel)
        axis.grid(True, alpha=0.3)
        axis.legend(fontsize=8)
    axes[1][1].set_ylim(0, 3)
    axes[1][2].set_yscale("log")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "contact_points.png"), dpi=110)
    plt.close(fig)


def table_rows(cases):
    """Markdown rows, zeta in percent (zeta is ~1e-4..1e-2 here)."""
    rows = [
        "| speed [rpm] | torque [N m] | oil [degC] | zeta mean [%] | zeta max [%] | zeta min [%] "
        "| a1 [%] | a2 [%] | a3 [%] | max eta* at pitch [Pa s] | h_c at pitch [um] |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for res in cases:
        c, z, p = res["conditions"], res["zeta"], res["pitch"]
        h = z["harmonics"]
        rows.append(
            f"| {c['speed_rpm']:.0f} | {c['torque_nm']:.0f} | {c['oil_temp_c']:.0f} | "
            f"{100 * z['mean']:.4f} | {100 * z['max']:.4f} | {100 * z['min']:.5f} | "
            f"{100 * h[0]:.4f} | {100 * h[1]:.4f} | {100 * h[2]:.4f} | "
            f"{p['max_effective_viscosity']:.1f} | {1e6 * p['central_film']:.3f} |"
        )
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default="target/release/gearpair")
    ap.add_argument("--out", default="out/study")
    ap.add_argument("--model", default="pitch", choices=["pitch", "full"])
    ap.add_argument("--figures-only", action="store_true",
                    help="table only for the cases of the figures (8 instead of 36 studies)")
    ap.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                    help="an FMU parameter for every study (repeatable), e.g. eyringStressLaw=1")
    args = ap.parse_args()
    for assignment in args.set:
        EXTRA.extend(["--set", assignment])
    os.makedirs(args.out, exist_ok=True)

    by_speed = [study(args.bin, n, 300, 50, args.model) for n in SPEEDS_RPM]
    by_temp = [study(args.bin, 2000, 300, t, args.model) for t in TEMPS_C]
    by_torque = [study(args.bin, 2000, q, 50, args.model) for q in TORQUES_NM]

    plot_family(by_speed, [f"{n} rpm" for n in SPEEDS_RPM], "damping", "sum D_n [N s/m]",
                "mesh damping, 300 N m, 50 degC", os.path.join(args.out, "damping_vs_speed.png"))
    plot_family(by_speed, [f"{n} rpm" for n in SPEEDS_RPM], "zeta", "zeta [%]",
                "damping ratio (eq. 14), 300 N m, 50 degC", os.path.join(args.out, "zeta_vs_speed.png"), 100.0)
    plot_family(by_temp, [f"{t} degC" for t in TEMPS_C], "zeta", "zeta [%]",
                "damping ratio (eq. 14), 2000 rpm, 300 N m", os.path.join(args.out, "zeta_vs_temperature.png"), 100.0)
    plot_family(by_torque, [f"{q} N m" for q in TORQUES_NM], "zeta", "zeta [%]",
                "damping ratio (eq. 14), 2000 rpm, 50 degC", os.path.join(args.out, "zeta_vs_torque.png"), 100.0)
    plot_contact_points(args.bin, args.out)

    # Every case of the figures (the baseline once), then the rest of the
    # speed x torque x temperature grid unless --figures-only.
    known = {}
    for res in by_speed + by_temp + by_torque:
        c = res["conditions"]
        known[(c["speed_rpm"], c["torque_nm"], c["oil_temp_c"])] = res
    grid = [(float(n), float(q), float(t)) for t in TEMPS_C for q in TORQUES_NM for n in SPEEDS_RPM]
    cases = []
    for key in grid:
        if key not in known and args.figures_only:
            continue
        if key not in known:
            known[key] = study(args.bin, *key, args.model)
        cases.append(known[key])
    with open(os.path.join(args.out, "zeta_table.md"), "w") as f:
        f.write(f"dampingModel {args.model}\n\n" + "\n".join(table_rows(cases)) + "\n")
    print(f"wrote figures and zeta_table.md to {args.out}")


if __name__ == "__main__":
    main()
