"""The numbers README.md and docs/*.md quote from runs, regenerated.

A quoted block sits between two markers in a document,

    <!-- numbers:NAME:begin -->
    ...rendered by this script...
    <!-- numbers:NAME:end -->

and this script renders each block from the run that produces its numbers:

    fmu-size      the shipped gearpair.fmu and its library (sizes)
    default-run   the default experiment in fmpy (examples/simulate_baseline.py)
    two-stage     the two-stage gearbox in libcosim (examples/two_stage_gearbox.py)

usage:
    python scripts/doc_numbers.py check [--only NAME ...] [--fmu PATH]
        re-runs, compares every block with the documents; exit 1 on a
        difference (the suite runs these checks: tests/python/test_doc_numbers.py)
    python scripts/doc_numbers.py write [--only NAME ...] [--fmu PATH]
        re-runs and rewrites the blocks (and docs/baseline.png)

The numbers are rendered at the precision the documents quote them with,
so a block changes when a quoted digit does.
"""

import argparse
import importlib.util
import json
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import zipfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
DOCUMENTS = [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))
BLOCK = re.compile(r"<!-- numbers:(?P<name>[a-z0-9-]+):begin -->\n(?P<body>.*?)<!-- numbers:(?P=name):end -->",
                   re.S)


def default_fmu():
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    return os.environ.get("GEARPAIR_FMU", str(target / "fmu" / "gearpair.fmu"))


def load_example(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "examples" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def sig(x, digits=3):
    """x with `digits` significant digits (1.5e-5, not 1.5e-05)."""
    return re.sub(r"e([+-])0*(\d)", r"e\1\2", f"{float(f'{x:.{digits}g}'):g}").replace("e+", "e")


# --- fmu-size -----------------------------------------------------------

def fmu_size_data(fmu):
    with zipfile.ZipFile(fmu) as z:
        library = z.getinfo("binaries/linux64/gearpair.so").file_size
    return {"fmu_bytes": os.path.getsize(fmu), "library_bytes": library}


def render_fmu_size(d):
    mb = lambda n: f"{sig(n / 1e6, 2)} MB"
    return ("| file | size |\n|---|---|\n"
            f"| `binaries/linux64/gearpair.so` (profile `fmu`, stripped) | {mb(d['library_bytes'])} |\n"
            f"| `gearpair.fmu` | {mb(d['fmu_bytes'])} |\n")


# --- default-run --------------------------------------------------------

def default_run_data(fmu, figure=None):
    example = load_example("simulate_baseline")
    result, start, stop, step = example.run(fmu)
    stats = example.statistics(result, start, stop, step)
    if figure is not None:
        example.plot(result, start, stats, figure)
    return stats


def render_default_run(d):
    states = {1: "drive side", 0: "separated", -1: "back side"}
    contact = ", ".join(states[c] for c in d["contact_states"])
    return (
        f"stop time {sig(d['stop_time_s'])} s = {d['mesh_cycles']:.0f} mesh cycles of "
        f"{sig(d['mesh_period_s'] * 1e3)} ms, step {sig(d['step_s'])} s = "
        f"{d['points_per_mesh_cycle']:.0f} points per mesh cycle; over the last "
        f"{d['steady_cycles']} cycles:\n\n"
        "| output | min | max |\n|---|---|---|\n"
        f"| film zeta (`zeta` - zetaAdditional {sig(d['zetaAdditional'])}) | "
        f"{sig(d['film_zeta_min'])} | {sig(d['film_zeta_max'])} (mean {sig(d['film_zeta_mean'])}) |\n"
        f"| `centralFilm` [um] | {sig(d['central_film_min_um'])} | {sig(d['central_film_max_um'])} |\n"
        f"| `meshForce` [kN] | {sig(d['mesh_force_min_kN'])} | {sig(d['mesh_force_max_kN'])} |\n"
        f"| `dte` [um] | {sig(d['dte_min_um'])} | {sig(d['dte_max_um'])} |\n"
        f"| `omega1` [rpm], mean | {d['omega1_mean_rpm']:.1f} | |\n\n"
        f"The film's zeta over one mesh cycle of the table (calculated parameters `zetaMin`, `zetaMean`, "
        f"`zetaMax` less zetaAdditional): {sig(d['table_zeta_min'])}, {sig(d['table_zeta_mean'])}, "
        f"{sig(d['table_zeta_max'])}; "
        f"tooth contact: {contact} only.\n")


# --- two-stage ----------------------------------------------------------

def two_stage_data(fmu):
    with tempfile.TemporaryDirectory() as out:
        r = subprocess.run([sys.executable, str(ROOT / "examples" / "two_stage_gearbox.py"), "--out", out,
                            "--fmu", fmu, "--figure", str(pathlib.Path(out) / "fig.png")],
                           capture_output=True, text=True, timeout=900)
        if r.returncode != 0:
            raise RuntimeError(f"examples/two_stage_gearbox.py failed: {r.stderr[-2000:]}")
        return json.loads((pathlib.Path(out) / "two_stage.json").read_text())


def render_two_stage(d):
    balance = d["power_in"] - d["power_out"] - d["mesh_losses"]
    return (
        "| speed_ratio | expected_ratio | power_in | power_out | mesh_losses | balance error |\n"
        "|---|---|---|---|---|---|\n"
        f"| {d['speed_ratio']:.6f} | {d['expected_ratio']:.6f} | {d['power_in']:.1f} W | "
        f"{d['power_out']:.1f} W | {d['mesh_losses']:.1f} W | {d['balance_error']:.1e} |\n\n"
        f"Stage 1's mesh loses {d['mesh_losses_stage1']:.1f} W, stage 2's {d['mesh_losses_stage2']:.1f} W; "
        f"the residual power_in - power_out - mesh_losses is {balance:.1f} W. The shaft takes "
        f"{d['shaft_power_in']:.1f} W from stage 1 and gives stage 2 {d['shaft_power_out']:.1f} W "
        f"({d['shaft_power_in'] - d['shaft_power_out']:.1f} W in its damper and the explicit coupling).\n")


BLOCKS = {
    "fmu-size": (fmu_size_data, render_fmu_size),
    "default-run": (default_run_data, render_default_run),
    "two-stage": (two_stage_data, render_two_stage),
}


def quoted_blocks():
    """{name: [(path, body)]} of every block in the documents."""
    found = {}
    for path in DOCUMENTS:
        for m in BLOCK.finditer(path.read_text()):
            found.setdefault(m["name"], []).append((path, m["body"]))
    return found


def differences(name, rendered):
    """The documents whose block `name` differs from `rendered`."""
    return [(p, body) for p, body in quoted_blocks().get(name, []) if body != rendered]


def write(name, rendered):
    for path in DOCUMENTS:
        text = path.read_text()
        pattern = re.compile(rf"(<!-- numbers:{name}:begin -->\n).*?(<!-- numbers:{name}:end -->)", re.S)
        new = pattern.sub(lambda m: m[1] + rendered + m[2], text)
        if new != text:
            path.write_text(new)
            print(f"doc_numbers: wrote {name} into {path.relative_to(ROOT)}")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("mode", choices=["check", "write"])
    p.add_argument("--only", nargs="*", choices=sorted(BLOCKS), default=None)
    p.add_argument("--fmu", default=default_fmu())
    args = p.parse_args(argv)
    quoted = quoted_blocks()
    unknown = sorted(set(quoted) - set(BLOCKS))
    if unknown:
        print(f"doc_numbers: blocks without a renderer: {unknown}", file=sys.stderr)
        return 1
    failed = 0
    for name in args.only or sorted(BLOCKS):
        data_fn, render = BLOCKS[name]
        if name == "default-run" and args.mode == "write":
            data = data_fn(args.fmu, figure=ROOT / "docs" / "baseline.png")
        else:
            data = data_fn(args.fmu)
        rendered = render(data)
        if name not in quoted:
            print(f"doc_numbers: no document quotes {name}", file=sys.stderr)
            failed += 1
            continue
        if args.mode == "write":
            write(name, rendered)
            continue
        for path, body in differences(name, rendered):
            failed += 1
            print(f"doc_numbers: {path.relative_to(ROOT)}: block {name} is stale; the run gives\n{rendered}"
                  f"the document says\n{body}run: python scripts/doc_numbers.py write --only {name}",
                  file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
