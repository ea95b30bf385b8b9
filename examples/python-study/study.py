#!/usr/bin/env python3
"""Parameter study of the rotating drum (Schmelzle et al. 2018, sec. 4.1, Figs. 11-12) driven
through the LAMMPS Python module.

The drum is filled once, dry (in.drum_fill, write_data); every case reads the settled bed
(in.drum_case), puts 5 wt.% water on the filler, turns the drum and is run in chunks from
Python, which reads the computes after every chunk:

  a_j    occupancy rate of the additive  (compute liquid/occupancy, global scalar)
  y_w,j  transferred water fraction      (compute liquid/fraction, global scalar)
  X_w,j  mean loading of the additive    (compute liquid/atom column 2, per-atom array, numpy)
  budget liquid on particles, bridges, walls, total (compute liquid/budget, global vector)

Cases: an N' sweep (--npoints, at the first of --angles) and a contact-angle sweep of the
additive (--angles, at --angle-npoints). Each case runs in its own process (--jobs in
parallel). Output in --out: drum.data (the fill), case.<name>.csv and log.<name>, summary.json,
study.a_j.png, study.y_w.png (the N' sweep) and study.angles.png (the angle sweep).

Environment: PYTHONPATH=<lammps>/python, LD_LIBRARY_PATH=<build> (liblammps.so).

  python3 study.py                 # defaults for one machine: 0.1 s of rotation, 6 cases
  python3 study.py --quick         # a few hundred steps on a small bed (smoke test)
  python3 study.py --trot 0.3 --npoints 1,75,151,301 --angles 60 --jobs 2
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time as walltime

HERE = os.path.dirname(os.path.abspath(__file__))
DT = 2.0e-6
FIELDS = ["step", "time", "a_j", "y_w", "X_j", "wet_j", "bridges", "particles", "in_bridges",
          "on_walls", "total", "ke"]


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true",
                   help="small bed (300 + 300), 0.06 s dry fill, 300 steps per case, N' = 1 and 75")
    p.add_argument("--out", default=os.path.join(HERE, "out"), help="output folder")
    p.add_argument("--npoints", default="1,75,151,301", help="N' of the N' sweep")
    p.add_argument("--angles", default="60,30,45",
                   help="additive contact angles [deg]; the first is used in the N' sweep")
    p.add_argument("--angle-npoints", type=int, default=151, help="N' of the angle sweep")
    p.add_argument("--trot", type=float, default=0.1, help="rotation time per case [s]")
    p.add_argument("--tfill", type=float, default=0.08, help="settling time of the fill [s]")
    p.add_argument("--nfiller", type=int, default=1000)
    p.add_argument("--nadditive", type=int, default=1000)
    p.add_argument("--every", type=int, default=500, help="steps between samples")
    p.add_argument("--wall", choices=["dry", "liquid"], default="dry",
                   help="dry drum wall (as examples/drum) or wall/gran/region/liquid")
    p.add_argument("--jobs", type=int, default=2, help="cases run at the same time")
    p.add_argument("--refill", action="store_true", help="fill again even if drum.data exists")
    p.add_argument("--reuse", action="store_true",
                   help="do not rerun cases whose case.<name>.csv already reaches --trot "
                        "(same fill; a longer case is cut at --trot); only plot them")
    p.add_argument("--rupture", default="exact",
                   help="rupture rule of the pair style (exact needs theta_j below ~70 deg: "
                        "the Young-Laplace tables fail at 75 and 90 deg; use mikami there)")
    p.add_argument("--case", help=argparse.SUPPRESS)   # internal: run one case NAME:N':ANGLE
    args = p.parse_args(argv)
    if args.quick:
        args.nfiller = args.nadditive = 300
        args.tfill = 0.06
        args.trot = 300 * DT
        args.every = 50
        args.npoints = "1,75"
        args.angles = "60"
        args.angle_npoints = 75
    args.npoints = [int(v) for v in args.npoints.split(",") if v]
    args.angles = [float(v) for v in args.angles.split(",") if v]
    return args


def new_lammps(logfile, variables):
    from lammps import lammps
    cmd = ["-log", logfile, "-screen", "none", "-nocite"]
    for name, value in variables.items():
        cmd += ["-var", name, str(value)]
    return lammps(cmdargs=cmd)


def fill(args):
    """Dry fill once; reused while the fill parameters are unchanged."""
    data = os.path.join(args.out, "drum.data")
    stamp = os.path.join(args.out, "drum.data.json")
    key = {"nfiller": args.nfiller, "nadditive": args.nadditive, "tfill": args.tfill}
    if not args.refill and os.path.exists(data) and os.path.exists(stamp):
        with open(stamp) as handle:
            if json.load(handle) == key:
                print("fill: reusing", data)
                return data
    start = walltime.time()
    lmp = new_lammps(os.path.join(args.out, "log.fill"),
                     {"nfiller": args.nfiller, "nadditive": args.nadditive,
                      "tfill": args.tfill, "data": data})
    lmp.file(os.path.join(HERE, "in.drum_fill"))
    lmp.close()
    with open(stamp, "w") as handle:
        json.dump(key, handle)
    print("fill: %d + %d particles, %.3g s settled, %.0f s wall time -> %s"
          % (args.nfiller, args.nadditive, args.tfill, walltime.time() - start, data))
    return data


def sample(lmp, np_mod):
    from lammps import LMP_STYLE_ATOM, LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY, LMP_TYPE_SCALAR, \
        LMP_TYPE_VECTOR
    row = {"step": lmp.get_thermo("step"), "time": lmp.extract_variable("time")}
    row["a_j"] = lmp.extract_compute("occupancy", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR)
    row["y_w"] = lmp.extract_compute("transferred", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR)
    budget = lmp.numpy.extract_compute("budget", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR)
    row["particles"], row["in_bridges"], row["on_walls"], row["total"] = [float(v) for v in
                                                                          budget[:4]]
    bridges = lmp.numpy.extract_compute("bridges", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR)
    row["bridges"] = float(bridges[0])
    # per-atom loading of the additive (serial: all atoms are local)
    liq = lmp.numpy.extract_compute("liq", LMP_STYLE_ATOM, LMP_TYPE_ARRAY)
    nlocal = lmp.extract_global("nlocal")
    types = lmp.numpy.extract_atom("type")[:nlocal]
    loading = liq[:nlocal, 1][types == 2]
    row["X_j"] = float(np_mod.mean(loading))
    row["wet_j"] = float(np_mod.mean(loading > 0.0))
    row["ke"] = lmp.get_thermo("ke")
    return row


def run_case(args, spec):
    import numpy as np
    name, npoints, angle = spec.split(":")
    data = os.path.join(args.out, "drum.data")
    lmp = new_lammps(os.path.join(args.out, "log.%s" % name),
                     {"npoints": npoints, "theta_j": angle, "data": data, "wall": args.wall,
                      "rupture": args.rupture})
    lmp.file(os.path.join(HERE, "in.drum_case"))
    nsteps = int(round(args.trot / DT))
    # the table grows row by row, so that a long case can be looked at while it runs
    path = os.path.join(args.out, "case.%s.csv" % name)
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(FIELDS)

        def record():
            row = sample(lmp, np)
            writer.writerow([repr(row[f]) for f in FIELDS])
            handle.flush()

        lmp.command("run 0 post no")
        record()
        done = 0
        start = walltime.time()
        while done < nsteps:
            chunk = min(args.every, nsteps - done)
            lmp.command("run %d pre no post no" % chunk)
            done += chunk
            record()
    lmp.close()
    print("case %s: N' = %s, theta_j = %s deg, %d steps (%.3g s), %.0f s wall time"
          % (name, npoints, angle, nsteps, nsteps * DT, walltime.time() - start))


def read_case(path, tmax=None):
    with open(path) as handle:
        reader = csv.reader(handle)
        header = next(reader)
        rows = [[float(v) for v in line] for line in reader]
    if tmax is not None:
        rows = [row for row in rows if row[1] < tmax + 0.5 * DT]
    return {name: [row[i] for row in rows] for i, name in enumerate(header)}


def case_list(args):
    cases = []
    theta0 = args.angles[0]
    for n in args.npoints:
        cases.append(("n%d_a%g" % (n, theta0), n, theta0))
    for theta in args.angles[1:]:
        cases.append(("n%d_a%g" % (args.angle_npoints, theta), args.angle_npoints, theta))
    return cases


def label(n, theta):
    return ("film (N' = 1)" if n == 1 else "N' = %d" % n) + r", $\theta_j$ = %g$^\circ$" % theta


def plot(args, cases, results):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    theta0 = args.angles[0]
    sweep = [c for c in cases if c[2] == theta0]
    files = []
    for key, ylabel, title, png in [
            ("a_j", "occupancy rate $a_j$ [%]", "additive occupancy rate (cf. paper Fig. 11)",
             "study.a_j.png"),
            ("y_w", "transferred water fraction $y_{w,j}$ [%]",
             "water on the additive (cf. paper Fig. 12)", "study.y_w.png")]:
        fig, ax = plt.subplots(figsize=(6.4, 4.4))
        for name, n, theta in sweep:
            r = results[name]
            tmax = args.trot
            ax.plot([t / tmax for t in r["time"]], [100 * v for v in r[key]],
                    label=label(n, theta))
        ax.set_xlabel(r"$t_M / t_\mathrm{max}$  ($t_\mathrm{max}$ = %.3g s of rotation)"
                      % (args.trot))
        ax.set_ylabel(ylabel)
        ax.set_title(title, fontsize=10)
        ax.set_xlim(0, 1)
        ax.legend(fontsize=8)
        fig.tight_layout()
        files.append(os.path.join(args.out, png))
        fig.savefig(files[-1], dpi=110)
        plt.close(fig)
    angle_cases = [c for c in cases if c[1] == args.angle_npoints]
    if len({c[2] for c in angle_cases}) > 1:
        fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
        for name, n, theta in sorted(angle_cases, key=lambda c: c[2]):
            r = results[name]
            tmax = args.trot
            x = [t / tmax for t in r["time"]]
            axes[0].plot(x, [100 * v for v in r["a_j"]], label=label(n, theta))
            axes[1].plot(x, [100 * v for v in r["y_w"]], label=label(n, theta))
        axes[0].set_ylabel("occupancy rate $a_j$ [%]")
        axes[1].set_ylabel("transferred water fraction $y_{w,j}$ [%]")
        for ax in axes:
            ax.set_xlabel(r"$t_M / t_\mathrm{max}$  ($t_\mathrm{max}$ = %.3g s)" % args.trot)
            ax.set_xlim(0, 1)
            ax.legend(fontsize=8)
        fig.suptitle("contact angle of the additive", fontsize=10)
        fig.tight_layout()
        files.append(os.path.join(args.out, "study.angles.png"))
        fig.savefig(files[-1], dpi=110)
        plt.close(fig)
    return files


def main():
    args = parse_args()
    os.makedirs(args.out, exist_ok=True)
    if args.case:
        run_case(args, args.case)
        return
    fill(args)
    cases = case_list(args)
    forwarded = [a for a in sys.argv[1:]]
    pending = list(cases)
    if args.reuse:
        def done(name):
            path = os.path.join(args.out, "case.%s.csv" % name)
            if not os.path.exists(path) or os.path.getmtime(path) < os.path.getmtime(
                    os.path.join(args.out, "drum.data")):
                return False
            return read_case(path)["time"][-1] > args.trot - 0.5 * DT
        pending = [c for c in cases if not done(c[0])]
        print("reuse: %d of %d cases already reach --trot" % (len(cases) - len(pending), len(cases)))
    procs = []
    failed = []
    while pending or procs:
        while pending and len(procs) < max(1, args.jobs):
            name, n, theta = pending.pop(0)
            cmd = [sys.executable, os.path.abspath(__file__)] + forwarded + \
                ["--case", "%s:%d:%g" % (name, n, theta)]
            procs.append((name, subprocess.Popen(cmd)))
        for entry in list(procs):
            if entry[1].poll() is not None:
                procs.remove(entry)
                if entry[1].returncode != 0:
                    failed.append(entry[0])
        walltime.sleep(0.2)
    if failed:
        raise SystemExit("cases failed: %s (see log.<case> in %s)" % (", ".join(failed), args.out))
    # all cases are compared at the same times: a reused longer case is cut at --trot
    results = {name: read_case(os.path.join(args.out, "case.%s.csv" % name), args.trot)
               for name, _, _ in cases}
    summary = {"trot": args.trot, "tfill": args.tfill, "nfiller": args.nfiller,
               "nadditive": args.nadditive, "wall": args.wall, "cases": {}}
    for name, n, theta in cases:
        r = results[name]
        total0 = r["total"][0]
        drift = max(abs(v - total0) for v in r["total"]) / total0
        summary["cases"][name] = {
            "npoints": n, "theta_j": theta, "time": r["time"][-1], "steps": r["step"][-1],
            "a_j": r["a_j"][-1], "y_w": r["y_w"][-1], "X_j": r["X_j"][-1],
            "wet_j": r["wet_j"][-1], "budget_rel_drift": drift}
        print("%-12s t = %.4g s  a_j = %6.2f %%  y_w,j = %6.3f %%  X_w,j = %.4g %%  "
              "budget drift %.1e" % (name, r["time"][-1], 100 * r["a_j"][-1],
                                     100 * r["y_w"][-1], 100 * r["X_j"][-1], drift))
    summary["figures"] = [os.path.basename(f) for f in plot(args, cases, results)]
    with open(os.path.join(args.out, "summary.json"), "w") as handle:
        json.dump(summary, handle, indent=1)
    print("study: figures", ", ".join(summary["figures"]), "and summary.json in", args.out)


if __name__ == "__main__":
    main()
