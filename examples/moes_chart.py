"""Draws docs/moes_plane.png from docs/moes_plane.csv (examples/moes_chart.rs):
the steady EHL solver's central film over Moes' formula on the (M, L) plane,
on the default grid and on the resolved grid, with the points where the
solve failed marked (docs/ehl_convergence.md).

usage: python examples/moes_chart.py [--csv docs/moes_plane.csv] [--out docs/moes_plane.png]
"""

import argparse
import csv
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--csv", default=str(ROOT / "docs" / "moes_plane.csv"))
    p.add_argument("--out", default=str(ROOT / "docs" / "moes_plane.png"))
    args = p.parse_args()
    with open(args.csv) as f:
        rows = list(csv.DictReader(f))
    ms = sorted({float(r["M"]) for r in rows})
    ls = sorted({float(r["L"]) for r in rows})
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), sharey=True)
    panels = [
        ("default grid (257 nodes, -2.5..1.5 b)", "default_converged", "default_ratio", None),
        ("resolved grid (ehl::resolution; nodes in brackets)", "converged", "ratio", "nodes"),
    ]
    for ax, (title, ok_key, ratio_key, nodes_key) in zip(axes, panels):
        grid = np.full((len(ls), len(ms)), np.nan)
        for r in rows:
            i, j = ls.index(float(r["L"])), ms.index(float(r["M"]))
            if r[ok_key] == "true":
                grid[i, j] = float(r[ratio_key])
        im = ax.imshow(grid, origin="lower", cmap="RdBu_r", vmin=0.7, vmax=1.3, aspect="auto")
        for r in rows:
            i, j = ls.index(float(r["L"])), ms.index(float(r["M"]))
            if r[ok_key] == "true":
                text = f"{float(r[ratio_key]):.2f}"
                if nodes_key:
                    text += f"\n({r[nodes_key]})"
            else:
                text = "fails"
            ax.text(j, i, text, ha="center", va="center", fontsize=7)
        ax.set_xticks(range(len(ms)), [f"{m:g}" for m in ms])
        ax.set_yticks(range(len(ls)), [f"{x:g}" for x in ls])
        ax.set_xlabel("Moes load parameter M")
        ax.set_title(title, fontsize=10)
    axes[0].set_ylabel("Moes material parameter L")
    fig.colorbar(im, ax=axes, label="central film / Moes (1992)")
    fig.suptitle("Steady EHL solver on the Moes plane (incompressible Barus fluid)")
    fig.savefig(args.out, dpi=110, bbox_inches="tight")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
