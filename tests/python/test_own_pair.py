"""examples/own_pair.py in fmpy: a user's own pair from z, m, alpha, x to a run
with the EHL damping (docs/fmu.md "A user's own pair", README "Your own gear pair").

Oracle: ISO 21771 / DIN 3960 for the 23/47 pair (m 4 mm, 20 deg, x 0.3/-0.1,
ISO 53 A rack), computed independently here: inv(alpha_w) = inv(alpha)
+ 2 tan(alpha) (x1 + x2)/(z1 + z2) (bisection), a = a_d cos(alpha)/cos(alpha_w),
k m = min(0, a - a_d - (x1 + x2) m), d_a = z m + 2 m (1 + x) + 2 k m,
d_f = z m - 2 m (1.25 - x), eps = (sqrt(r_a1^2 - r_b1^2) + sqrt(r_a2^2 - r_b2^2)
- a sin(alpha_w)) / (pi m cos(alpha)). Tolerances: the issue's 0.2% on the
contact ratio and 0.05 mm on the tips (the FMU agrees to round-off); 1e-9 m on
the roots and the centre distance.
The run: T2 follows T1 z2/z1 (only T1 is set), and the mean mesh force over
the last 20 mesh cycles is T1/r_b1 within 2% (moment balance of the pinion
at a held speed; the film's friction torques move it by well under 1%).
"""

import math
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))

import own_pair  # noqa: E402


def involute(a):
    return math.tan(a) - a


def iso_21771(z1, z2, m, alpha, x1, x2):
    target = involute(alpha) + 2.0 * math.tan(alpha) * (x1 + x2) / (z1 + z2)
    lo, hi = 0.0, 1.5
    while hi - lo > 1e-15:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if involute(mid) < target else (lo, mid)
    alpha_w = 0.5 * (lo + hi)
    a_d = m * (z1 + z2) / 2.0
    a = a_d * math.cos(alpha) / math.cos(alpha_w)
    km = min(0.0, a - a_d - (x1 + x2) * m)
    da = [z * m + 2.0 * m * (1.0 + x) + 2.0 * km for z, x in ((z1, x1), (z2, x2))]
    df = [z * m - 2.0 * m * (1.25 - x) for z, x in ((z1, x1), (z2, x2))]
    roll = [math.sqrt((d / 2) ** 2 - (z * m * math.cos(alpha) / 2) ** 2) for d, z in zip(da, (z1, z2))]
    eps = (roll[0] + roll[1] - a * math.sin(alpha_w)) / (math.pi * m * math.cos(alpha))
    return {"a": a, "da": da, "df": df, "eps": eps}


def test_own_pair_example_runs_with_the_iso_21771_geometry(fmu_path):
    g, result = own_pair.run(fmu_path, stop_time=0.02, output_interval=1e-5)
    p = own_pair.PAIR
    o = iso_21771(p["z1"], p["z2"], p["module"], p["pressureAngle"], p["profileShift1"], p["profileShift2"])
    assert abs(g["contactRatio"] / o["eps"] - 1.0) < 2e-3, (g["contactRatio"], o["eps"])
    assert abs(g["tipDiameter1"] - o["da"][0]) < 0.05e-3, (g["tipDiameter1"], o["da"][0])
    assert abs(g["tipDiameter2"] - o["da"][1]) < 0.05e-3, (g["tipDiameter2"], o["da"][1])
    assert abs(g["rootDiameterInUse1"] - o["df"][0]) < 1e-9
    assert abs(g["rootDiameterInUse2"] - o["df"][1]) < 1e-9
    assert abs(g["centerDistanceInUse"] - o["a"]) < 1e-9
    # The EHL damping is in use: a film damping ratio, positive and small.
    assert 0.0 < g["zetaMean"] < 0.1, g["zetaMean"]
    # T2 follows T1 z2/z1; the mesh carries T1/r_b1.
    t1 = own_pair.OPERATION["T1"]
    assert result["T2"][-1] == t1 * p["z2"] / p["z1"]
    t = result["time"]
    mesh_period = 2.0 * math.pi / (p["z1"] * own_pair.OPERATION["nominalSpeed"])
    tail = t >= t[-1] - 20.0 * mesh_period
    rb1 = p["z1"] * p["module"] * math.cos(p["pressureAngle"]) / 2.0
    mean_force = float(np.mean(result["meshForce"][tail]))
    assert abs(mean_force / (t1 / rb1) - 1.0) < 0.02, (mean_force, t1 / rb1)
    assert all(np.all(np.isfinite(result[n])) for n in result.dtype.names)
