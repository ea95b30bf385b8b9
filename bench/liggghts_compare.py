#!/usr/bin/env python3
"""Side-by-side with LIGGGHTS-PUBLIC 3.8 (Debian package `liggghts`) on the settled bed (issue 14).

Both codes get the same 2000 initial beads (the interleaved filler/additive lattices of
run_benchmarks.write_bed_data: 1000 x r = 0.92 mm, 1000 x r = 0.46 mm glass), each settles
its own bed with the same dry law (decks/in.compare_settle, decks/liggghts/in.settle), and
then each runs, with interleaved repetitions, the variants

    ours dry          pair_style granular + fix wall/gran (LAMMPS's generic GranularModel)
    ours dry_fast     granular/liquid without liquid, fix wall/gran/liquid ... liquid none
    ours wet          granular/liquid, 5 wt.% water on the filler (film model), fast path
    ours wet_generic  the same with fast_contact no (generic GranularModel in pair and wall)
    ours wet_newton   ours wet with newton on (pair forces of ghosts sent back to their
                      owners; LIGGGHTS needs newton off)
    liggghts dry      pair gran model hertz tangential history, fix wall/gran
    liggghts wet      the same + cohesion easo/capillary/viscous (viscosity 0)

on 1 and 2 MPI ranks, newton off (ours wet_newton: on). Laws: Hertz (E = 5.4e8 Pa,
nu = 0.25), coefficient of restitution 0.6, Coulomb friction 0.5 with Mindlin stiffness,
no rolling resistance (the codes model it differently); water: gamma = 0.0728 N/m,
contact angle 0 (filler) and 60 deg (additive), liquid volume 0.125 x particle volume on
the filler, none on the additive, Lian rupture distance; the wall is dry in both.

Per run: the loop time of the timed steps (wall clock, from the log) and the CPU time of
the timed steps (user + system time of the launcher and its ranks, minus that of the same
run with 0 timed steps), both per particle-step; contacts (compute contact/atom) and, for
the wet runs, bridges (ours: compute pair granular/liquid; LIGGGHTS keeps no count, so the
pairs of the final dump within the model's rupture distance that hold liquid are counted
for both codes), the mean bridge volume and the capillary force in contact of LIGGGHTS's
law for those pairs. With --callgrind also the instructions per particle-step (valgrind,
1 rank, difference of two run lengths): independent of the machine's load.

    python3 bench/liggghts_compare.py [--case bed|drum] [--reps 3] [--steps 5000]
        [--ranks 1,2] [--bind none|core] [--callgrind STEPS] [--out bench/results/liggghts]
        [--workdir /tmp/granliq_liggghts]

--case drum: the same comparison in the rotating drum of decks/in.drum (radius 20 mm, length
20 mm, closed ends, Froude number 0.01) with its 2000 beads (the random fill of
in.drum_settle, written once by decks/in.compare_drum_fill and read by both codes), each code
settling its own drum (decks/in.compare_drum_settle, decks/liggghts/in.drum_settle: 70000
damped + 2000 free steps of 2 us in the resting drum) and timing the rotating drum
(decks/in.compare_drum, decks/liggghts/in.drum, dt = 2e-6 s). Our drum is a rotating
region (fix wall/gran/region, ours dry_fast and wet: wall/gran/region/liquid ... liquid none),
LIGGGHTS's a closed triangle mesh (drum_stl.py, 720 triangles; --mesh-rings N cuts the
mantle into N axial bands: the same planes, more triangles) turned by fix move/mesh
(variants dry, wet) or at rest with the rotation as its surface velocity (dry_surfvel,
wet_surfvel); the wall has the particles' (glass) law in both. The report adds the settings table and the
wall contacts of the final dumps (beads overlapping the ideal cylinder or its end caps).

Not a test: nothing here asserts a timing. Results: docs/performance.md.
"""
import argparse
import json
import math
import os
import platform
import re
import resource
import shutil
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import run_benchmarks as rb  # noqa: E402

DECKS = rb.DECKS
OURS = ("dry", "dry_fast", "wet", "wet_generic", "wet_newton")
THEIRS = ("dry", "wet")
GAMMA = 0.0728
THETA = {1: 0.0, 2: math.radians(60.0)}
CONTENT = {1: 0.125, 2: 0.0}    # liquid volume / particle volume (5 wt.% water on glass)

# the cases: decks (ours, LIGGGHTS) of the settle phase and of the timed run, time step
CASES = {
    "bed": {"settle": ("in.compare_settle", "liggghts/in.settle"),
            "run": ("in.compare", "liggghts/in.bed"), "dt": "1e-6", "nsettle": 15000,
            "periodic": True, "title": "settled bed of 2000 beads"},
    "drum": {"settle": ("in.compare_drum_settle", "liggghts/in.drum_settle"),
             "run": ("in.compare_drum", "liggghts/in.drum"), "dt": "2e-6", "nsettle": 70000,
             "periodic": False, "title": "rotating drum of 2000 beads (R = 20 mm, L = 20 mm, "
             "Froude number 0.01)"},
}
# rings = 1: the mantle's 180 rectangles as 2 triangles each (720 triangles with the caps);
# more bands give the same planes with more triangles, which LIGGGHTS's mesh pays for
# (--mesh-rings 20: 7560 triangles, about 3 x the instructions of its dry step)
DRUM = {"radius": 0.020, "length": 0.020, "segments": 180, "rings": 1, "nfiller": 1000,
        "nadditive": 1000, "wall_tol": 3.0e-6}
# drum only: LIGGGHTS with the mesh at rest and the rotation as its surface velocity
# (fix mesh/surface ... surface_ang_vel, no fix move/mesh): the same wall velocity for an
# axisymmetric drum, without moving the mesh
DRUM_VARIANTS = ("ours:dry,ours:dry_fast,ours:wet,ours:wet_generic,liggghts:dry,liggghts:wet,"
                 "liggghts:dry_surfvel,liggghts:wet_surfvel")


def ensure_liggghts():
    """The liggghts binary; installs Debian's package when missing (needs root or sudo)."""
    found = shutil.which("liggghts") or shutil.which("lmp_auto")
    if found:
        return found
    print(" installing Debian's liggghts package (apt-get install -y liggghts)", flush=True)
    prefix = [] if os.geteuid() == 0 else ["sudo"]
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    subprocess.run(prefix + ["apt-get", "install", "-y", "liggghts"], check=True, env=env)
    found = shutil.which("liggghts") or shutil.which("lmp_auto")
    if not found:
        raise RuntimeError("package liggghts installed, but no liggghts binary on PATH")
    return found


def liggghts_version(binary):
    try:
        out = subprocess.run(["dpkg-query", "-W", "-f", "${Version}", "liggghts"],
                             capture_output=True, text=True).stdout.strip()
        return "LIGGGHTS-PUBLIC (Debian package liggghts %s), %s" % (out, binary)
    except OSError:
        return binary


class Launcher:
    """Runs one deck of either code through mpirun; returns the log and the CPU seconds of
    the launcher and its ranks (getrusage of the reaped children)."""

    def __init__(self, lmp, liggghts, mpirun, workdir, verbose, bind="none"):
        self.binary = {"ours": lmp, "liggghts": liggghts}
        self.mpirun = mpirun
        self.bind = bind
        self.workdir = workdir
        self.verbose = verbose
        self.env = dict(os.environ)
        self.env.update({"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
                         "OMPI_MCA_rmaps_base_oversubscribe": "1", "OMP_NUM_THREADS": "1",
                         # ranks that wait yield the core: on a shared machine a busy-polling
                         # rank burns the CPU time its partner needs (both codes alike)
                         "OMPI_MCA_mpi_yield_when_idle": "1"})
        libdir = os.path.dirname(os.path.abspath(lmp))
        self.env["LD_LIBRARY_PATH"] = libdir + ":" + self.env.get("LD_LIBRARY_PATH", "")

    def run(self, code, deck, nprocs, name, variables, prefix=(), screen="none"):
        log = os.path.join(self.workdir, name + ".log")
        cmd = [self.mpirun, "--oversubscribe", "--bind-to", self.bind, "-np", str(nprocs)] + \
            list(prefix) + [self.binary[code], "-in", os.path.join(DECKS, deck), "-log", log,
                            "-screen", screen, "-var", "dir", DECKS]
        if code == "ours":
            cmd.append("-nocite")
        for key, value in variables.items():
            cmd += ["-var", key, str(value)]
        if self.verbose:
            print("   $", " ".join(cmd), flush=True)
        for attempt in range(3):
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            proc = subprocess.run(cmd, cwd=self.workdir, env=self.env, capture_output=True,
                                  text=True)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
            if proc.returncode == 0 and os.path.exists(log):
                return log, cpu
            tail = open(log).read()[-1500:] if os.path.exists(log) else ""
            print("   run %s failed (attempt %d): %s\n%s" % (name, attempt + 1,
                  proc.stderr[-800:], tail), file=sys.stderr, flush=True)
            time.sleep(5)
        raise RuntimeError("failed 3 times: " + " ".join(cmd))


LIG_TIMER_RE = re.compile(r"^(Pair|Neigh|Comm|Outpt|Modfy|Other)\s+time \(%\) = ([0-9.eE+-]+)")


def parse_any_log(path):
    """Loop time, steps, atoms, timer breakdown and the thermo of the last run of a log of
    either code (LIGGGHTS prints its timers as 'Pair  time (%) = t (share)')."""
    with open(path) as handle:
        text = handle.read()
    loops = list(rb.LOOP_RE.finditer(text))
    # the LIGGGHTS decks end with a 0-step run that writes the dump: time the one before
    timed = [m for m in loops if int(m.group(3)) > 0] or loops
    last = timed[-1]
    result = {"loop_time": float(last.group(1)), "nprocs": int(last.group(2)),
              "steps": int(last.group(3)), "atoms": int(last.group(4))}
    breakdown = {}
    for line in text[last.end():].splitlines()[:30]:
        words = [w.strip() for w in line.split("|")]
        if len(words) >= 6 and words[0] in rb.SECTIONS:
            try:
                breakdown[words[0]] = float(words[2])
            except ValueError:
                pass
        m = LIG_TIMER_RE.match(line.strip())
        if m:
            key = {"Outpt": "Output", "Modfy": "Modify"}.get(m.group(1), m.group(1))
            breakdown[key] = float(m.group(2))
    result["breakdown"] = breakdown
    lines = text[:last.start()].splitlines()
    for k in range(len(lines) - 1, -1, -1):
        cols = lines[k].split()
        if cols[:1] == ["Step"]:
            rows = []
            for row in lines[k + 1:]:
                w = row.split()
                if len(w) != len(cols):
                    break
                try:
                    rows.append(dict(zip(cols, (float(v) for v in w))))
                except ValueError:
                    break
            if rows:
                final = rows[-1]
                for key in ("c_ncontact", "ncontact"):
                    if key in final:
                        result["contacts"] = 0.5 * final[key]
                if "c_pb[1]" in final:
                    result["bridges"] = final["c_pb[1]"]
                if "c_pb[2]" in final:
                    result["bridge_volume"] = final["c_pb[2]"]
            break
    return result


def read_dump(path):
    with open(path) as handle:
        lines = handle.read().splitlines()
    k = next(k for k, l in enumerate(lines) if l.startswith("ITEM: BOX BOUNDS"))
    box = [tuple(float(v) for v in lines[k + 1 + d].split()[:2]) for d in range(3)]
    start = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS")) + 1
    atoms = []
    for line in lines[start:]:
        w = line.split()
        if len(w) >= 6:
            atoms.append((int(w[1]), 0.5 * float(w[2]), float(w[3]), float(w[4]),
                          float(w[5])))
    return box, atoms


def liggghts_bridge(ti, ri, tj, rj):
    """Bridge volume, rupture distance and capillary force in contact of LIGGGHTS's
    easo/capillary/viscous for a pair of types ti, tj (its formulas: cap fractions of both
    liquid contents, effective angle 0.5 theta_i theta_j, Lian distance, Soulie's fit)."""
    rsum = ri + rj
    vi = CONTENT[ti] * 4.0 / 3.0 * math.pi * ri ** 3
    vj = CONTENT[tj] * 4.0 / 3.0 * math.pi * rj ** 3
    volume = 0.5 * vi * (1 - math.sqrt(1 - rj * rj / rsum ** 2)) + \
        0.5 * vj * (1 - math.sqrt(1 - ri * ri / rsum ** 2))
    if volume <= 0.0:
        return 0.0, 0.0, 0.0
    theta = 0.5 * THETA[ti] * THETA[tj]
    rupture = (1 + 0.5 * theta) * volume ** (1.0 / 3.0)
    r2 = max(ri, rj)
    scaled = volume / r2 ** 3
    b = (-0.148 * math.log(scaled) - 0.96) * theta ** 2 - 0.0082 * math.log(scaled) + 0.48
    c = 0.0018 * math.log(scaled) + 0.078
    force = math.pi * GAMMA * math.sqrt(ri * rj) * (math.exp(b) + c)
    return volume, rupture, force


def bridge_census(dump, periodic=True):
    """Pairs of a final dump that touch or lie within LIGGGHTS's rupture distance and hold
    liquid (an upper bound of LIGGGHTS's bridges: a bridge forms only at contact), their
    mean volume and mean capillary force in contact by LIGGGHTS's law. periodic: the bed's
    periodic x and y (the drum has none)."""
    box, atoms = read_dump(dump)
    lx, ly = box[0][1] - box[0][0], box[1][1] - box[1][0]
    cell = 0.003
    grid = {}
    for n, (t, r, x, y, z) in enumerate(atoms):
        grid.setdefault((int(x // cell), int(y // cell), int(z // cell)), []).append(n)
    if periodic:
        nx, ny = max(1, int(round(lx / cell))), max(1, int(round(ly / cell)))
    touching = within = 0
    volumes, forces = [], []
    for (cx, cy, cz), members in grid.items():
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    other = grid.get(((cx + dx) % nx, (cy + dy) % ny, cz + dz) if periodic
                                     else (cx + dx, cy + dy, cz + dz), [])
                    for a in members:
                        for b in other:
                            if b <= a:
                                continue
                            ta, ra, xa, ya, za = atoms[a]
                            tb, rb_, xb, yb, zb = atoms[b]
                            if periodic:
                                ddx = (xa - xb + 0.5 * lx) % lx - 0.5 * lx
                                ddy = (ya - yb + 0.5 * ly) % ly - 0.5 * ly
                            else:
                                ddx, ddy = xa - xb, ya - yb
                            gap = math.sqrt(ddx * ddx + ddy * ddy + (za - zb) ** 2) - ra - rb_
                            volume, rupture, force = liggghts_bridge(ta, ra, tb, rb_)
                            if volume <= 0.0 or gap >= rupture:
                                continue
                            within += 1
                            touching += gap < 0.0
                            volumes.append(volume)
                            forces.append(force)
    mean = (lambda v: sum(v) / len(v) if v else 0.0)
    return {"wet_pairs_touching": touching, "wet_pairs_within_rupture": within,
            "mean_volume_liggghts_law": mean(volumes), "mean_force_contact_liggghts_law":
            mean(forces)}


def drum_wall_census(dump):
    """Beads of a final drum dump that touch the ideal drum (the cylinder of radius R about
    the y axis or one of its end caps at y = +-L/2) or come closer to it than DRUM["wall_tol"]
    (3 um: LIGGGHTS's flat facets lie between R - 1 um and R + 2 um, so that its beads touching
    the mesh may be 1 um short of the ideal cylinder): the same geometric count for both codes
    (neither code's wall fix reports its contacts here), and the mean overlap with the ideal
    surface (negative: a gap) of those beads."""
    _, atoms = read_dump(dump)
    radius, half, tol = DRUM["radius"], 0.5 * DRUM["length"], DRUM["wall_tol"]
    mantle = caps = 0
    overlaps = []
    for t, r, x, y, z in atoms:
        delta = math.hypot(x, z) + r - radius
        if delta > -tol:
            mantle += 1
            overlaps.append(delta)
        for delta in (y + r - half, -y + r - half):
            if delta > -tol:
                caps += 1
                overlaps.append(delta)
    return {"wall_contacts_mantle": mantle, "wall_contacts_caps": caps,
            "wall_mean_overlap": sum(overlaps) / len(overlaps) if overlaps else 0.0}


def callgrind_instructions(launcher, code, deck, variables, steps, workdir, natoms=2000,
                           screen="none"):
    """Instructions per particle-step of the timed loop: the difference of two runs
    (steps and 2 x steps) under valgrind --tool=callgrind, so that setup cancels."""
    totals = []
    for n in (steps, 2 * steps):
        out = os.path.join(workdir, "cg_%s_%s_%d.out" % (code, variables.get("variant",
                           "wet" if variables.get("wet") else "dry") +
                           ("_surfvel" if variables.get("surfvel") else ""), n))
        v = dict(variables, nsteps=n, out=out + ".dump")
        launcher.run(code, deck, 1, os.path.basename(out), v,
                     prefix=("valgrind", "--tool=callgrind", "--callgrind-out-file=" + out),
                     screen=screen)
        text = subprocess.run(["callgrind_annotate", "--threshold=100", out],
                              capture_output=True, text=True).stdout
        totals.append(int(re.search(r"([\d,]+) \(100.0%\)\s+PROGRAM TOTALS",
                                    text).group(1).replace(",", "")))
    return (totals[1] - totals[0]) / (steps * float(natoms))


def settle_both(launcher, workdir, nsettle):
    initial = os.path.join(workdir, "initial_bed.data")
    rb.write_bed_data(initial, 10)
    data = {}
    for code, deck in (("ours", "in.compare_settle"), ("liggghts", "liggghts/in.settle")):
        path = os.path.join(workdir, "settled_%s_%d.data" % (code, nsettle))
        if not os.path.exists(path):
            dump = path + ".dump"
            print(" settling the bed in %s (%d + 2000 steps, once)" % (code, nsettle),
                  flush=True)
            launcher.run(code, deck, 2, "settle_" + code, {"data": initial, "nsettle": nsettle,
                                                           "out": dump})
            box, _ = read_dump(dump)
            rb.dump_to_data(dump, path + ".tmp", box)
            os.replace(path + ".tmp", path)
        data[code] = path
    return data


def settle_drum(launcher, workdir, nsettle):
    """The drum's fill (once, by our in.compare_drum_fill: in.drum_settle's random fill at
    step 0), the drum mesh for LIGGGHTS, and each code's settled drum (cached)."""
    import drum_stl
    stl = os.path.join(workdir, "drum_rings%d.stl" % DRUM["rings"])
    mesh = drum_stl.write_stl(stl, DRUM["radius"], DRUM["length"], DRUM["segments"],
                              DRUM["rings"])
    initial = os.path.join(workdir, "initial_drum_%d_%d.data" % (DRUM["nfiller"],
                                                                 DRUM["nadditive"]))
    if not os.path.exists(initial):
        dump = initial + ".dump"
        launcher.run("ours", "in.compare_drum_fill", 1, "fill_drum",
                     {"nfiller": DRUM["nfiller"], "nadditive": DRUM["nadditive"], "out": dump})
        box, _ = read_dump(dump)
        rb.dump_to_data(dump, initial + ".tmp", box)
        os.replace(initial + ".tmp", initial)
    data = {}
    for code, deck in zip(("ours", "liggghts"), CASES["drum"]["settle"]):
        path = os.path.join(workdir, "settled_drum_%s_%d%s.data" % (
            code, nsettle, "_rings%d" % DRUM["rings"] if code == "liggghts" else ""))
        if not os.path.exists(path):
            dump = path + ".dump"
            print(" settling the drum in %s (%d + 2000 steps, once)" % (code, nsettle),
                  flush=True)
            launcher.run(code, deck, 2, "settle_drum_" + code,
                         {"data": initial, "nsettle": nsettle, "out": dump, "stl": stl},
                         screen=os.devnull if code == "liggghts" else "none")
            box, _ = read_dump(dump)
            rb.dump_to_data(dump, path + ".tmp", box)
            os.replace(path + ".tmp", path)
        data[code] = path
    return data, stl, mesh


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--lmp", default=os.path.join(rb.REPO, "build", "lmp"))
    parser.add_argument("--mpirun", default=shutil.which("mpirun") or "mpirun")
    parser.add_argument("--reps", type=int, default=3)
    parser.add_argument("--steps", type=int, default=5000, help="timed steps (dt = 1e-6 s)")
    parser.add_argument("--warm", type=int, default=200, help="untimed steps before")
    parser.add_argument("--case", choices=sorted(CASES), default="bed")
    parser.add_argument("--mesh-rings", type=int, default=DRUM["rings"],
                        help="drum: axial bands of the mesh's mantle (the same planes for any "
                        "number: a pure cost test of LIGGGHTS's mesh)")
    parser.add_argument("--nsettle", type=int, default=None,
                        help="damped settle steps (default: bed 15000, drum 70000)")
    parser.add_argument("--ranks", default="1,2")
    parser.add_argument("--bind", choices=("none", "core"), default="none",
                        help="mpirun --bind-to for both codes' runs (default none)")
    parser.add_argument("--variants", default=None,
                        help="code:variant,... (default: bed ours:dry,ours:dry_fast,ours:wet,"
                        "ours:wet_generic,liggghts:dry,liggghts:wet; drum also "
                        "liggghts:dry_surfvel,liggghts:wet_surfvel)")
    parser.add_argument("--callgrind", type=int, default=0, metavar="STEPS",
                        help="also count instructions (1 rank, STEPS and 2 x STEPS steps)")
    parser.add_argument("--workdir", default=os.path.join(os.environ.get("TMPDIR", "/tmp"),
                                                          "granliq_liggghts"))
    parser.add_argument("--out", default=None, help="prefix of the results (.json, .md)")
    parser.add_argument("-v", "--verbose", action="store_true")
    args = parser.parse_args(argv)

    os.makedirs(args.workdir, exist_ok=True)
    liggghts = ensure_liggghts()
    lmp, stamps = rb.snapshot_binary(os.path.abspath(args.lmp), args.workdir)
    launcher = Launcher(lmp, liggghts, args.mpirun, args.workdir, args.verbose, args.bind)
    t_start = time.time()
    load_start = os.getloadavg()
    head_start = rb.git_head()    # the sources of the snapshot binary, not of a later commit
    case = CASES[args.case]
    if args.nsettle is None:
        args.nsettle = case["nsettle"]
    if args.variants is None:
        args.variants = DRUM_VARIANTS if args.case == "drum" else \
            "ours:dry,ours:dry_fast,ours:wet,ours:wet_generic,ours:wet_newton,liggghts:dry," \
            "liggghts:wet"
    mesh = None
    DRUM["rings"] = args.mesh_rings
    if args.case == "bed":
        data = settle_both(launcher, args.workdir, args.nsettle)
    else:
        data, stl, mesh = settle_drum(launcher, args.workdir, args.nsettle)
    # LIGGGHTS 3.8 crashes in fix mesh/surface with -screen none (it prints to the screen)
    screen = {"ours": "none", "liggghts": "none" if args.case == "bed" else os.devnull}

    configs = []
    for spec in args.variants.split(","):
        code, variant = spec.split(":")
        for nprocs in (int(r) for r in args.ranks.split(",")):
            configs.append((code, variant, nprocs))

    def deck_and_vars(code, variant, nsteps, out):
        if code == "ours":
            return case["run"][0], {"data": data["ours"], "variant": variant,
                                    "nwarm": args.warm, "nsteps": nsteps, "out": out}
        variables = {"data": data["liggghts"], "wet": int(variant == "wet"),
                     "nwarm": args.warm, "nsteps": nsteps, "out": out}
        if args.case == "drum":
            variables.update(stl=stl, wet=int(variant.startswith("wet")),
                             surfvel=int(variant.endswith("_surfvel")))
        return case["run"][1], variables

    runs = {c: [] for c in configs}
    for rep in range(args.reps):
        for config in configs:
            code, variant, nprocs = config
            name = "%s_%s_p%d_r%d" % (code, variant, nprocs, rep)
            dump = os.path.join(args.workdir, name + ".dump")
            deck, variables = deck_and_vars(code, variant, args.steps, dump)
            if args.case != "bed":
                name = args.case + "_" + name
                dump = os.path.join(args.workdir, name + ".dump")
                deck, variables = deck_and_vars(code, variant, args.steps, dump)
            log, cpu = launcher.run(code, deck, nprocs, name, variables, screen=screen[code])
            # the same run without timed steps: its CPU time is the setup's
            deck0, variables0 = deck_and_vars(code, variant, 0, dump + ".0")
            _, cpu0 = launcher.run(code, deck0, nprocs, name + "_setup", variables0,
                                   screen=screen[code])
            result = parse_any_log(log)
            result["cpu_timed"] = cpu - cpu0
            result["load"] = os.getloadavg()[0]
            if variant.startswith("wet"):
                result.update(bridge_census(dump, case["periodic"]))
            if args.case == "drum":
                result.update(drum_wall_census(dump))
            runs[config].append(result)
            ps = result["loop_time"] / (result["steps"] * result["atoms"]) * 1e6
            cps = result["cpu_timed"] / (result["steps"] * result["atoms"]) * 1e6
            print(" rep %d %-8s %-11s %d rank(s): %.3f us wall, %.3f us CPU per particle-step"
                  " (load %.1f)" % (rep + 1, code, variant, nprocs, ps, cps, result["load"]),
                  flush=True)

    instructions = {}
    if args.callgrind:
        for code, variant, nprocs in configs:
            if nprocs != 1:
                continue
            deck, variables = deck_and_vars(code, variant, 0, "")
            if args.case == "bed":
                instructions["%s:%s" % (code, variant)] = callgrind_instructions(
                    launcher, code, deck, variables, args.callgrind, args.workdir)
            else:
                cgdir = os.path.join(args.workdir, args.case)
                os.makedirs(cgdir, exist_ok=True)
                instructions["%s:%s" % (code, variant)] = callgrind_instructions(
                    launcher, code, deck, variables, args.callgrind, cgdir,
                    natoms=DRUM["nfiller"] + DRUM["nadditive"], screen=screen[code])
            print(" %s %s: %.0f instructions per particle-step" % (
                code, variant, instructions["%s:%s" % (code, variant)]), flush=True)

    results = build_results(args, configs, runs, instructions, liggghts, stamps,
                            time.time() - t_start, load_start, head_start)
    if args.case != "bed":
        results["meta"].update({"case": args.case, "dt": float(case["dt"]),
                                "nsettle": args.nsettle, "mesh": mesh})
    text = markdown(results)
    print(text)
    if args.out:
        os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
        with open(args.out + ".json", "w") as handle:
            json.dump(results, handle, indent=1)
        with open(args.out + ".md", "w") as handle:
            handle.write(text)
        print(" wrote %s.json and %s.md" % (args.out, args.out))
    return 0


def build_results(args, configs, runs, instructions, liggghts, stamps, elapsed, load_start,
                  head_start):
    table = []
    for config in configs:
        code, variant, nprocs = config
        rs = runs[config]
        per = [r["loop_time"] / (r["steps"] * r["atoms"]) * 1e6 for r in rs]
        cpu = [r["cpu_timed"] / (r["steps"] * r["atoms"]) * 1e6 for r in rs]
        row = {"code": code, "variant": variant, "nprocs": nprocs,
               "us_per_particle_step": rb.summarize(per), "cpu_us_per_particle_step":
               rb.summarize(cpu), "raw": rs}
        for key in ("contacts", "bridges", "bridge_volume", "wet_pairs_touching",
                    "wet_pairs_within_rupture", "mean_volume_liggghts_law",
                    "mean_force_contact_liggghts_law", "wall_contacts_mantle",
                    "wall_contacts_caps", "wall_mean_overlap"):
            values = [r[key] for r in rs if key in r]
            if values:
                row[key] = statistics.median(values)
        shares = {}
        for r in rs:
            total = r["loop_time"]
            for k, v in r["breakdown"].items():
                shares.setdefault(k, []).append(v)
        row["breakdown_s"] = {k: statistics.median(v) for k, v in shares.items()}
        if nprocs == 1 and "%s:%s" % (code, variant) in instructions:
            row["instructions_per_particle_step"] = instructions["%s:%s" % (code, variant)]
        table.append(row)
    return {"meta": {"liggghts": liggghts_version(liggghts), "lmp_snapshot": stamps,
                     "git_head": head_start, "cpu": rb.cpu_model(),
                     "host": platform.node(), "reps": args.reps, "steps": args.steps,
                     "warm": args.warm, "dt": 1e-6, "elapsed_s": elapsed, "bind": args.bind,
                     "load_start": load_start, "load_end": os.getloadavg()},
            "table": table}


def markdown(results):
    meta = results["meta"]
    rows = results["table"]
    case = CASES[meta.get("case", "bed")]
    out = ["# Side-by-side with LIGGGHTS: %s" % case["title"], "",
           "%s; this package at %s; %d interleaved repetitions of %d timed steps (dt = %s s, "
           "%d untimed before), newton off (ours wet_newton: on), ranks bound to %s; %s; "
           "load average %.1f at the start, %.1f at the end; %.0f s." % (
               meta["liggghts"], meta["git_head"], meta["reps"], meta["steps"], case["dt"],
               meta["warm"], meta.get("bind", "none"), meta["cpu"], meta["load_start"][0],
               meta["load_end"][0], meta["elapsed_s"]), "",
           "| code | variant | ranks | us / particle-step, wall [min - max] | "
           "us / particle-step, CPU [min - max] | instructions / particle-step | Pair s | "
           "Modify s | contacts | bridges | wet pairs within rupture (touching) | "
           "mean bridge volume [m^3] | LIGGGHTS-law force in contact [N] |",
           "|---|---|---:|---|---|---:|---:|---:|---:|---:|---|---:|---:|"]
    for r in rows:
        w, c = r["us_per_particle_step"], r["cpu_us_per_particle_step"]
        bd = r["breakdown_s"]
        modify = bd.get("Modify", bd.get("Other"))
        volume = ""
        if "bridge_volume" in r and r.get("bridges"):
            volume = "%.3g (own)" % (r["bridge_volume"] / r["bridges"])
        elif "mean_volume_liggghts_law" in r:
            volume = "%.3g (its law)" % r["mean_volume_liggghts_law"]
        out.append("| %s | %s | %d | %.3f [%.3f - %.3f] | %.3f [%.3f - %.3f] | %s | %.2f | %s | "
                   "%s | %s | %s | %s | %s |" % (
                       r["code"], r["variant"], r["nprocs"], w["median"], w["min"], w["max"],
                       c["median"], c["min"], c["max"],
                       "%.0f" % r["instructions_per_particle_step"]
                       if "instructions_per_particle_step" in r else "-",
                       bd.get("Pair", float("nan")),
                       "%.2f" % modify if modify is not None else "-",
                       "%.0f" % r["contacts"] if "contacts" in r else "-",
                       "%.0f" % r["bridges"] if "bridges" in r else "-",
                       "%.0f (%.0f)" % (r["wet_pairs_within_rupture"], r["wet_pairs_touching"])
                       if "wet_pairs_within_rupture" in r else "-", volume or "-",
                       "%.3g" % r["mean_force_contact_liggghts_law"]
                       if "mean_force_contact_liggghts_law" in r else "-"))
    out += ["", "Ratios of the medians (wall clock; CPU time in brackets):", "",
            "| ratio | 1 rank | 2 ranks |", "|---|---|---|"]

    def find_row(code, variant, nprocs):
        for r in rows:
            if (r["code"], r["variant"], r["nprocs"]) == (code, variant, nprocs):
                return r
        return None

    def get(code, variant, nprocs, key):
        r = find_row(code, variant, nprocs)
        return r[key]["median"] if r else None

    def ratio(a, b):
        cells = []
        for nprocs in (1, 2):
            wa, wb = get(*a, nprocs, "us_per_particle_step"), get(*b, nprocs,
                                                                  "us_per_particle_step")
            ca, cb = get(*a, nprocs, "cpu_us_per_particle_step"), \
                get(*b, nprocs, "cpu_us_per_particle_step")
            cells.append("%.2f (%.2f)" % (wa / wb, ca / cb) if wa and wb else "-")
        return cells

    for label, a, b in (("ours wet / LIGGGHTS dry (goal <= 1.0)", ("ours", "wet"),
                         ("liggghts", "dry")),
                        ("ours wet, newton on / LIGGGHTS dry (newton off)",
                         ("ours", "wet_newton"), ("liggghts", "dry")),
                        ("ours wet / LIGGGHTS wet (goal <= 0.74)", ("ours", "wet"),
                         ("liggghts", "wet")),
                        ("ours dry (LAMMPS granular) / LIGGGHTS dry", ("ours", "dry"),
                         ("liggghts", "dry")),
                        ("ours dry_fast / LIGGGHTS dry", ("ours", "dry_fast"), ("liggghts", "dry")),
                        ("ours wet / ours dry (LAMMPS granular)", ("ours", "wet"), ("ours", "dry")),
                        ("ours wet / ours wet_generic (fast path gain)", ("ours", "wet"),
                         ("ours", "wet_generic")),
                        ("LIGGGHTS wet / LIGGGHTS dry", ("liggghts", "wet"), ("liggghts", "dry"))):
        out.append("| %s | %s | %s |" % ((label,) + tuple(ratio(a, b))))
    # per repetition: the runs of one repetition follow each other, so a change of the
    # machine's speed between repetitions cancels in their ratio
    def paired(a, b, nprocs):
        row_a, row_b = find_row(*a, nprocs), find_row(*b, nprocs)
        if not row_a or not row_b:
            return "-"
        per = [x["loop_time"] / y["loop_time"] for x, y in zip(row_a["raw"], row_b["raw"])]
        return "%.2f [%.2f - %.2f]" % (statistics.median(per), min(per), max(per))

    goal_rows = [("ours wet / LIGGGHTS dry", ("ours", "wet"), ("liggghts", "dry")),
                 ("ours wet, newton on / LIGGGHTS dry", ("ours", "wet_newton"),
                  ("liggghts", "dry"))]
    out += ["", "Paired ratios (wall clock, per repetition): median [min - max]", "",
            "| ratio | 1 rank | 2 ranks |", "|---|---|---|"]
    for label, a, b in goal_rows:
        out.append("| %s | %s | %s |" % (label, paired(a, b, 1), paired(a, b, 2)))
    speedup = []
    for code, variant in (("ours", "wet"), ("liggghts", "wet"), ("ours", "dry"),
                          ("liggghts", "dry")):
        one, two = get(code, variant, 1, "us_per_particle_step"), get(code, variant, 2,
                                                                      "us_per_particle_step")
        if one and two:
            speedup.append("%s %s %.2f" % (code, variant, one / two))
    if speedup:
        out += ["", "2 ranks / 1 rank speed-up (wall): " + ", ".join(speedup)]
    instr = {(r["code"], r["variant"]): r["instructions_per_particle_step"] for r in rows
             if "instructions_per_particle_step" in r}
    if ("ours", "wet") in instr and ("liggghts", "dry") in instr:
        out += ["", "Instructions, ours wet / LIGGGHTS dry: %.2f; ours wet / LIGGGHTS wet: %s" % (
            instr[("ours", "wet")] / instr[("liggghts", "dry")],
            "%.2f" % (instr[("ours", "wet")] / instr[("liggghts", "wet")])
            if ("liggghts", "wet") in instr else "-")]
    if meta.get("case") == "drum":
        out += drum_markdown(meta, rows)
    return "\n".join(out) + "\n"


DRUM_SETTINGS = [
    ("beads", "the random fill of in.drum_settle (`in.compare_drum_fill`: 1000 x r = 0.92 mm "
     "filler + 1000 x r = 0.46 mm additive, glass 2500 kg/m^3)", "the same data file"),
    ("drum", "`region cylinder y 0 0 0.020 -0.010 0.010 side in` (exact cylinder, flat ends), "
     "`rotate v_theta` about the y axis, theta = omega t", "closed STL mesh `drum_stl.py` "
     "(%(segments)d x %(rings)d mantle facets x 2 + 2 x %(segments)d cap triangles = "
     "%(triangles)d, vertices at r = %(vertex_radius).7g m), `fix move/mesh ... rotate origin "
     "0 0 0 axis 0 1 0 period 2 pi / omega`"),
    ("rotation", "omega = sqrt(0.01 g / R) = 0.7004 rad/s (Froude number 0.01) from step 0 of "
     "the timed deck", "the same (period 8.971 s)"),
    ("wall law", "the particles' dry law (glass on glass), dry: ours *dry* `fix "
     "wall/gran/region`, *dry_fast* and *wet* `fix wall/gran/region/liquid ... liquid none`",
     "`fix wall/gran model hertz tangential history mesh`, mesh of material type 1 (glass), "
     "no cohesion"),
    ("settling", "own: %(nsettle)d steps of 2 us with `fix viscous 2e-5` in the resting drum, "
     "then 2000 free steps, dry law", "own: the same steps, fix and law"),
    ("dry law", "`hertz/material 5.4e8 0.6 0.25 damping coeff_restitution tangential mindlin "
     "NULL 0.9258 0.5`, no rolling", "`model hertz tangential history`, E = 5.4e8 Pa, "
     "nu = 0.25, e = 0.6, mu = 0.5, no rolling"),
    ("liquid", "film model, 5 wt.% water on the filler (`set_liquid`), none on the additive",
     "`surfaceLiquidContent` 0.125 on the filler, 0 on the additive"),
    ("bridge law", "Mikami, gamma = 0.0728 N/m, contact angle 0 / 60 deg, Lian rupture, r^3 "
     "split", "`cohesion easo/capillary/viscous`, viscosity 0, the same gamma and angles"),
    ("run", "dt = 2e-6 s, newton off, %(warm)d untimed + %(steps)d timed steps, "
     "`nve/sphere`, gravity", "the same"),
]


def drum_markdown(meta, rows):
    """The drum's settings table and the wall census of both codes' final dumps."""
    values = dict(meta.get("mesh") or {}, nsettle=meta["nsettle"], warm=meta["warm"],
                  steps=meta["steps"])
    out = ["", "Settings (decks: `in.compare_drum`, `liggghts/in.drum`, `liggghts/in.materials`):",
           "", "| | this package | LIGGGHTS 3.8 |", "|---|---|---|"]
    for key, ours, theirs in DRUM_SETTINGS:
        cells = [text % values if "%(" in text else text for text in (ours, theirs)]
        out.append("| %s | %s | %s |" % (key, cells[0], cells[1]))
    def med(code, variant, nprocs, key):
        for r in rows:
            if (r["code"], r["variant"], r["nprocs"]) == (code, variant, nprocs):
                if key == "instructions_per_particle_step":
                    return r.get(key)
                return r[key]["median"]
        return None

    out += ["", "LIGGGHTS with the mesh at rest carrying the rotation as its surface velocity "
            "(`surface_ang_vel`, no `fix move/mesh`), ratios of the medians, wall (CPU) "
            "[instructions]:", "", "| ratio | 1 rank | 2 ranks |", "|---|---|---|"]
    for label, a, b in (("ours wet / LIGGGHTS dry_surfvel", ("ours", "wet"),
                         ("liggghts", "dry_surfvel")),
                        ("ours wet / LIGGGHTS wet_surfvel", ("ours", "wet"),
                         ("liggghts", "wet_surfvel")),
                        ("ours dry_fast / LIGGGHTS dry_surfvel", ("ours", "dry_fast"),
                         ("liggghts", "dry_surfvel")),
                        ("LIGGGHTS dry / LIGGGHTS dry_surfvel (cost of move/mesh)",
                         ("liggghts", "dry"), ("liggghts", "dry_surfvel"))):
        cells = []
        for nprocs in (1, 2):
            wa, wb = med(*a, nprocs, "us_per_particle_step"), med(*b, nprocs,
                                                                  "us_per_particle_step")
            ca, cb = med(*a, nprocs, "cpu_us_per_particle_step"), \
                med(*b, nprocs, "cpu_us_per_particle_step")
            ia, ib = med(*a, nprocs, "instructions_per_particle_step"), \
                med(*b, nprocs, "instructions_per_particle_step")
            cell = "%.2f (%.2f)" % (wa / wb, ca / cb) if wa and wb else "-"
            if ia and ib:
                cell += " [%.2f]" % (ia / ib)
            cells.append(cell)
        out.append("| %s | %s | %s |" % (label, cells[0], cells[1]))
    out += ["", "Wall contacts of the final dumps (beads touching the ideal cylinder or its "
            "end caps or closer to them than %.0f um, which covers the facets' deviation from "
            "the cylinder; the same geometric count for both codes):" % (DRUM["wall_tol"] * 1e6),
            "",
            "| code | variant | ranks | mantle | end caps | mean overlap [m] |",
            "|---|---|---:|---:|---:|---:|"]
    for r in rows:
        if "wall_contacts_mantle" in r:
            out.append("| %s | %s | %d | %.0f | %.0f | %.3g |" % (
                r["code"], r["variant"], r["nprocs"], r["wall_contacts_mantle"],
                r["wall_contacts_caps"], r["wall_mean_overlap"]))
    return out


if __name__ == "__main__":
    sys.exit(main())
