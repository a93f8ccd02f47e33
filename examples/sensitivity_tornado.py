#!/usr/bin/env python3
"""Tornado chart of `gearpair sensitivity` (docs/fmu.md).

Reads the JSON of the command at one or more operating points (run with
`--ranges` for the right-hand panel) and writes one PNG:

    gearpair sensitivity --speed-rpm 500  --torque 300 --oil-temp 50 --model pitch --ranges --json > docs/study/sensitivity_500rpm.json
    gearpair sensitivity --speed-rpm 2000 --torque 300 --oil-temp 50 --model pitch --ranges --json > docs/study/sensitivity_2000rpm.json
    python examples/sensitivity_tornado.py docs/study/sensitivity_500rpm.json \
        docs/study/sensitivity_2000rpm.json --out docs/study/sensitivity.png

Left: d ln(zeta mean)/d ln(x) and d ln(zeta max)/d ln(x) per input, sorted
by the largest |d ln(zeta mean)/d ln(x)|. Right (when the JSON has
`ranges`): zeta mean at the ends of each input's plausible range over its
default value, on a log axis, with the factor LK2011's level lies above
ours (`--gap`, 3.0 by default: LK2011's implied zeta mean 0.43% / 0.115%
at 500 / 2000 rpm over ours with the refined PEM, 0.143% / 0.0383%; docs/sensitivity.md).
"""

import argparse
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLORS = ["tab:blue", "tab:orange", "tab:green", "tab:red"]


def label(report):
    c = report["conditions"]
    return f"{c['speed_rpm']:.0f} rpm"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("json", nargs="+", help="outputs of gearpair sensitivity --json")
    parser.add_argument("--out", default="sensitivity.png")
    parser.add_argument("--gap", type=float, default=3.0,
                        help="LK2011's zeta level over gearpair's (3.0 with the refined PEM)")
    args = parser.parse_args()
    reports = []
    for path in args.json:
        with open(path) as f:
            reports.append(json.load(f))
    inputs = [s["input"] for s in reports[0]["sensitivities"]]
    order = sorted(
        inputs,
        key=lambda name: max(
            abs(next(s for s in r["sensitivities"] if s["input"] == name)["d_ln_mean"])
            for r in reports
        ),
    )
    with_ranges = all("ranges" in r for r in reports)
    fig, axes = plt.subplots(1, 2 if with_ranges else 1, figsize=(13 if with_ranges else 7, 5.5),
                             squeeze=False)
    ax = axes[0][0]
    n = len(reports)
    height = 0.8 / (2 * n)
    for k, r in enumerate(reports):
        rows = {s["input"]: s for s in r["sensitivities"]}
        for j, (key, hatch) in enumerate([("d_ln_mean", None), ("d_ln_max", "//")]):
            offset = (2 * k + j) * height - 0.4 + height / 2
            ax.barh(
                [i + offset for i in range(len(order))],
                [rows[name][key] for name in order],
                height=height,
                color=COLORS[k % len(COLORS)],
                alpha=1.0 if j == 0 else 0.55,
                hatch=hatch,
                label=f"{label(r)}, {'mean' if j == 0 else 'max'}",
            )
    ax.set_yticks(range(len(order)))
    ax.set_yticklabels(order)
    ax.axvline(0.0, color="k", lw=0.8)
    ax.set_xlabel("d ln(zeta) / d ln(x)")
    step = reports[0]["sensitivities"][0]["step"]
    ax.set_title(f"sensitivities (central differences, step {step} in ln x)")
    ax.legend(fontsize=8, loc="lower right")
    ax.grid(axis="x", alpha=0.3)
    if with_ranges:
        ax = axes[0][1]
        height = 0.8 / n
        for k, r in enumerate(reports):
            base = r["zeta"]["mean"]
            rows = {g["input"]: g for g in r["ranges"]}
            for i, name in enumerate(order):
                g = rows[name]
                lo = g["zeta_low"]["mean"] / base
                hi = g["zeta_high"]["mean"] / base
                y = i + k * height - 0.4 + height / 2
                left, right = min(lo, hi), max(lo, hi)
                ax.barh(y, right - left, left=left, height=height,
                        color=COLORS[k % len(COLORS)],
                        label=label(r) if i == 0 else None)
                ax.text(right * 1.03, y, f"x{g['low']:.2g}..x{g['high']:.2g}",
                        va="center", fontsize=7)
            comb = r["combined"]["zeta"]["mean"] / base
            ax.axvline(comb, color=COLORS[k % len(COLORS)], ls=":", lw=1.2,
                       label=f"{label(r)}: all together, x{comb:.2f}")
        ax.axvline(1.0, color="k", lw=0.8)
        ax.axvline(args.gap, color="k", ls="--", lw=1.0, label=f"LK2011 level (x{args.gap})")
        ax.set_xscale("log")
        widest = max(r["combined"]["zeta"]["mean"] / r["zeta"]["mean"] for r in reports)
        ax.set_xlim(0.4, 1.5 * max(widest, args.gap))
        ax.set_yticks(range(len(order)))
        ax.set_yticklabels(order)
        ax.set_xlabel("zeta mean / default zeta mean")
        ax.set_title("each input over its plausible range (docs/sensitivity.md)")
        ax.legend(fontsize=8, loc="lower right")
        ax.grid(axis="x", alpha=0.3, which="both")
    c = reports[0]["conditions"]
    fig.suptitle(f"How sure is zeta? LK2011 example pair, {c['torque_nm']:.0f} N m, "
                 f"{c['oil_temp_c']:.0f} degC, dampingModel {c['model']}")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
