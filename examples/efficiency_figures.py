#!/usr/bin/env python3
"""Draw the friction and efficiency figures of docs/efficiency.md from
`gearpair efficiency` (docs/fmu.md); no published curve is copied in.

    python examples/efficiency_figures.py [--bin target/release/gearpair] [--out docs]

Figures (the example pair of LK2011, 50 degC):
  efficiency_stribeck.png  mean friction coefficient against pinion speed at
                           300 N m for Rq 0.1 / 0.3 / 0.5 um on both flanks,
                           with the constant tau0 = 5 MPa and with the
                           pressure-dependent Eyring stress, and the film
                           parameter
  efficiency_cycle.png     friction coefficient and film parameter over one
                           mesh cycle at 2000 rpm, 300 N m (smooth, Rq 0.3 um,
                           both Eyring laws)
  efficiency_loss.png      mesh power loss against speed (300 N m) and torque
                           (2000 rpm), Rq 0.3 um, both laws, with ISO/TR 14179-2
Also prints the tables of docs/efficiency.md (markdown) on stdout.
"""

import argparse
import json
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STRIBECK_RPM = [50, 100, 200, 500, 1000, 2000, 4000, 8000, 16000]
ROUGHNESS_UM = [0.1, 0.3, 0.5]
LOSS_RPM = [500, 1000, 2000, 3000, 4000]
LOSS_TORQUE = [50, 100, 200, 300, 450]


def efficiency(binary, rpm, torque, rq_um, law, temp=50.0):
    """One `gearpair efficiency --json` run; Rq on both flanks [um]."""
    args = [
        binary, "efficiency", "--speed-rpm", str(rpm), "--torque", str(torque),
        "--oil-temp", str(temp), "--json",
        "--set", f"roughness1={rq_um * 1e-6}", "--set", f"roughness2={rq_um * 1e-6}",
        "--set", f"eyringStressLaw={law}",
    ]
    proc = subprocess.run(args, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.exit(f"{' '.join(args)} failed ({proc.returncode}):\n{proc.stderr}")
    return json.loads(proc.stdout)


def stribeck(binary, out):
    fig, (ax0, ax1, axl) = plt.subplots(3, 1, figsize=(7, 9), sharex=True)
    print("\n| Rq [um] | eyringStressLaw | " + " | ".join(f"{n} rpm" for n in STRIBECK_RPM) + " |")
    print("|---|---|" + "---|" * len(STRIBECK_RPM))
    for rq, color in zip(ROUGHNESS_UM, ["tab:blue", "tab:orange", "tab:green"]):
        for law, ax in [(0, ax0), (1, ax1)]:
            rows = [efficiency(binary, n, 300, rq, law) for n in STRIBECK_RPM]
            mu = [r["mean_friction_coefficient"] for r in rows]
            lam = [r["min_film_parameter"] for r in rows]
            k = min(range(len(mu)), key=mu.__getitem__)
            ax.semilogx(STRIBECK_RPM, mu, "-", color=color, marker="o", ms=3, label=f"Rq {rq} um")
            ax.plot([STRIBECK_RPM[k]], [mu[k]], "kx", ms=8)
            if law == 0:
                axl.loglog(STRIBECK_RPM, lam, "-", color=color, marker="o", ms=3, label=f"Rq {rq} um")
            cells = " | ".join(
                f"{m:.4f} (lambda {l:.2f}, asp. {100 * r['asperity_load_share']:.1f}%)"
                for m, l, r in zip(mu, lam, rows)
            )
            print(f"| {rq} | {law} | {cells} |")
    ax0.set_title("Stribeck curves: example pair, 300 N m, 50 degC (x: minimum)")
    ax0.set_ylabel("mean friction coefficient\nconstant tau0 = 5 MPa")
    ax1.set_ylabel("mean friction coefficient\ntau0(p), Li & Kahraman 2010")
    for a in (ax0, ax1):
        a.legend(fontsize=7)
    axl.axhline(1.0, color="grey", lw=0.5)
    axl.axhline(3.0, color="grey", lw=0.5)
    axl.set_ylabel("smallest film parameter lambda")
    axl.set_xlabel("pinion speed [rpm]")
    axl.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(f"{out}/efficiency_stribeck.png", dpi=120)


def cycle(binary, out):
    fig, (ax, axl) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for rq, law, label in [(0.0, 0, "smooth, tau0 5 MPa"), (0.3, 0, "Rq 0.3 um, tau0 5 MPa"),
                           (0.0, 1, "smooth, tau0(p)"), (0.3, 1, "Rq 0.3 um, tau0(p)")]:
        r = efficiency(binary, 2000, 300, rq, law)
        deg = [c["roll_angle"] * 180 / 3.141592653589793 for c in r["cycle"]]
        ax.plot(deg, [c["friction_coefficient"] for c in r["cycle"]], label=label)
        if rq > 0:
            axl.plot(deg, [c["film_parameter"] for c in r["cycle"]], label=label)
    ax.set_ylabel("friction coefficient")
    ax.set_title("Over one mesh cycle: 2000 rpm, 300 N m, 50 degC")
    ax.legend(fontsize=7)
    axl.set_ylabel("film parameter (most loaded pair)")
    axl.set_xlabel("pinion roll angle of the newest pair [deg]")
    axl.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(f"{out}/efficiency_cycle.png", dpi=120)


def loss(binary, out):
    fig, (axs, axt) = plt.subplots(1, 2, figsize=(10, 4))
    print("\n| point | eyringStressLaw | loss [W] | efficiency | ISO/TR 14179-2 loss [W] | ISO efficiency | mu | ISO mu_mz |")
    print("|---|---|---|---|---|---|---|---|")
    for law, style in [(0, "-o"), (1, "--s")]:
        rows = [efficiency(binary, n, 300, 0.3, law) for n in LOSS_RPM]
        axs.plot(LOSS_RPM, [r["power_loss"] for r in rows], style, label=f"model, law {law}")
        for n, r in zip(LOSS_RPM, rows):
            i = r["iso_tr_14179_2"]
            print(f"| {n} rpm, 300 N m | {law} | {r['power_loss']:.1f} | {100 * r['efficiency']:.3f}% | "
                  f"{i['power_loss']:.1f} | {100 * i['efficiency']:.3f}% | "
                  f"{r['mean_friction_coefficient']:.4f} | {i['mu_mz']:.4f} |")
        if law == 0:
            axs.plot(LOSS_RPM, [r["iso_tr_14179_2"]["power_loss"] for r in rows], ":k", label="ISO/TR 14179-2")
        rows = [efficiency(binary, 2000, t, 0.3, law) for t in LOSS_TORQUE]
        axt.plot(LOSS_TORQUE, [r["power_loss"] for r in rows], style, label=f"model, law {law}")
        if law == 0:
            axt.plot(LOSS_TORQUE, [r["iso_tr_14179_2"]["power_loss"] for r in rows], ":k", label="ISO/TR 14179-2")
    axs.set_xlabel("pinion speed [rpm] (300 N m)")
    axt.set_xlabel("pinion torque [N m] (2000 rpm)")
    for a in (axs, axt):
        a.set_ylabel("mesh power loss [W]")
        a.legend(fontsize=7)
    fig.suptitle("Mesh power loss, Rq 0.3 um on both flanks, 50 degC")
    fig.tight_layout()
    fig.savefig(f"{out}/efficiency_loss.png", dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default="target/release/gearpair")
    ap.add_argument("--out", default="out")
    a = ap.parse_args()
    stribeck(a.bin, a.out)
    cycle(a.bin, a.out)
    loss(a.bin, a.out)


if __name__ == "__main__":
    main()
