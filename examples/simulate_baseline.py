"""Simulates the default experiment of gearpair.fmu in fmpy and plots it.

The default experiment (docs/drivetrain.md, "The default experiment") is
what `fmpy simulate gearpair.fmu` runs with no options: the LK2011 example
pair at 2000 rpm, T1 = 300 N m, ATF at 50 degC, the EHL film damping
(dampingModel 2) plus zetaAdditional = 0.02 for bearings and structure, the
speed-held drive, the DefaultExperiment's stop time and step. Writes
  OUT/baseline.csv   every output at every communication point
  OUT/baseline.json  the run's statistics (quoted in README and docs, checked
                     by scripts/doc_numbers.py)
  OUT/baseline.png   the film's zeta, the central film, meshForce and dte
                     over the run (--figure PATH writes it there instead)

usage: python examples/simulate_baseline.py [--fmu PATH] [--out-dir DIR]
           [--stop-time S] [--output-interval S] [--figure PATH]
"""

import argparse
import json
import math
import os
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]

#: The statistics are taken over the last mesh cycles of the run, after the
#: start transient (time constant 1/(zeta w_n) = 2.8 ms = 5 mesh cycles with
#: zetaAdditional 0.02, docs/drivetrain.md).
STEADY_CYCLES = 10


def default_experiment(md):
    """(stop time, step) of the DefaultExperiment, as fmpy uses them: fmpy
    doubles the step until stopTime / stepSize <= 1000."""
    stop = float(md.defaultExperiment.stopTime)
    step = float(md.defaultExperiment.stepSize)
    while stop / step > 1000:
        step *= 2
    return stop, step


def run(fmu, stop_time=None, output_interval=None):
    """The default experiment in fmpy: (result, start values, stop, step)."""
    from fmpy import read_model_description, simulate_fmu

    md = read_model_description(fmu)
    start = {v.name: v.start for v in md.modelVariables}
    stop, step = default_experiment(md)
    stop = stop if stop_time is None else stop_time
    step = step if output_interval is None else output_interval
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    result = simulate_fmu(fmu, stop_time=stop, output_interval=step,
                          output=outputs + ["zetaMean", "zetaMax", "zetaMin"])
    return result, start, stop, step


def statistics(result, start, stop, step):
    """The run's figures (README "The default experiment"): mesh period and
    sampling, and over the last STEADY_CYCLES mesh cycles the ranges of the
    film's zeta (zeta - zetaAdditional), the central film, meshForce and
    dte, the mean pinion speed and the contact states seen."""
    z1, omega = float(start["z1"]), float(start["nominalSpeed"])
    mesh_period = 2.0 * math.pi / (z1 * omega)
    t = result["time"]
    steady = t >= t[-1] - STEADY_CYCLES * mesh_period - 0.5 * step
    film = result["zeta"][steady] - float(start["zetaAdditional"])
    h = result["centralFilm"][steady]
    force = result["meshForce"][steady]
    dte = result["dte"][steady]
    return {
        "stop_time_s": stop,
        "step_s": step,
        "mesh_period_s": mesh_period,
        "mesh_cycles": stop / mesh_period,
        "points_per_mesh_cycle": mesh_period / step,
        "steady_cycles": STEADY_CYCLES,
        "dampingModel": int(start["dampingModel"]),
        "zetaAdditional": float(start["zetaAdditional"]),
        "table_zeta_mean": float(result["zetaMean"][-1]) - float(start["zetaAdditional"]),
        "table_zeta_max": float(result["zetaMax"][-1]) - float(start["zetaAdditional"]),
        "table_zeta_min": float(result["zetaMin"][-1]) - float(start["zetaAdditional"]),
        "film_zeta_min": float(film.min()),
        "film_zeta_max": float(film.max()),
        "film_zeta_mean": float(film.mean()),
        "central_film_min_um": float(h.min() * 1e6),
        "central_film_max_um": float(h.max() * 1e6),
        "mesh_force_min_kN": float(force.min() * 1e-3),
        "mesh_force_max_kN": float(force.max() * 1e-3),
        "dte_min_um": float(dte.min() * 1e6),
        "dte_max_um": float(dte.max() * 1e6),
        "omega1_mean_rpm": float(np.mean(result["omega1"][steady]) * 30.0 / math.pi),
        "contact_states": sorted({int(c) for c in result["contactState"]}),
        "outputs_finite": bool(all(np.all(np.isfinite(result[n])) for n in result.dtype.names)),
    }


def plot(result, start, stats, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = result["time"]
    cycles = t / stats["mesh_period_s"]
    za = stats["zetaAdditional"]
    panels = [
        (result["zeta"] - za, "film zeta [-]\n(zeta - zetaAdditional)"),
        (result["centralFilm"] * 1e6, "centralFilm [um]"),
        (result["meshForce"] * 1e-3, "meshForce [kN]"),
        (result["dte"] * 1e6, "dte [um]"),
    ]
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(8, 8))
    for ax, (y, label) in zip(axes, panels):
        ax.plot(cycles, y, lw=0.8, marker=".", ms=2)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].set_yscale("log")
    axes[-1].set_xlabel(f"mesh cycles ({stats['points_per_mesh_cycle']:.0f} points per cycle)")
    fig.suptitle(f"gearpair default experiment: {float(start['T1']):.0f} N m, "
                 f"{float(start['nominalSpeed']) * 30 / math.pi:.0f} rpm, oil "
                 f"{float(start['oilTemperature']) - 273.15:.0f} degC, EHL film + {za}")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    p.add_argument("--fmu", default=str(target / "fmu" / "gearpair.fmu"))
    p.add_argument("--out-dir", default=str(ROOT / "out"))
    p.add_argument("--stop-time", type=float, default=None, help="[s], default: the DefaultExperiment's")
    p.add_argument("--output-interval", type=float, default=None,
                   help="communication step [s], default: the DefaultExperiment's (as fmpy uses it)")
    p.add_argument("--figure", default=None, help="where to write the plot (default OUT/baseline.png)")
    args = p.parse_args(argv)

    from fmpy.util import write_csv

    result, start, stop, step = run(args.fmu, args.stop_time, args.output_interval)
    stats = statistics(result, start, stop, step)
    out = pathlib.Path(args.out_dir)
    out.mkdir(parents=True, exist_ok=True)
    write_csv(str(out / "baseline.csv"), result)
    (out / "baseline.json").write_text(json.dumps(stats, indent=2) + "\n")
    figure = pathlib.Path(args.figure) if args.figure else out / "baseline.png"
    plot(result, start, stats, figure)
    print(f"wrote {out / 'baseline.csv'} ({len(result)} rows), {out / 'baseline.json'} and {figure}")
    print(f"film zeta {stats['film_zeta_min']:.3g} .. {stats['film_zeta_max']:.3g} over the last "
          f"{STEADY_CYCLES} mesh cycles, mean omega1 = {stats['omega1_mean_rpm']:.3f} rpm, "
          f"outputs finite: {stats['outputs_finite']}")
    return 0 if stats["outputs_finite"] else 1


if __name__ == "__main__":
    sys.exit(main())
