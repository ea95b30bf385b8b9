#!/usr/bin/env python3
"""Instruction profile of the liquid path with valgrind --tool=callgrind (deterministic
instruction counts, unlike timings on a shared machine).

Runs bench/decks/in.bed on the settled 2000-bead bed (or, with --case drum, in.drum on the
settled drum; both cached by run_benchmarks.py in the work directory) for the variants
given, counting only inside Verlet::run (the timed loop: warm-up + timed steps; not the
setup, which for the default neck transfer builds Young-Laplace tables), and prints per variant: instructions per particle-step, the pair
style (inclusive and self), the dry contact model, check_contact, the capillary force law,
process_events/gather/MPI_Allgather, neighbors per atom and call counts.

    python3 bench/profile_callgrind.py [--variants dry,empty,film,lat151,lat1001] [--steps 200]
        [--workdir /tmp/granliq_bench] [--lmp build/lmp] [--json out.json]

Slow (valgrind: ~50x) but cheap in wall time for 200 steps of 2000 beads; setup of the
tables under valgrind takes minutes per wet variant.
"""
import argparse
import json
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import run_benchmarks as rb  # noqa: E402

FUNCS = {
    "pair_granular": r"LAMMPS_NS::PairGranular::compute\(int, int\)",
    "pair_liquid": r"LAMMPS_NS::PairGranularLiquid::compute\(int, int\)",
    "calculate_forces": r"LAMMPS_NS::Granular_NS::GranularModel::calculate_forces\(\)",
    "check_contact": r"LAMMPS_NS::Granular_NS::GranularModel::check_contact\(\)",
    "capillary": r"LAMMPS_NS::PairGranularLiquid::capillary_force\(",
    "mikami": r"GranularLiquid::mikami_pp_fstar\(",
    "viscous": r"LAMMPS_NS::PairGranularLiquid::add_viscous_force\(",
    "viscous_normal": r"GranularLiquid::viscous_normal_force\(",
    "viscous_tangential": r"GranularLiquid::viscous_tangential_coefficient\(",
    "process_events": r"LAMMPS_NS::PairGranularLiquid::process_events\(\)",
    "gather": r"LAMMPS_NS::PairGranularLiquid::gather\(",
    "allgather": r"PMPI_Allgather ",
    "is_master_copy": r"LAMMPS_NS::PairGranularLiquid::is_master_copy\(",
    "take_cap": r"LAMMPS_NS::PairGranularLiquid::take_cap\(",
    "deposit": r"LAMMPS_NS::PairGranularLiquid::deposit\(",
    "nve_bpm": r"LAMMPS_NS::FixNVEBPMSphere::initial_integrate\(",
    "wall": r"LAMMPS_NS::FixWallGran::post_force\(",
    "forward_comm": r"LAMMPS_NS::CommBrick::forward_comm\(",
}


def annotate(path, inclusive):
    cmd = ["callgrind_annotate", "--threshold=100"] + (["--inclusive=yes"] if inclusive else []) \
        + [path]
    text = subprocess.run(cmd, capture_output=True, text=True).stdout
    total = int(re.search(r"([\d,]+) \(100.0%\)\s+PROGRAM TOTALS", text).group(1).replace(",", ""))
    values = {}
    for key, pattern in FUNCS.items():
        for line in text.splitlines():
            if re.search(pattern, line):
                values[key] = int(line.split()[0].replace(",", ""))
                break
    return total, values


def calls(path, callee):
    """Number of calls of a function (sum over its callers) from callgrind_annotate's tree."""
    text = subprocess.run(["callgrind_annotate", "--tree=caller", "--threshold=100", path],
                          capture_output=True, text=True).stdout
    n, block = 0, []
    for line in text.splitlines():
        if not line.strip():
            block = []
            continue
        if "*  " in line and re.search(callee, line):
            n += sum(int(m.replace(",", "")) for b in block
                     for m in re.findall(r"\(([\d,]+)x\)", b))
        block.append(line)
    return n


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--variants", default="dry,empty,film,lat151,lat1001")
    parser.add_argument("--case", default="bed", choices=["bed", "drum"])
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--warm", type=int, default=20)
    parser.add_argument("--workdir", default=os.path.join(os.environ.get("TMPDIR", "/tmp"),
                                                          "granliq_bench"))
    parser.add_argument("--lmp", default=os.path.join(rb.REPO, "build", "lmp"))
    parser.add_argument("--reuse", action="store_true", help="use existing callgrind outputs")
    parser.add_argument("--json", default=None)
    args = parser.parse_args()
    os.makedirs(args.workdir, exist_ok=True)
    cfg = dict(rb.CASES[args.case])
    runner = rb.Runner(os.path.abspath(args.lmp), "mpirun", args.workdir, False)
    data = rb.settle(runner, args.case, cfg, False)
    env = dict(runner.env)
    rows = []
    for variant in args.variants.split(","):
        spec = rb.variant_spec(variant)
        prefix = "" if args.case == "bed" else args.case + "."
        out = os.path.join(args.workdir, "callgrind.%s%s.out" % (prefix, variant))
        log = os.path.join(args.workdir, "callgrind.%s%s.log" % (prefix, variant))
        if not (args.reuse and os.path.exists(out)):
            cmd = ["valgrind", "--tool=callgrind", "--toggle-collect=LAMMPS_NS::Verlet::run*",
                   "--callgrind-out-file=" + out, runner.lmp, "-in",
                   os.path.join(rb.DECKS, cfg["deck"]), "-log", log, "-screen", "none", "-nocite",
                   "-var", "dir", rb.DECKS, "-var", "data", data, "-var", "nwarm", str(args.warm),
                   "-var", "nsteps", str(args.steps)]
            for key, value in spec.items():
                cmd += ["-var", key, str(value)]
            print(" ".join(cmd), flush=True)
            subprocess.run(cmd, env=env, check=True, capture_output=True)
        total, incl = annotate(out, True)
        _, excl = annotate(out, False)
        text = open(log).read()
        neigh = float(re.findall(r"Ave neighs/atom = ([\d.]+)", text)[-1])
        atoms = int(rb.LOOP_RE.findall(text)[-1][3])
        steps = args.steps + args.warm
        pair = "pair_granular" if spec["style"] == "dry" else "pair_liquid"
        row = {"variant": variant, "npoints": spec["npoints"], "atoms": atoms, "steps": steps,
               "neighbors_per_atom": neigh, "total_ir": total,
               "ir_per_particle_step": total / (atoms * steps),
               "pair_inclusive": incl.get(pair, 0), "pair_self": excl.get(pair, 0),
               "inclusive": incl, "self": excl,
               "capillary_calls": calls(out, FUNCS["capillary"]) if "capillary" in incl else 0}
        rows.append(row)
    print("| variant | neighbors / atom | Ir / particle-step | pair incl. | pair self | "
          "dry model | check_contact | capillary force (calls/step, Ir/call) | "
          "viscous force | process_events | MPI_Allgather | is_master_copy |")
    print("|---|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|")
    for r in rows:
        ps = r["atoms"] * r["steps"]
        f = lambda v: "%.0f" % (v / ps)
        cap = r["inclusive"].get("capillary", 0)
        ncap = r["capillary_calls"]
        print("| %s | %.2f | %.0f | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["variant"], r["neighbors_per_atom"], r["ir_per_particle_step"],
            f(r["pair_inclusive"]), f(r["pair_self"]),
            f(r["inclusive"].get("calculate_forces", 0)),
            f(r["inclusive"].get("check_contact", 0)),
            ("%s (%.0f, %.0f)" % (f(cap), ncap / r["steps"], cap / ncap)) if ncap else "-",
            f(r["inclusive"].get("viscous", 0)), f(r["inclusive"].get("process_events", 0)), f(r["inclusive"].get("allgather", 0)),
            f(r["inclusive"].get("is_master_copy", 0))))
    print("(all Ir columns: instructions per particle-step; pair self = the force loops "
          "themselves, passes 1 and 2, without the functions they call)")
    if args.json:
        with open(args.json, "w") as handle:
            json.dump(rows, handle, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
