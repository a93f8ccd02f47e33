"""Your own gear pair in gearpair.fmu (fmpy): from z, m, alpha, x to a run with the EHL damping.

The pair: 23/47 teeth, module 4 mm, 20 deg, face width 25 mm, profile shifts
x1 = 0.3, x2 = -0.1, cut with the ISO 53 profile A rack (h_aP* = 1,
h_fP* = 1.25, tip radius 0.38 m), run at 3000 rpm and 150 N m in ATF at
50 degC with the EHL damping of LK2011 eq. (10c) (dampingModel 2). Nothing
else is given: the tip and root diameters, tooth thicknesses and centre
distance are derived by the FMU (ISO 21771; docs/fmu.md "A user's own
pair") and read back as calculated parameters. Only T1 is set: T2 follows
T1 z2/z1.

Writes out/own_pair.csv (every output at every communication point) and
prints the geometry in use and the run's means.

usage: python examples/own_pair.py [--fmu PATH] [--out-dir DIR]
           [--stop-time S] [--output-interval S]
"""

import argparse
import math
import os
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
MM = 1e-3
RPM = math.pi / 30.0

# The pair as a gear engineer gives it (SI units: m, rad, rad/s, N m, K).
PAIR = {
    "z1": 23,
    "z2": 47,
    "module": 4.0 * MM,
    "pressureAngle": math.radians(20.0),
    "faceWidth": 25.0 * MM,
    "profileShift1": 0.3,
    "profileShift2": -0.1,
    "dedendumCoefficient": 1.25,  # ISO 53 profile A (the start value 1.667 is the LK2011 example's)
    "boreDiameter1": 30.0 * MM,
    "boreDiameter2": 60.0 * MM,
}
OPERATION = {
    "dampingModel": 2,  # EHL damping, actual radii of each pair (LK2011 eq. 10c)
    "nominalSpeed": 3000.0 * RPM,
    "T1": 150.0,  # T2 is not set: it follows T1 z2/z1
    "oilTemperature": 323.15,
}
# The values in use, read back after initialization.
GEOMETRY = ["tipDiameter1", "tipDiameter2", "rootDiameterInUse1", "rootDiameterInUse2",
            "toothThicknessInUse1", "toothThicknessInUse2", "centerDistanceInUse",
            "workingPressureAngle", "tipAlteration", "contactRatio", "backlash",
            "spanTeeth1", "spanMeasurement1", "spanTeeth2", "spanMeasurement2",
            "meanMeshStiffness", "naturalFrequency", "zetaMean", "zetaMax"]


def run(fmu, stop_time=0.02, output_interval=1e-5):
    """Simulates the pair; returns (the geometry in use, the fmpy result)."""
    from fmpy import simulate_fmu

    outputs = ["omega1", "omega2", "dte", "meshForce", "meshStiffness", "zeta", "meshDamping",
               "toothPairs", "centralFilm", "T2"]
    result = simulate_fmu(fmu, stop_time=stop_time, output_interval=output_interval,
                          start_values={**PAIR, **OPERATION}, output=outputs + GEOMETRY)
    geometry = {name: float(result[name][-1]) for name in GEOMETRY}
    return geometry, result


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    p.add_argument("--fmu", default=str(target / "fmu" / "gearpair.fmu"))
    p.add_argument("--out-dir", default=str(ROOT / "out"))
    p.add_argument("--stop-time", type=float, default=0.05, help="[s], default 0.05 (57 mesh cycles)")
    p.add_argument("--output-interval", type=float, default=1e-5,
                   help="communication step [s], default 1e-5 (87 points per mesh cycle)")
    args = p.parse_args(argv)

    from fmpy.util import write_csv

    geometry, result = run(args.fmu, args.stop_time, args.output_interval)
    out = pathlib.Path(args.out_dir)
    out.mkdir(parents=True, exist_ok=True)
    write_csv(str(out / "own_pair.csv"), result)

    g = geometry
    print("geometry in use (derived by the FMU):")
    print(f"  tip diameters     {g['tipDiameter1'] / MM:9.3f} / {g['tipDiameter2'] / MM:.3f} mm"
          f"  (tip shortening k m = {g['tipAlteration'] / MM:.4f} mm)")
    print(f"  root diameters    {g['rootDiameterInUse1'] / MM:9.3f} / {g['rootDiameterInUse2'] / MM:.3f} mm")
    print(f"  tooth thicknesses {g['toothThicknessInUse1'] / MM:9.4f} / {g['toothThicknessInUse2'] / MM:.4f} mm")
    print(f"  centre distance   {g['centerDistanceInUse'] / MM:9.4f} mm, working pressure angle "
          f"{math.degrees(g['workingPressureAngle']):.4f} deg")
    print(f"  span measurement  W_{g['spanTeeth1']:.0f} = {g['spanMeasurement1'] / MM:.4f} mm / "
          f"W_{g['spanTeeth2']:.0f} = {g['spanMeasurement2'] / MM:.4f} mm")
    print(f"  contact ratio {g['contactRatio']:.4f}, backlash {g['backlash'] * 1e6:.1f} um, "
          f"k_m {g['meanMeshStiffness'] / 1e6:.1f} N/um, f_n {g['naturalFrequency']:.0f} Hz")
    # The last 20 mesh cycles.
    t = result["time"]
    mesh_period = 2.0 * math.pi / (PAIR["z1"] * OPERATION["nominalSpeed"])
    tail = t >= t[-1] - 20.0 * mesh_period
    rb1 = PAIR["z1"] * PAIR["module"] * math.cos(PAIR["pressureAngle"]) / 2.0
    print(f"run ({args.stop_time} s, {len(t)} points; the last 20 mesh cycles):")
    print(f"  T2 = {result['T2'][-1]:.2f} N m (T1 z2/z1 = {OPERATION['T1'] * PAIR['z2'] / PAIR['z1']:.2f})")
    print(f"  mean meshForce {np.mean(result['meshForce'][tail]):.1f} N (T1/r_b1 = {OPERATION['T1'] / rb1:.1f} N)")
    print(f"  zeta: mean {np.mean(result['zeta'][tail]):.3e}, max {np.max(result['zeta'][tail]):.3e} "
          f"(zetaMean of the table {g['zetaMean']:.3e})")
    print(f"  mean central film {np.mean(result['centralFilm'][tail]) * 1e6:.3f} um")
    print(f"wrote {out / 'own_pair.csv'}")
    return 0 if all(np.all(np.isfinite(result[n])) for n in result.dtype.names) else 1


if __name__ == "__main__":
    sys.exit(main())
