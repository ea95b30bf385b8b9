"""Smoke test of bench/run_benchmarks.py: the harness runs end to end in --quick mode with
tiny sizes (one repetition, the bed cases, dry and film, 1 and 2 ranks) and writes a results
JSON with the expected keys, positive timings and memory, a Markdown table and a plot.
Nothing here asserts how fast anything is."""
import argparse
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
HARNESS = os.path.join(REPO, "bench", "run_benchmarks.py")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lmp", default=os.environ.get("GRANLIQ_LMP",
                                                        os.path.join(REPO, "build", "lmp")))
    parser.add_argument("--mpirun", default="mpirun")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as work:
        out = os.path.join(work, "smoke")
        cmd = [sys.executable, HARNESS, "--quick", "--reps", "1", "--steps", "100",
               "--cases", "bed,bed8k", "--variants", "dry,film", "--lmp", args.lmp,
               "--mpirun", args.mpirun, "--no-snapshot",
               "--workdir", work, "--out", out]
        print(" ".join(cmd), flush=True)
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=170)
        print(proc.stdout[-4000:])
        if proc.returncode != 0:
            print(proc.stderr[-4000:])
            return fail("harness exited with %d" % proc.returncode)
        for ext in (".json", ".md", ".png"):
            if not os.path.getsize(out + ext) > 0:
                return fail("no %s written" % ext)
        with open(out + ".json") as handle:
            res = json.load(handle)
        for key in ("meta", "cases", "configs", "ratios"):
            if key not in res:
                return fail("results lack %r" % key)
        variants = ("dry", "film")
        expected = {("bed", v, 1) for v in variants} | {("bed8k", v, p) for v in variants
                                                         for p in (1, 2)}
        seen = {(c["case"], c["variant"], c["nprocs"]) for c in res["configs"]}
        if seen != expected:
            return fail("configurations %s, expected %s" % (sorted(seen), sorted(expected)))
        for c in res["configs"]:
            label = "%s/%s/np%d" % (c["case"], c["variant"], c["nprocs"])
            for key in ("loop_time", "us_per_particle_step"):
                for stat in ("median", "min", "max"):
                    if not c[key][stat] > 0.0:
                        return fail("%s: %s %s = %r" % (label, key, stat, c[key][stat]))
            if c["steps"] != 100 or not c["atoms"] > 0:
                return fail("%s: %d steps, %d atoms" % (label, c["steps"], c["atoms"]))
            if not c.get("bytes_per_particle", 0.0) > 0.0:
                return fail("%s: no memory per particle" % label)
            for section in ("Pair", "Neigh", "Comm", "Modify"):
                if section not in c["breakdown"]:
                    return fail("%s: no %s time" % (label, section))
            if c["variant"] != "dry" and "bridges" not in c:
                return fail("%s: no bridge count" % label)
        labels = {r["label"] for r in res["ratios"]}
        if not any("film / dry" in l for l in labels) or not any("speed-up" in l for l in labels):
            return fail("ratios missing: %s" % sorted(labels))
        for r in res["ratios"]:
            if not r["value"] > 0.0 or "target" not in r or "met" not in r:
                return fail("bad ratio entry %r" % r)
    print("bench smoke: OK")
    return 0


def fail(message):
    print("FAIL:", message)
    return 1


if __name__ == "__main__":
    sys.exit(main())
