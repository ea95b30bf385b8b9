#!/usr/bin/env python3
"""Side-by-side benchmarks of pair_style granular/liquid (issue 8).

One invocation runs, on the same machine and with interleaved repetitions
(A, B, C, ..., A, B, C, ...), the variants

    dry      pair_style granular (same Hertz/Mindlin/SDS law), no liquid
    empty    pair_style granular/liquid, N' = 1, no liquid anywhere
    film     pair_style granular/liquid, N' = 1 (film model), 5 wt.% water on the filler
    visc     film with the viscous force of every bridge (viscosity 0.1 Pa s, min_gap 1 um)
    latN     pair_style granular/liquid, lattice with N' = N points on every particle

on the cases

    bed      settled wet bed of 2000 beads (filler r = 0.92 mm, additive r = 0.46 mm) on a wall
    drum     the rotating drum of examples/drum (2000 beads, dry steel wall)
    bed8k    the same bed with 8192 beads, on 1 and 2 MPI ranks

The settle phase of every case is run once (dry contact law) and cached in the work
directory as a data file. Each timed run reads it, puts the liquid on, runs a few untimed
warm-up steps (bridges form) and then the timed steps. Timings come from the LAMMPS log
("Loop time of ..." and the Pair/Neigh/Comm/Modify breakdown), memory from "Per MPI rank
memory allocation". Output: results JSON, a Markdown table and a plot.

Not a test: nothing here asserts a timing. See docs/performance.md.
"""
import argparse
import datetime
import json
import math
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
DECKS = os.path.join(HERE, "decks")

# variant name -> (style, npoints, wetting, liquid)
def variant_spec(name):
    if name == "dry":
        return {"style": "dry", "npoints": 1, "wetting": "film", "liquid": 0}
    if name == "empty":
        return {"style": "liquid", "npoints": 1, "wetting": "film", "liquid": 0}
    if name == "film":
        return {"style": "liquid", "npoints": 1, "wetting": "film", "liquid": 1}
    if name == "visc":
        return {"style": "liquid", "npoints": 1, "wetting": "film", "liquid": 1,
                "viscous": 0.1}
    match = re.fullmatch(r"lat(\d+)", name)
    if match and int(match.group(1)) > 1:
        return {"style": "liquid", "npoints": int(match.group(1)), "wetting": "lattice",
                "liquid": 1}
    raise ValueError("unknown variant %r (dry, empty, film, visc, latN)" % name)


ALL_VARIANTS = ["dry", "empty", "film", "visc", "lat75", "lat151", "lat301", "lat1001"]

# case parameters: full run and --quick smoke run
CASES = {
    "bed": {"deck": "in.bed", "settle": "in.bed_settle", "n": 10, "nsettle": 15000,
            "nwarm": 200, "nsteps": 3000, "variants": ALL_VARIANTS, "nprocs": [1]},
    "drum": {"deck": "in.drum", "settle": "in.drum_settle", "nfiller": 1000, "nadditive": 1000,
             "nsettle": 70000, "nwarm": 200, "nsteps": 3000, "variants": ALL_VARIANTS,
             "nprocs": [1]},
    "bed8k": {"deck": "in.bed", "settle": "in.bed_settle", "n": 16, "nsettle": 15000,
              "nwarm": 100, "nsteps": 1000, "variants": ["dry", "empty", "film", "lat151"],
              "nprocs": [1, 2]},
}
QUICK = {
    "bed": {"n": 4, "nsettle": 2000, "nwarm": 50, "nsteps": 300},
    "drum": {"nfiller": 100, "nadditive": 100, "nsettle": 3000, "nwarm": 50, "nsteps": 300},
    "bed8k": {"n": 5, "nsettle": 2000, "nwarm": 50, "nsteps": 300},
}

# targets of issues 8 and 17 (viscous): (label, case, numerator, denominator, limit, kind)
# kind "ratio": cost ratio <= limit; "speedup": t(1 rank) / t(2 ranks) >= limit
TARGETS = [
    ("film / dry (settled bed)", "bed", ("film", 1), ("dry", 1), 1.3, "ratio"),
    ("empty granular/liquid / dry (settled bed)", "bed", ("empty", 1), ("dry", 1), 1.05, "ratio"),
    ("lattice N'=151 / film (settled bed)", "bed", ("lat151", 1), ("film", 1), 1.5, "ratio"),
    ("lattice N'=1001 / film (settled bed)", "bed", ("lat1001", 1), ("film", 1), 3.0, "ratio"),
    ("viscous film / film (settled bed)", "bed", ("visc", 1), ("film", 1), 1.05, "ratio"),
    ("film / dry (drum)", "drum", ("film", 1), ("dry", 1), 1.3, "ratio"),
    ("empty granular/liquid / dry (drum)", "drum", ("empty", 1), ("dry", 1), 1.05, "ratio"),
    ("lattice N'=151 / film (drum)", "drum", ("lat151", 1), ("film", 1), 1.5, "ratio"),
    ("lattice N'=1001 / film (drum)", "drum", ("lat1001", 1), ("film", 1), 3.0, "ratio"),
    ("viscous film / film (drum)", "drum", ("visc", 1), ("film", 1), 1.05, "ratio"),
    ("2 ranks / 1 rank speed-up, film (8192 beads)", "bed8k", ("film", 2), ("film", 1), 1.7,
     "speedup"),
    ("2 ranks / 1 rank speed-up, dry (8192 beads)", "bed8k", ("dry", 2), ("dry", 1), 1.7,
     "speedup"),
    ("2 ranks / 1 rank speed-up, empty (8192 beads)", "bed8k", ("empty", 2), ("empty", 1), 1.7,
     "speedup"),
    ("empty granular/liquid / dry (8192 beads, 1 rank)", "bed8k", ("empty", 1), ("dry", 1), 1.05,
     "ratio"),
    ("empty granular/liquid / dry (8192 beads, 2 ranks)", "bed8k", ("empty", 2), ("dry", 2), 1.05,
     "ratio"),
    ("film / dry (8192 beads, 2 ranks)", "bed8k", ("film", 2), ("dry", 2), 1.3, "ratio"),
    ("2 ranks / 1 rank speed-up, N'=151 (8192 beads)", "bed8k", ("lat151", 2), ("lat151", 1),
     1.7, "speedup"),
]

LOOP_RE = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
MEM_RE = re.compile(r"Per MPI rank memory allocation \(min/avg/max\) = ([0-9.eE+-]+) \| "
                    r"([0-9.eE+-]+) \| ([0-9.eE+-]+) Mbytes")
SECTIONS = ("Pair", "Neigh", "Comm", "Output", "Modify", "Other")


# ------------------------------------------------------------------------------------------
# input generation

def write_bed_data(path, n, spacing=0.002, lift=0.001):
    """Interleaved lattices of filler (d = 1.84 mm) and additive (d = 0.92 mm) beads, as in
    tests/python/test_pair_conservation.py, lifted by `lift` above a wall at z = 0."""
    natoms = 2 * n ** 3
    lines = ["LAMMPS data file: bench bed (unsettled)", "", "%d atoms" % natoms,
             "2 atom types", "", "0 %.9g xlo xhi" % (n * spacing),
             "0 %.9g ylo yhi" % (n * spacing), "0 %.9g zlo zhi" % (n * spacing + 2 * lift),
             "", "Atoms # sphere", ""]
    atom_id = 0
    for kind, offset, diameter in ((1, 0.25, 0.00184), (2, 0.75, 0.00092)):
        for ix in range(n):
            for iy in range(n):
                for iz in range(n):
                    atom_id += 1
                    jitter = [0.00005 * math.sin(atom_id * f) for f in (1.1, 2.3, 3.7)]
                    pos = [spacing * (i + offset) + j for i, j in zip((ix, iy, iz), jitter)]
                    pos[2] += lift
                    lines.append("%d %d %g 2500 %.9g %.9g %.9g" % (atom_id, kind, diameter, *pos))
    with open(path, "w") as handle:
        handle.write("\n".join(lines) + "\n")


def dump_to_data(dump_path, data_path, box):
    """Settled positions (dump: id type diameter x y z) to a sphere data file, at rest."""
    with open(dump_path) as handle:
        lines = handle.read().splitlines()
    start = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
    atoms = [l.split() for l in lines[start:] if l.strip()]
    out = ["LAMMPS data file: bench settled", "", "%d atoms" % len(atoms), "2 atom types", "",
           "%.17g %.17g xlo xhi" % box[0], "%.17g %.17g ylo yhi" % box[1],
           "%.17g %.17g zlo zhi" % box[2], "", "Atoms # sphere", ""]
    for w in atoms:
        out.append("%s %s %s 2500 %s %s %s" % (w[0], w[1], w[2], w[3], w[4], w[5]))
    with open(data_path, "w") as handle:
        handle.write("\n".join(out) + "\n")
    return len(atoms)


def read_dump_box(dump_path):
    with open(dump_path) as handle:
        lines = handle.read().splitlines()
    k = next(k for k, l in enumerate(lines) if l.startswith("ITEM: BOX BOUNDS"))
    return [tuple(float(v) for v in lines[k + 1 + d].split()[:2]) for d in range(3)]


# ------------------------------------------------------------------------------------------
# running LAMMPS

def snapshot_binary(lmp, workdir, wait=600):
    """Copy lmp and its liblammps.so.0 into the work directory once they are stable (not
    being relinked: non-empty and unchanged for 10 s), so that a concurrent build in the
    build directory cannot swap the binary between the runs of one invocation."""
    libdir = os.path.dirname(lmp)
    files = [lmp] + [os.path.join(libdir, f) for f in ("liblammps.so.0",)
                     if os.path.exists(os.path.join(libdir, f))]
    t_end = time.time() + wait
    while True:
        stats = [os.stat(f) for f in files]
        if all(st.st_size > 0 for st in stats) and \
                all(time.time() - st.st_mtime > 10 for st in stats):
            break
        if time.time() > t_end:
            raise RuntimeError("%s is still being rebuilt after %d s" % (lmp, wait))
        print(" waiting for the build to finish relinking %s" % lmp, flush=True)
        time.sleep(10)
    bindir = os.path.join(workdir, "bin")
    os.makedirs(bindir, exist_ok=True)
    for f in files:
        shutil.copy2(f, os.path.join(bindir, os.path.basename(f)))
    after = [os.stat(f) for f in files]
    if any(a.st_mtime != b.st_mtime or a.st_size != b.st_size for a, b in zip(stats, after)):
        return snapshot_binary(lmp, workdir, wait)  # changed while copying: again
    return os.path.join(bindir, os.path.basename(lmp)), \
        {os.path.basename(f): datetime.datetime.fromtimestamp(
            st.st_mtime, datetime.timezone.utc).isoformat() for f, st in zip(files, stats)}


class Runner:
    def __init__(self, lmp, mpirun, workdir, verbose):
        self.lmp = lmp
        self.mpirun = mpirun
        self.workdir = workdir
        self.verbose = verbose
        self.env = dict(os.environ)
        self.env.update({"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
                         "OMPI_MCA_rmaps_base_oversubscribe": "1", "OMP_NUM_THREADS": "1"})
        libdir = os.path.dirname(os.path.abspath(lmp))
        self.env["LD_LIBRARY_PATH"] = libdir + ":" + self.env.get("LD_LIBRARY_PATH", "")

    def command(self, deck, nprocs, log, variables):
        cmd = [self.mpirun, "--oversubscribe", "--bind-to", "none", "-np", str(nprocs),
               self.lmp, "-in", os.path.join(DECKS, deck), "-log", log, "-screen", "none",
               "-nocite", "-var", "dir", DECKS]
        for key, value in variables.items():
            cmd += ["-var", key, str(value)]
        return cmd

    def run(self, deck, nprocs, name, variables, retries=3):
        log = os.path.join(self.workdir, name + ".log")
        cmd = self.command(deck, nprocs, log, variables)
        for attempt in range(retries):
            if self.verbose:
                print("   $", " ".join(cmd), flush=True)
            proc = subprocess.run(cmd, cwd=self.workdir, env=self.env, capture_output=True,
                                  text=True)
            if proc.returncode == 0 and os.path.exists(log):
                return log
            # the binary may be relinked by a concurrent build: wait and retry
            tail = open(log).read()[-2000:] if os.path.exists(log) else ""
            print("   run %s failed (attempt %d): %s\n%s" % (name, attempt + 1,
                  proc.stderr[-1000:], tail), file=sys.stderr, flush=True)
            time.sleep(5)
        raise RuntimeError("LAMMPS failed %d times: %s" % (retries, " ".join(cmd)))


def parse_log(path):
    """Last run of a log: loop time, procs, steps, atoms, breakdown (avg s), memory (MB)."""
    with open(path) as handle:
        text = handle.read()
    loops = list(LOOP_RE.finditer(text))
    if not loops:
        raise RuntimeError("no 'Loop time' line in %s" % path)
    last = loops[-1]
    result = {"loop_time": float(last.group(1)), "nprocs": int(last.group(2)),
              "steps": int(last.group(3)), "atoms": int(last.group(4))}
    mems = [m for m in MEM_RE.finditer(text) if m.start() < last.start()]
    if mems:
        result["memory_mb_per_rank"] = [float(mems[-1].group(k)) for k in (1, 2, 3)]
    breakdown = {}
    tail = text[last.end():]
    for line in tail.splitlines()[:30]:
        words = [w.strip() for w in line.split("|")]
        if len(words) >= 6 and words[0] in SECTIONS:
            try:
                breakdown[words[0]] = float(words[2])
            except ValueError:
                pass
    result["breakdown"] = breakdown
    # thermo of the timed run (bridges, events) if present
    thermo = []
    lines = text[:last.start()].splitlines()
    for k in range(len(lines) - 1, -1, -1):
        if lines[k].split()[:1] == ["Step"]:
            cols = lines[k].split()
            for row in lines[k + 1:]:
                w = row.split()
                if len(w) == len(cols):
                    try:
                        thermo.append(dict(zip(cols, (float(v) for v in w))))
                    except ValueError:
                        break
            break
    if len(thermo) >= 2:
        first, final = thermo[0], thermo[-1]
        if "c_ncontact" in final:
            result["contacts"] = 0.5 * final["c_ncontact"]
        if "c_pb[1]" in final:
            result["bridges"] = final["c_pb[1]"]
            result["formed"] = final["c_pb[3]"] - first["c_pb[3]"]
            result["ruptured"] = final["c_pb[4]"] - first["c_pb[4]"]
    return result


# ------------------------------------------------------------------------------------------

def settle(runner, case_name, cfg, quick):
    """Run the settle phase of a case once; return the cached settled data file."""
    if cfg["settle"] == "in.bed_settle":
        key = "bed_n%d_s%d" % (cfg["n"], cfg["nsettle"])
    else:
        key = "drum_%d_%d_s%d" % (cfg["nfiller"], cfg["nadditive"], cfg["nsettle"])
    data = os.path.join(runner.workdir, "settled_%s.data" % key)
    if os.path.exists(data):
        return data
    dump = os.path.join(runner.workdir, "settled_%s.dump" % key)
    print(" settling %s (%s, once; cached as %s)" % (case_name, key, data), flush=True)
    t0 = time.time()
    if cfg["settle"] == "in.bed_settle":
        initial = os.path.join(runner.workdir, "initial_%s.data" % key)
        write_bed_data(initial, cfg["n"])
        variables = {"data": initial, "nsettle": cfg["nsettle"], "out": dump}
    else:
        variables = {"nfiller": cfg["nfiller"], "nadditive": cfg["nadditive"],
                     "nsettle": cfg["nsettle"], "out": dump}
    nprocs = 2 if not quick else 1
    runner.run(cfg["settle"], nprocs, "settle_" + key, variables)
    box = read_dump_box(dump)
    tmp = data + ".tmp"
    dump_to_data(dump, tmp, box)
    os.replace(tmp, data)
    print("   settled in %.0f s" % (time.time() - t0), flush=True)
    return data


def summarize(values):
    values = sorted(values)
    return {"median": statistics.median(values), "min": values[0], "max": values[-1],
            "n": len(values)}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--lmp", default=os.path.join(REPO, "build", "lmp"))
    parser.add_argument("--mpirun", default=shutil.which("mpirun") or "mpirun")
    parser.add_argument("--quick", action="store_true", help="1-2 minute smoke run, tiny sizes")
    parser.add_argument("--reps", type=int, default=None, help="repetitions (default 3, quick 1)")
    parser.add_argument("--cases", default=None, help="comma list of bed,drum,bed8k")
    parser.add_argument("--variants", default=None,
                        help="comma list overriding the variants of every case")
    parser.add_argument("--steps", type=int, default=None, help="timed steps per run")
    parser.add_argument("--workdir", default=os.path.join(
        os.environ.get("TMPDIR", "/tmp"), "granliq_bench"),
        help="logs and the cached settled beds")
    parser.add_argument("--out", default=None, help="prefix of results (.json, .md, .png)")
    parser.add_argument("--no-plot", action="store_true")
    parser.add_argument("--no-snapshot", action="store_true",
                        help="run --lmp in place instead of a private copy of lmp and "
                             "liblammps.so.0 taken at the start")
    parser.add_argument("--from-json", default=None,
                        help="no runs: rebuild the tables and the plot from the raw runs "
                             "stored in a results JSON (written to --out)")
    parser.add_argument("-v", "--verbose", action="store_true")
    args = parser.parse_args(argv)
    if args.from_json:
        return rerender(args)

    reps = args.reps or (1 if args.quick else 3)
    case_names = args.cases.split(",") if args.cases else list(CASES)
    os.makedirs(args.workdir, exist_ok=True)
    out = args.out or os.path.join(args.workdir, "quick" if args.quick else "benchmarks")
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    lmp = os.path.abspath(args.lmp)
    if not os.path.exists(lmp):
        sys.exit("no LAMMPS binary at %s (use --lmp)" % lmp)
    binary_times = None
    if not args.no_snapshot:
        lmp, binary_times = snapshot_binary(lmp, args.workdir)
    runner = Runner(lmp, args.mpirun, args.workdir, args.verbose)

    cases = {}
    for name in case_names:
        cfg = dict(CASES[name])
        if args.quick:
            cfg.update(QUICK[name])
        if args.variants:
            cfg["variants"] = args.variants.split(",")
        if args.steps:
            cfg["nsteps"] = args.steps
        for v in cfg["variants"]:
            variant_spec(v)
        cases[name] = cfg

    t_start = time.time()
    for name, cfg in cases.items():
        cfg["data"] = settle(runner, name, cfg, args.quick)

    # the run list, repeated `reps` times in the same order (interleaved repetitions)
    jobs = [(c, v, p) for c, cfg in cases.items() for p in cfg["nprocs"] for v in cfg["variants"]]
    samples = {job: [] for job in jobs}
    print(" %d configurations x %d repetitions" % (len(jobs), reps), flush=True)
    for rep in range(reps):
        for (case, variant, nprocs) in jobs:
            cfg = cases[case]
            spec = variant_spec(variant)
            variables = {"data": cfg["data"], "nwarm": cfg["nwarm"], "nsteps": cfg["nsteps"]}
            variables.update(spec)
            tag = "%s_%s_np%d_r%d" % (case, variant, nprocs, rep)
            load_before = os.getloadavg()[0]
            log = runner.run(cfg["deck"], nprocs, tag, variables)
            res = parse_log(log)
            res["rep"] = rep
            res["loadavg_1min"] = [load_before, os.getloadavg()[0]]
            res["us_per_particle_step"] = 1e6 * res["loop_time"] / (res["steps"] * res["atoms"])
            if "memory_mb_per_rank" in res:
                res["bytes_per_particle"] = (1e6 * res["memory_mb_per_rank"][1] * res["nprocs"]
                                             / res["atoms"])
            samples[(case, variant, nprocs)].append(res)
            print("  rep %d %-6s %-8s np=%d  %8.3f s  %7.3f us/particle-step  %s" % (
                rep, case, variant, nprocs, res["loop_time"], res["us_per_particle_step"],
                ("%.0f B/particle" % res["bytes_per_particle"])
                if "bytes_per_particle" in res else ""), flush=True)

    results = build_results(cases, jobs, samples, reps, args, lmp, time.time() - t_start)
    results["meta"]["lmp_given"] = os.path.abspath(args.lmp)
    results["meta"]["binary_mtimes"] = binary_times
    with open(out + ".json", "w") as handle:
        json.dump(results, handle, indent=1)
    md = markdown(results)
    with open(out + ".md", "w") as handle:
        handle.write(md)
    print(md)
    if not args.no_plot:
        plot_or_delegate(results, out)
    print("wrote %s.json, %s.md%s (%.0f s)" % (out, out, "" if args.no_plot else ", .png",
                                                time.time() - t_start))
    return 0


SYSTEM_PYTHON = "/usr/bin/python3"


def plot_or_delegate(results, out):
    """Draws OUT.png; without matplotlib in this interpreter, Debian's python3 (which has it
    from python3-matplotlib) redraws it from OUT.json. The JSON and table are the results
    either way."""
    try:
        plot(results, out + ".png")
        return
    except ImportError as exc:
        reason = str(exc)
    if os.path.exists(SYSTEM_PYTHON) and os.path.realpath(sys.executable) != os.path.realpath(
            SYSTEM_PYTHON):
        done = subprocess.run([SYSTEM_PYTHON, os.path.abspath(__file__), "--from-json",
                               out + ".json", "--out", out], capture_output=True, text=True)
        if done.returncode == 0:
            return
        reason += "; %s: %s" % (SYSTEM_PYTHON, done.stderr.strip().splitlines()[-1:])
    print("no plot: %s" % reason)


def build_results(cases, jobs, samples, reps, args, lmp, elapsed):
    configs = []
    for (case, variant, nprocs) in jobs:
        runs = samples[(case, variant, nprocs)]
        entry = {"case": case, "variant": variant, "nprocs": nprocs,
                 "npoints": variant_spec(variant)["npoints"], "atoms": runs[0]["atoms"],
                 "steps": runs[0]["steps"],
                 "loop_time": summarize([r["loop_time"] for r in runs]),
                 "us_per_particle_step": summarize([r["us_per_particle_step"] for r in runs]),
                 "breakdown": {s: statistics.median([r["breakdown"].get(s, 0.0) for r in runs])
                               for s in SECTIONS},
                 "runs": runs}
        if "bytes_per_particle" in runs[0]:
            entry["bytes_per_particle"] = statistics.median(r["bytes_per_particle"] for r in runs)
        for key in ("contacts", "bridges", "formed", "ruptured"):
            if key in runs[-1]:
                entry[key] = statistics.median(r[key] for r in runs)
        configs.append(entry)

    def times(case, variant, nprocs):
        runs = samples.get((case, variant, nprocs))
        return [r["loop_time"] for r in runs] if runs else None

    ratios = []
    for label, case, num, den, limit, kind in TARGETS:
        a, b = times(case, *num), times(case, *den)
        if not a or not b:
            continue
        # repetitions are interleaved: pair run k of A with run k of B
        paired = [x / y for x, y in zip(a, b)] if kind == "ratio" else \
                 [y / x for x, y in zip(a, b)]
        value = (statistics.median(a) / statistics.median(b)) if kind == "ratio" else \
                (statistics.median(b) / statistics.median(a))
        met = value <= limit if kind == "ratio" else value >= limit
        ratios.append({"label": label, "case": case, "numerator": list(num),
                       "denominator": list(den), "kind": kind, "value": value,
                       "paired": summarize(paired), "target": limit, "met": met})
    try:
        import multiprocessing
        ncpu = multiprocessing.cpu_count()
    except NotImplementedError:
        ncpu = None
    return {"meta": {"date": datetime.datetime.now(datetime.timezone.utc).isoformat(),
                     "host": platform.node(), "machine": platform.machine(), "cpus": ncpu,
                     "cpu_model": cpu_model(), "lmp": lmp, "reps": reps,
                     "git_head": git_head(),
                     "quick": bool(args.quick), "elapsed_s": elapsed,
                     "loadavg_end": list(os.getloadavg()),
                     "command": " ".join([os.path.relpath(sys.argv[0], REPO)
                                          if sys.argv[0] else "run_benchmarks.py"] + sys.argv[1:])},
            "cases": {c: {k: v for k, v in cfg.items() if k not in ("data",)}
                      for c, cfg in cases.items()},
            "configs": configs, "ratios": ratios}


def rerender(args):
    with open(args.from_json) as handle:
        old = json.load(handle)
    jobs = [(c["case"], c["variant"], c["nprocs"]) for c in old["configs"]]
    samples = {(c["case"], c["variant"], c["nprocs"]): c["runs"] for c in old["configs"]}
    cases = old["cases"]
    fake = argparse.Namespace(quick=old["meta"]["quick"])
    results = build_results(cases, jobs, samples, old["meta"]["reps"], fake, old["meta"]["lmp"],
                            old["meta"]["elapsed_s"])
    results["meta"] = old["meta"]
    out = args.out or os.path.splitext(args.from_json)[0]
    with open(out + ".json", "w") as handle:
        json.dump(results, handle, indent=1)
    md = markdown(results)
    with open(out + ".md", "w") as handle:
        handle.write(md)
    print(md)
    if not args.no_plot:
        plot(results, out + ".png")
    return 0


def git_head():
    try:
        return subprocess.run(["git", "-C", REPO, "rev-parse", "HEAD"], capture_output=True,
                              text=True).stdout.strip()
    except OSError:
        return ""


def cpu_model():
    try:
        with open("/proc/cpuinfo") as handle:
            for line in handle:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


def markdown(results):
    m = results["meta"]
    lines = ["# granular/liquid benchmarks", "",
             "%s, %s (%s CPUs), %d interleaved repetitions%s, %.0f s. Times: median "
             "[min - max] of the repetitions." % (m["date"][:19], m["cpu_model"], m["cpus"],
                                                  m["reps"], " (quick)" if m["quick"] else "",
                                                  m["elapsed_s"]), "",
             "| case | variant | N' | ranks | atoms | steps | loop time [s] | "
             "us / particle-step | Pair % | Neigh % | Comm % | Modify % | memory [kB / particle] "
             "| contacts | bridges | events |",
             "|---|---|---:|---:|---:|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for c in results["configs"]:
        lt, us = c["loop_time"], c["us_per_particle_step"]
        total = sum(c["breakdown"].values()) or 1.0
        pct = lambda s: 100.0 * c["breakdown"].get(s, 0.0) / total
        mem = "%.2f" % (c["bytes_per_particle"] / 1e3) if "bytes_per_particle" in c else "-"
        br = "%.0f" % c["bridges"] if "bridges" in c else "-"
        nc = "%.0f" % c["contacts"] if "contacts" in c else "-"
        ev = "%.0f" % (c["formed"] + c["ruptured"]) if "formed" in c else "-"
        lines.append("| %s | %s | %d | %d | %d | %d | %.3f [%.3f - %.3f] | %.3f [%.3f - %.3f] | "
                     "%.0f | %.0f | %.0f | %.0f | %s | %s | %s | %s |" % (
                         c["case"], c["variant"], c["npoints"], c["nprocs"], c["atoms"],
                         c["steps"], lt["median"], lt["min"], lt["max"], us["median"], us["min"],
                         us["max"], pct("Pair"), pct("Neigh"), pct("Comm"), pct("Modify"), mem,
                         nc, br, ev))
    lines += ["", "| ratio | measured (ratio of medians) | paired per repetition [min - max] "
              "| target | met |", "|---|---:|---|---:|---|"]
    for r in results["ratios"]:
        op = "<=" if r["kind"] == "ratio" else ">="
        lines.append("| %s | %.3f | %.3f [%.3f - %.3f] | %s %.2f | %s |" % (
            r["label"], r["value"], r["paired"]["median"], r["paired"]["min"], r["paired"]["max"],
            op, r["target"], "yes" if r["met"] else "**no**"))
    lines += ["", "contacts = touching pairs at the end of the timed steps (capillary forces pull "
              "wet beds into more contacts, each costing the dry law); "
              "events = bridges formed + ruptured during the timed steps; memory = LAMMPS' "
              "'Per MPI rank memory allocation' (avg) x ranks / atoms (LAMMPS allocates per-atom "
              "arrays in chunks of 16384 atoms + ghosts, so a small system shows the chunk: the "
              "liquid adds 8 N' bytes per atom slot). Load: 1-minute load "
              "average of the "
              "machine during the runs: %s." % load_range(results), ""]
    return "\n".join(lines)


def load_range(results):
    loads = [l for c in results["configs"] for r in c["runs"] for l in r.get("loadavg_1min", [])]
    if loads:
        return "%.1f - %.1f" % (min(loads), max(loads))
    end = results["meta"].get("loadavg_end")
    return ("not recorded per run; %.1f at the end" % end[0]) if end else "not recorded"


def plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    configs = results["configs"]
    cases = []
    for c in configs:
        if c["case"] not in cases:
            cases.append(c["case"])
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.8), gridspec_kw={"width_ratios": [1, 1, 1.3]})
    ax = axes[0]
    width = 0.8 / max(1, len(cases))
    variants = []
    for c in configs:
        if c["variant"] not in variants:
            variants.append(c["variant"])
    for k, case in enumerate(cases):
        xs, ys, lo, hi, labels = [], [], [], [], []
        for c in configs:
            if c["case"] != case or c["nprocs"] != 1:
                continue
            x = variants.index(c["variant"]) + (k - (len(cases) - 1) / 2) * width
            us = c["us_per_particle_step"]
            xs.append(x)
            ys.append(us["median"])
            lo.append(us["median"] - us["min"])
            hi.append(us["max"] - us["median"])
        ax.bar(xs, ys, width, yerr=[lo, hi], capsize=2, label=case)
    ax.set_xticks(range(len(variants)))
    ax.set_xticklabels(variants, rotation=30)
    ax.set_ylabel("us per particle-step (1 rank)")
    ax.set_title("cost per particle-step (median, min-max)")
    ax.legend()

    ax = axes[1]
    for case in cases:
        pts = sorted((c["npoints"], c["us_per_particle_step"]["median"],
                      c.get("bytes_per_particle", 0.0) / 1e3)
                     for c in configs if c["case"] == case and c["nprocs"] == 1
                     and c["variant"] != "dry" and c["variant"] != "empty")
        if len(pts) >= 2:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label=case + " time")
    ax.set_xscale("log")
    ax.set_xlabel("N' (lattice points per particle; 1 = film)")
    ax.set_ylabel("us per particle-step")
    ax.set_title("scaling with N'")
    ax2 = ax.twinx()
    for case in cases[:1]:
        pts = sorted((c["npoints"], c.get("bytes_per_particle", 0.0) / 1e3)
                     for c in configs if c["case"] == case and c["nprocs"] == 1
                     and c["variant"] not in ("dry", "empty"))
        if len(pts) >= 2:
            ax2.plot([p[0] for p in pts], [p[1] for p in pts], "s--", color="grey",
                     label=case + " memory")
    ax2.set_ylabel("kB per particle (grey)")
    ax.legend(loc="upper left")

    ax = axes[2]
    ratios = results["ratios"]
    ys = range(len(ratios))
    colors = ["tab:green" if r["met"] else "tab:red" for r in ratios]
    ax.barh(list(ys), [r["value"] for r in ratios], color=colors,
            xerr=[[max(0.0, r["value"] - r["paired"]["min"]) for r in ratios],
                  [max(0.0, r["paired"]["max"] - r["value"]) for r in ratios]], capsize=2)
    ax.scatter([r["target"] for r in ratios], list(ys), marker="|", s=300, color="k",
               zorder=3, label="target")
    ax.set_yticks(list(ys))
    ax.set_yticklabels([r["label"] for r in ratios], fontsize=7)
    ax.invert_yaxis()
    ax.set_title("ratios vs targets (green: met)")
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
