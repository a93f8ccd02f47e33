#!/usr/bin/env python3
"""Draw the LK2011 damping study from gearpair's own results.

Every curve comes from the `gearpair study` / `gearpair profiles` commands
(FMU.md); no published curve is copied in. Writes PNG files and a markdown
table of the zeta statistics into the output folder (default out/study).

    python examples/lk2011_figures.py [--bin target/release/gearpair] [--out out/study]

Figures (issue 5; LK2011 sec. 3):
  damping_vs_speed.png   sum D_n vs pinion roll angle, 300 N m, 50 degC, 500..2000 rpm
  zeta_vs_speed.png      zeta(t) for the same cases
  zeta_vs_temperature.png zeta at 2000 rpm, 300 N m, 25/50/75 degC
  zeta_vs_torque.png     zeta at 2000 rpm, 50 degC, 100/200/300 N m
  contact_points.png     Hertz pressure and |SRR| along the path, then p(x),
                         h(x), eta*(x) at SAP, SAP-LPSTC, LPSTC, pitch, HPSTC
"""

import argparse
import json
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SPEEDS_RPM = [500, 1000, 1500, 2000]
TEMPS_C = [25, 50, 75]
TORQUES_NM = [100, 200, 300]


def run_json(binary, args):
    """Runs the gearpair command line and parses its JSON stdout."""
    proc = subprocess.run([binary, *args, "--json"], capture_output=True, text=True)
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


def cycle_series(result, key):
    cyc = result["cycle"]
    roll_deg = [c["roll_angle"] * 180.0 / 3.141592653589793 for c in cyc]
    return roll_deg, [c[key] for c in cyc]


def plot_family(results, labels, key, ylabel, title, path, scale=1.0):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for res, lab in zip(results, labels):
        x, y = cycle_series(res, key)
        ax.plot(x, [v * scale for v in y], label=lab)
    ax.set_xlabel("pinion roll angle [deg]")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_contact_points(binary, out):
    prof = run_json(binary, ["profiles", "--speed-rpm", "2000", "--torque", "300", "--oil-temp", "50"])
    path = prof["path"]
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5))
    ax = axes[0][0]
    roll = [q["roll_angle"] * 180.0 / 3.141592653589793 for q in path]
    ax.plot(roll, [q["hertz_pressure"] / 1e9 for q in path], "b-", label="Hertz pressure [GPa]")
    ax2 = ax.twinx()
    ax2.plot(roll, [abs(q["slide_to_roll"]) for q in path], "r--", label="|SRR|")
    ax.set_xlabel("pinion roll angle [deg]")
    ax.set_ylabel("p_H [GPa]", color="b")
    ax2.set_ylabel("|slide-to-roll ratio|", color="r")
    ax.set_title("along the path of contact (300 N m, 2000 rpm, 50 degC)")
    ax.grid(True, alpha=0.3)
    for key, axis, ylabel, scale in [
        ("p", axes[0][1], "p [GPa]", 1e-9),
        ("h", axes[1][0], "h [um]", 1e6),
        ("eta_star", axes[1][1], "eta* [Pa s]", 1.0),
    ]:
        for snap in prof["snapshots"]:
            xs = [v * 1e3 for v in snap["x"]]
            axis.plot(xs, [v * scale for v in snap[key]], label=snap["label"])
        axis.set_xlabel("x [mm]")
        axis.set_ylabel(ylabel)
        axis.grid(True, alpha=0.3)
        axis.legend(fontsize=8)
    axes[1][1].set_yscale("log")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "contact_points.png"), dpi=120)
    plt.close(fig)


def table_rows(cases):
    rows = [
        "| speed [rpm] | torque [N m] | oil [degC] | model | zeta mean | zeta max | zeta min | a1 | a2 | a3 |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for res in cases:
        c, z = res["conditions"], res["zeta"]
        h = z["harmonics"]
        rows.append(
            f"| {c['speed_rpm']:.0f} | {c['torque_nm']:.0f} | {c['oil_temp_c']:.0f} | {c['model']} | "
            f"{z['mean']:.4f} | {z['max']:.4f} | {z['min']:.4f} | {h[0]:.4f} | {h[1]:.4f} | {h[2]:.4f} |"
        )
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default="target/release/gearpair")
    ap.add_argument("--out", default="out/study")
    ap.add_argument("--model", default="pitch", choices=["pitch", "full"])
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    by_speed = [study(args.bin, n, 300, 50, args.model) for n in SPEEDS_RPM]
    by_temp = [study(args.bin, 2000, 300, t, args.model) for t in TEMPS_C]
    by_torque = [study(args.bin, 2000, q, 50, args.model) for q in TORQUES_NM]

    plot_family(by_speed, [f"{n} rpm" for n in SPEEDS_RPM], "damping", "sum D_n [N s/m]",
                "mesh damping, 300 N m, 50 degC", os.path.join(args.out, "damping_vs_speed.png"))
    plot_family(by_speed, [f"{n} rpm" for n in SPEEDS_RPM], "zeta", "zeta [%]",
                "damping ratio, 300 N m, 50 degC", os.path.join(args.out, "zeta_vs_speed.png"), 100.0)
    plot_family(by_temp, [f"{t} degC" for t in TEMPS_C], "zeta", "zeta [%]",
                "damping ratio, 2000 rpm, 300 N m", os.path.join(args.out, "zeta_vs_temperature.png"), 100.0)
    plot_family(by_torque, [f"{q} N m" for q in TORQUES_NM], "zeta", "zeta [%]",
                "damping ratio, 2000 rpm, 50 degC", os.path.join(args.out, "zeta_vs_torque.png"), 100.0)
    plot_contact_points(args.bin, args.out)

    every = [study(args.bin, n, q, t, m) for m in ["pitch", "full"] for t in TEMPS_C
             for q in TORQUES_NM for n in SPEEDS_RPM]
    with open(os.path.join(args.out, "zeta_table.md"), "w") as f:
        f.write("\n".join(table_rows(every)) + "\n")
    print(f"wrote figures and zeta_table.md to {args.out}")


if __name__ == "__main__":
    main()
