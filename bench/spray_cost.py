#!/usr/bin/env python3
"""Wall time of the acting steps of fix liquid/spray (issue 18): decks/in.spray_cost on 1 and
2 MPI ranks for 10, 100 and 1000 drops per acting step on a block of 16^3 = 4096 beads (with
--periodic also periodic in x and y, the rays following 0 and 1 periodic images); prints
a Markdown table of the milliseconds per acting step the fix reports (rank 0's wall clock,
including the one MPI_Allreduce of the step; the fastest of --reps runs). Usage:
    python3 bench/spray_cost.py [--lmp build/lmp] [--mpirun mpirun] [--n 16] [--periodic]"""
import argparse
import os
import re
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lmp", default=os.path.join(HERE, "..", "build", "lmp"))
    parser.add_argument("--mpirun", default="mpirun")
    parser.add_argument("--n", type=int, default=16)
    parser.add_argument("--reps", type=int, default=3, help="runs per case; the fastest counts")
    parser.add_argument("--periodic", action="store_true",
                        help="also the periodic block with images 0 and 1")
    args = parser.parse_args()
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    rows = []
    cases = [("f", 1)] + ([("p", 0), ("p", 1)] if args.periodic else [])
    with tempfile.TemporaryDirectory() as work:
        for bnd, images in cases:
            for nprocs in (1, 2):
                for ndrops in (10, 100, 1000):
                    times = []
                    for _ in range(args.reps):
                        log = os.path.join(work, "log.%d.%d" % (nprocs, ndrops))
                        cmd = [args.mpirun, "--oversubscribe", "-np", str(nprocs), args.lmp,
                               "-in", os.path.join(HERE, "decks", "in.spray_cost"), "-var",
                               "ndrops", str(ndrops), "-var", "n", str(args.n), "-var", "bnd",
                               bnd, "-var", "images", str(images), "-log", log, "-screen",
                               "none"]
                        subprocess.run(cmd, check=True, env=env, cwd=work)
                        with open(log) as handle:
                            text = handle.read()
                        match = re.search(r"Fix liquid/spray s: (\d+) acting steps with (\d+) "
                                          r"drops.*\(([0-9.eE+-]+) ms per acting step", text)
                        times.append(float(match.group(3)))
                    rows.append((bnd, images, nprocs, ndrops, min(times)))
    print("| boundary x y | images | ranks | beads | drops per acting step | ms per acting step "
          "| us per drop |")
    print("|---|---|---|---|---|---|---|")
    for bnd, images, nprocs, ndrops, ms in rows:
        print("| %s | %d | %d | %d | %d | %.3f | %.2f |" % (bnd, images, nprocs, args.n ** 3,
                                                          ndrops, ms, 1e3 * ms / ndrops))


if __name__ == "__main__":
    main()
