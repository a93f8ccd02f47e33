"""A run-up of gearpair.fmu in fmpy: the EHL damping follows the operating point.

One FMU instance (fmpy's FMU2Slave) runs the LK2011 example pair from
500 to 4000 rpm, twice:
  map     the EHL operating map over the run's range, set explicitly
          (speedMin = the start speed, speedMax = 1.25 x the end speed, 50-450 N m,
          25-75 degC; the range derived from the start point, 0.25-2 x
          nominalSpeed, would not reach the end speed): the damping follows
          omega1, T1 and oilTemperature at run time;
  frozen  the map's range collapsed to the start values (speedMin =
          speedMax = nominalSpeed, torqueMin = torqueMax = T1,
          oilTemperatureMin = oilTemperatureMax = oilTemperature): the
          single-point table of the start, 500 rpm, kept for the whole run
          (the FMU logs one excursion in logOperatingMap and runs on).

The drive (stated choices, the defaults of the options below):
  - driveMode 1, the speed-held drive (f_d = 20 Hz, zeta_d = 1/sqrt 2),
    its input referenceSpeed held at --from-rpm for --hold seconds, ramped
    linearly to --to-rpm over --ramp-time seconds, and held there for
    --hold seconds;
  - T1, the drive's feed-forward, on an electric motor's full-load curve
    in the reference speed: --torque N m (300, the LK2011 baseline) up to
    --base-rpm (2000), constant power above (150 N m at 4000 rpm);
    T2 = T1 z2/z1, the balanced load, so the drive supplies only the
    accelerating torque;
  - oil at --oil-temp degC (50), the oilTemperature input held;
  - dampingModel 2 (EHL full, LK2011 eq. 10), dampingLoad 0 (quasi-static
    pair loads, as LK2011);
  - zetaAdditional = --zeta-additional (0.02): the bearings and the
    structure that the film does not cover. With the film alone the pair
    rattles from ~900 rpm on (docs/frequency_response.md); 0.02 is below
    the classical total of 0.05 (Kahraman and Singh 1990, the default
    experiment's zetaConstant), so the film's own share (up to 1.3e-3) is
    not hidden in the response.

The inputs are set at every communication point (--interval, default
2.5e-6 s: 120 points per mesh period at 4000 rpm; the film's zeta(t) has a
narrow peak at the end of single-pair contact, about 5% of the mesh cycle
and 26 times its mean at 4000 rpm, which 1e-5 s would sample 15% low) and
held over the step. Run time: about 1 min (51-76 s wall, 27-30 s CPU, 280 MB
on the shared 2-core machine).

The zeta output is the film's zeta(t) plus zetaAdditional; the plot and the
CSV show the film's part, zeta - zetaAdditional, and its cycle mean: the
moving mean over one mesh period, the window over which the pinion turns by
2 pi / z1 (= 2 pi / (z1 omega1) in time at a steady speed). With --study
PATH (default target/release/gearpair when it exists) `gearpair study
--model full` gives the direct pass's zeta mean at the --study-rpm speeds
(at the run's speed and torque there), drawn as markers and printed beside
the run's cycle means (over --figure-cycles mesh periods).

Writes
  out/run_up.csv   one row per case and mesh cycle (cycle means, ranges)
  docs/run_up.png  zeta, dte and meshForce against the pinion speed

usage: python examples/run_up.py [--fmu PATH] [--out-dir DIR] [--png PATH]
           [--ramp-time S] [--zeta-additional Z] [--interval S] ...
"""

import argparse
import csv
import json
import math
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time as wallclock

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]

#: Outputs recorded at every communication point.
RECORDED = ["omega1", "phi1", "zeta", "dte", "meshForce"]


def rpm(omega):
    """rad/s -> rpm."""
    return np.asarray(omega) * 30.0 / math.pi


def rad_s(n_rpm):
    """rpm -> rad/s."""
    return n_rpm * math.pi / 30.0


class Schedule:
    """The drive's inputs against time: a hold at the start speed, a linear
    ramp of the reference speed, a hold at the end speed; T1 follows a
    motor's full-load curve in the reference speed: `torque` up to
    `base_rpm`, constant power above (T1 = torque base_rpm / n)."""

    def __init__(self, from_rpm, to_rpm, torque, base_rpm, ramp_time, hold=0.0):
        self.w0, self.w1 = rad_s(from_rpm), rad_s(to_rpm)
        self.torque_max, self.w_base = torque, rad_s(base_rpm)
        self.ramp_time, self.hold = ramp_time, hold
        self.stop_time = ramp_time + 2.0 * hold

    def reference_speed(self, t):
        fraction = min(max((t - self.hold) / self.ramp_time, 0.0), 1.0)
        return self.w0 + (self.w1 - self.w0) * fraction

    def torque_at_speed(self, omega):
        """T1 [N m] at the reference speed `omega` [rad/s]."""
        return self.torque_max * min(1.0, self.w_base / omega)

    def torque(self, t):
        return self.torque_at_speed(self.reference_speed(t))


def run_up(fmu_path, schedule, frozen, zeta_additional, oil_temp_c=50.0, interval=2.5e-6,
           model_description=None, unzipdir=None):
    """Runs one FMU instance through `schedule` and returns its record.

    The record: numpy arrays of `RECORDED` plus `time`, `referenceSpeed`
    and `T1` at every communication point (the start included), the
    logOperatingMap messages (`log`), zetaAdditional, z1 and the wall time.
    """
    from fmpy import read_model_description, extract
    from fmpy.fmi2 import FMU2Slave

    md = model_description or read_model_description(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    start = {v.name: v.start for v in md.modelVariables}
    own_dir = unzipdir is None
    if own_dir:
        unzipdir = tempfile.mkdtemp(prefix="gearpair-run-up-")
        extract(fmu_path, unzipdir)
    log = []
    callbacks = _logging_callbacks(log)
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="run-up")
    t_wall = wallclock.perf_counter()
    try:
        # loggingOn: logOperatingMap is information, sent only when the host
        # turns logging on (docs/fmu.md, "Logger").
        s.instantiate(callbacks=callbacks, loggingOn=True)
        s.setupExperiment(startTime=0.0)
        s.setInteger([vr["dampingModel"], vr["driveMode"], vr["dampingLoad"]], [2, 1, 0])
        w0, t1 = schedule.reference_speed(0.0), schedule.torque(0.0)
        ratio = float(start["z2"]) / float(start["z1"])
        oil = oil_temp_c + 273.15
        reals = {"nominalSpeed": w0, "referenceSpeed": w0, "T1": t1, "T2": t1 * ratio,
                 "oilTemperature": oil, "zetaAdditional": zeta_additional}
        if frozen:
            reals.update(speedMin=w0, speedMax=w0, torqueMin=t1, torqueMax=t1,
                         oilTemperatureMin=oil, oilTemperatureMax=oil)
        else:
            w_end = schedule.reference_speed(schedule.stop_time)
            # 1.25 x the end speed: room for the speed-held drive's overshoot.
            reals.update(speedMin=min(w0, w_end), speedMax=1.25 * max(w0, w_end), torqueMin=50.0,
                         torqueMax=450.0, oilTemperatureMin=298.15, oilTemperatureMax=348.15)
        s.setReal([vr[k] for k in reals], list(reals.values()))
        s.enterInitializationMode()
        s.exitInitializationMode()
        z1 = s.getInteger([vr["z1"]])[0]
        steps = int(round(schedule.stop_time / interval))
        out_refs = [vr[n] for n in RECORDED]
        in_refs = [vr["referenceSpeed"], vr["T1"], vr["T2"]]
        contact_ref = [vr["contactState"]]
        rows = np.empty((steps + 1, len(RECORDED)))
        inputs = np.empty((steps + 1, 2))
        contact = np.empty(steps + 1, dtype=int)
        rows[0] = s.getReal(out_refs)
        contact[0] = s.getInteger(contact_ref)[0]
        inputs[0] = (w0, t1)
        for n in range(steps):
            t = n * interval
            w, tq = schedule.reference_speed(t), schedule.torque(t)
            s.setReal(in_refs, [w, tq, tq * ratio])
            s.doStep(currentCommunicationPoint=t, communicationStepSize=interval)
            rows[n + 1] = s.getReal(out_refs)
            contact[n + 1] = s.getInteger(contact_ref)[0]
            inputs[n + 1] = (w, tq)
        s.terminate()
    finally:
        s.freeInstance()
        if own_dir:
            shutil.rmtree(unzipdir, ignore_errors=True)
    rec = {name: rows[:, k] for k, name in enumerate(RECORDED)}
    rec["time"] = np.arange(steps + 1) * interval
    rec["referenceSpeed"], rec["T1"] = inputs[:, 0], inputs[:, 1]
    rec["contactState"] = contact
    rec.update(log=[m for m in log if m[1] == "logOperatingMap"], zeta_additional=zeta_additional,
               z1=int(z1), wall_time=wallclock.perf_counter() - t_wall, frozen=frozen)
    return rec


def _logging_callbacks(log):
    """fmi2CallbackFunctions whose logger appends (status, category,
    message) to `log` (fmpy's logger proxy formats the variadic arguments)."""
    from ctypes import byref
    from fmpy import calloc, free
    from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                           fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
    from fmpy.logging import addLoggerProxy

    def logger(component_environment, instance_name, status, category, message):
        log.append((status, category.decode(), message.decode()))

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(logger)
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(byref(callbacks))
    return callbacks


def cycle_mean(time, phi1, value, z1, cycles=1):
    """Moving mean of `value` over `cycles` mesh periods: over the window in
    which the pinion turned by cycles 2 pi / z1 up to each sample
    (trapezoidal integral of the samples; NaN until the window is full).
    """
    integral = np.concatenate(([0.0], np.cumsum(0.5 * (value[1:] + value[:-1]) * np.diff(time))))
    start_phi = phi1 - cycles * 2.0 * math.pi / z1
    valid = start_phi >= phi1[0]
    t0 = np.interp(start_phi, phi1, time)
    i0 = np.interp(start_phi, phi1, integral)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = (integral - i0) / (time - t0)
    mean[~valid] = np.nan
    return mean


def film_zeta(rec):
    """The film's zeta(t): the zeta output less zetaAdditional."""
    return rec["zeta"] - rec["zeta_additional"]


def cycle_index_at_speed(rec, target_rpm, schedule):
    """Index of the sample at which the run is at `target_rpm`: the end of
    the first hold for the start speed, the last sample for the end speed,
    else the first sample at which the cycle-mean pinion speed reaches it.
    """
    if target_rpm <= rpm(schedule.w0) + 1e-9:
        return int(np.searchsorted(rec["time"], schedule.hold - 1e-12))
    if target_rpm >= rpm(schedule.w1) - 1e-9:
        return len(rec["time"]) - 1
    w = rpm(cycle_mean(rec["time"], rec["phi1"], rec["omega1"], rec["z1"]))
    hit = np.nonzero(w >= target_rpm)[0]
    return int(hit[0]) if len(hit) else len(w) - 1


def cycle_figures(rec, schedule, target_rpm, cycles=1):
    """(mean speed [rpm], T1 [N m], film zeta mean) of `rec` over the
    `cycles` mesh periods up to the sample at `target_rpm`
    (`cycle_index_at_speed`)."""
    i = cycle_index_at_speed(rec, target_rpm, schedule)
    t, phi, z1 = rec["time"], rec["phi1"], rec["z1"]
    w = rpm(cycle_mean(t, phi, rec["omega1"], z1, cycles)[i])
    tq = cycle_mean(t, phi, rec["T1"], z1, cycles)[i]
    return w, tq, cycle_mean(t, phi, film_zeta(rec), z1, cycles)[i]


def study_zeta_mean(gearpair, speed_rpm, torque, oil_temp_c):
    """zeta mean of `gearpair study --model full` (a direct tooth pass)."""
    r = subprocess.run([str(gearpair), "study", "--speed-rpm", repr(float(speed_rpm)),
                        "--torque", repr(float(torque)), "--oil-temp", repr(float(oil_temp_c)),
                        "--model", "full", "--json"], capture_output=True, text=True, check=True)
    return json.loads(r.stdout)["zeta"]["mean"]


def per_cycle(rec):
    """One row per mesh cycle: the samples between successive multiples of
    2 pi / z1 of phi1. Returns a dict of arrays."""
    pitch = 2.0 * math.pi / rec["z1"]
    cycle = np.floor((rec["phi1"] - rec["phi1"][0]) / pitch).astype(int)
    edges = np.nonzero(np.diff(cycle))[0] + 1
    bounds = np.concatenate(([0], edges, [len(cycle)]))
    zf = film_zeta(rec)
    cols = {k: [] for k in ["t_start", "t_end", "speed_rpm", "reference_rpm", "T1_Nm",
                            "zeta_film_mean", "zeta_film_min", "zeta_film_max",
                            "dte_min_um", "dte_max_um", "meshForce_min_N", "meshForce_max_N",
                            "apart_fraction"]}
    t = rec["time"]
    for a, b in zip(bounds[1:-2], bounds[2:-1]):  # whole cycles only
        sl = slice(a, b + 1)
        dt = t[b] - t[a]
        if dt <= 0:
            continue
        cols["t_start"].append(t[a])
        cols["t_end"].append(t[b])
        cols["speed_rpm"].append(rpm((rec["phi1"][b] - rec["phi1"][a]) / dt))
        cols["reference_rpm"].append(rpm(np.mean(rec["referenceSpeed"][sl])))
        cols["T1_Nm"].append(np.mean(rec["T1"][sl]))
        cols["zeta_film_mean"].append(np.trapezoid(zf[sl], t[sl]) / dt)
        cols["zeta_film_min"].append(zf[sl].min())
        cols["zeta_film_max"].append(zf[sl].max())
        cols["dte_min_um"].append(rec["dte"][sl].min() * 1e6)
        cols["dte_max_um"].append(rec["dte"][sl].max() * 1e6)
        cols["meshForce_min_N"].append(rec["meshForce"][sl].min())
        cols["meshForce_max_N"].append(rec["meshForce"][sl].max())
        cols["apart_fraction"].append(np.mean(rec["contactState"][sl] != 1))
    return {k: np.asarray(v) for k, v in cols.items()}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    p.add_argument("--fmu", default=str(target / "fmu" / "gearpair.fmu"))
    p.add_argument("--out-dir", default=str(ROOT / "out"))
    p.add_argument("--png", default=str(ROOT / "docs" / "run_up.png"))
    p.add_argument("--from-rpm", type=float, default=500.0)
    p.add_argument("--to-rpm", type=float, default=4000.0)
    p.add_argument("--ramp-time", type=float, default=2.0, help="[s], default 2")
    p.add_argument("--hold", type=float, default=0.05,
                   help="[s] at the start and the end speed, default 0.05")
    p.add_argument("--torque", type=float, default=300.0,
                   help="T1 up to --base-rpm [N m], default 300 (the LK2011 baseline)")
    p.add_argument("--base-rpm", type=float, default=2000.0,
                   help="constant power above this speed, default 2000")
    p.add_argument("--oil-temp", type=float, default=50.0, help="[degC], default 50")
    p.add_argument("--zeta-additional", type=float, default=0.02, help="default 0.02")
    p.add_argument("--interval", type=float, default=2.5e-6,
                   help="communication step [s], default 2.5e-6 (120 points per mesh period at 4000 rpm)")
    p.add_argument("--study", default=str(target / "release" / "gearpair"),
                   help="gearpair binary for the direct-pass markers ('' for none)")
    p.add_argument("--study-rpm", default="500,1000,2000,3000,4000")
    p.add_argument("--figure-cycles", type=int, default=10,
                   help="mesh periods of the printed means, default 10")
    args = p.parse_args(argv)

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sched = Schedule(args.from_rpm, args.to_rpm, args.torque, args.base_rpm, args.ramp_time, args.hold)
    recs = {}
    for case in ("map", "frozen"):
        recs[case] = run_up(args.fmu, sched, case == "frozen", args.zeta_additional, args.oil_temp,
                            args.interval)
        r = recs[case]
        print(f"{case}: {len(r['time'])} communication points, {r['wall_time']:.1f} s wall; "
              f"logOperatingMap: {len(r['log'])} message(s)")
        for m in r["log"] if len(r["log"]) <= 3 else r["log"][:2] + r["log"][-1:]:
            print(f"  {m[2]}")
    cycles = {case: per_cycle(r) for case, r in recs.items()}

    out = pathlib.Path(args.out_dir)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "run_up.csv", "w", newline="") as f:
        w = csv.writer(f)
        names = list(cycles["map"].keys())
        w.writerow(["case"] + names)
        for case, c in cycles.items():
            for i in range(len(c["t_start"])):
                w.writerow([case] + [repr(float(c[n][i])) for n in names])

    # The figures of docs/operating_map.md: the cycle means at the study speeds, with
    # `gearpair study` at the run's cycle-mean speed and torque there.
    gearpair = pathlib.Path(args.study) if args.study else None
    have_study = bool(gearpair and gearpair.is_file())
    study = {}
    print("speed [rpm]  T1 [N m]  film zeta cycle mean: map / frozen / gearpair study (map/study - 1)")
    for n in [float(x) for x in args.study_rpm.split(",")]:
        w, tq, z_map = cycle_figures(recs["map"], sched, n, args.figure_cycles)
        z_frozen = cycle_figures(recs["frozen"], sched, n, args.figure_cycles)[2]
        st = study_zeta_mean(gearpair, w, tq, args.oil_temp) if have_study else float("nan")
        study[w] = st
        print(f"{w:11.1f}  {tq:8.1f}  {z_map:.4e} / {z_frozen:.4e} / {st:.4e} ({z_map / st - 1:+.2%})")

    print("speeds [rpm]   peak meshForce [kN] map / frozen   teeth apart (share of time) map / frozen")
    for lo in np.arange(args.from_rpm, args.to_rpm, 250.0):
        row = []
        for case in ("map", "frozen"):
            c = cycles[case]
            m = (c["speed_rpm"] >= lo) & (c["speed_rpm"] < lo + 250.0)
            row.append((c["meshForce_max_N"][m].max() * 1e-3, np.mean(c["apart_fraction"][m])) if m.any()
                       else (float("nan"), float("nan")))
        print(f"{lo:5.0f}-{lo + 250:5.0f}   {row[0][0]:6.2f} / {row[1][0]:6.2f}"
              f"                  {row[0][1]:.3f} / {row[1][1]:.3f}")

    fig, axes = plt.subplots(4, 1, sharex=True, figsize=(9, 11),
                             gridspec_kw={"height_ratios": [1, 2, 1.5, 1.5]})
    colors = {"map": "tab:blue", "frozen": "tab:red"}
    labels = {"map": "map (follows the operating point)", "frozen": "frozen single-point table (500 rpm)"}
    r = recs["map"]
    ax = axes[0]
    ax.plot(rpm(r["referenceSpeed"]), r["time"], color="0.3", label="time [s]")
    ax.set_ylabel("time [s]")
    ax2 = ax.twinx()
    ax2.plot(rpm(r["referenceSpeed"]), r["T1"], color="tab:green", label="T1 [N m]")
    ax2.set_ylabel("T1 = T2 [N m]", color="tab:green")
    ax.set_title("drive: referenceSpeed ramp (time, left) and T1 (right)", fontsize=9)
    for case, c in cycles.items():
        speed = c["speed_rpm"]
        band = dict(color=colors[case], alpha=0.25, lw=0, step=None)
        # The film's zeta is 0 while the teeth are apart: the band reaches the axis.
        axes[1].fill_between(speed, np.maximum(c["zeta_film_min"], 1e-6), c["zeta_film_max"], **band)
        axes[1].plot(speed, c["zeta_film_mean"], color=colors[case], lw=1.4,
                     label=f"{labels[case]}: cycle mean")
        axes[2].fill_between(speed, c["dte_min_um"], c["dte_max_um"], label=labels[case], **band)
        axes[3].fill_between(speed, c["meshForce_min_N"] * 1e-3, c["meshForce_max_N"] * 1e-3,
                             label=labels[case], **band)
    if have_study:
        axes[1].plot(list(study.keys()), list(study.values()), "ko", ms=5,
                     label="gearpair study --model full (direct pass)")
    axes[1].set_yscale("log")
    axes[1].set_ylim(2e-5, 5e-2)
    axes[1].set_ylabel("film zeta [-] (zeta - zetaAdditional)\nband: range in each mesh cycle")
    axes[1].legend(fontsize=8, loc="upper right")
    axes[2].set_ylabel("dte [um]\n(range in each mesh cycle)")
    axes[3].set_ylabel("meshForce [kN]\n(range in each mesh cycle)")
    axes[3].set_xlabel("pinion speed omega1 [rpm]")
    for ax in axes[1:]:
        ax.grid(True, alpha=0.3)
    axes[2].legend(fontsize=8, loc="upper right")
    fig.suptitle(f"gearpair run-up {args.from_rpm:.0f} -> {args.to_rpm:.0f} rpm in {args.ramp_time:g} s, "
                 f"T1 {args.torque:.0f} N m to {args.base_rpm:.0f} rpm, then constant power, oil {args.oil_temp:.0f} degC,\n"
                 f"dampingModel 2 (EHL full) + zetaAdditional {args.zeta_additional:g}", fontsize=10)
    fig.tight_layout()
    png = pathlib.Path(args.png)
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=110)
    finite = all(np.all(np.isfinite(rc[n])) for rc in recs.values() for n in RECORDED)
    print(f"wrote {out / 'run_up.csv'} and {png}; outputs finite: {finite}")
    return 0 if finite else 1


if __name__ == "__main__":
    sys.exit(main())
