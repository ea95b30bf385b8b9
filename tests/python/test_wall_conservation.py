"""fix wall/gran/region/liquid conserves liquid: in a rotating drum of about 300 wet and dry
beads (pair style granular/liquid between them, the drum keeping a share of every ruptured
wall bridge), particles + pair bridges + wall bridges and reservoir stay constant to 1e-12
relative over 10^5 steps, on 1 and 2 MPI ranks and across a restart in the middle."""
import os
import subprocess
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
LMP = os.environ.get("GRANLIQ_LMP", "lmp")
MPIEXEC = os.environ.get("GRANLIQ_MPIEXEC", "mpirun")
NSTEPS = int(os.environ.get("GRANLIQ_CONSERVATION_STEPS", "100000"))


def run_lammps(deck, nprocs, workdir, name, **variables):
    cmd = [MPIEXEC, "--oversubscribe", "-np", str(nprocs), LMP, "-in", os.path.join(HERE, deck),
           "-log", name + ".log", "-screen", "none", "-nocite", "-var", "dir", HERE]
    variables.setdefault("out", name)
    for key, value in variables.items():
        cmd += ["-var", key, str(value)]
    proc = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, timeout=600)
    if proc.returncode != 0:
        with open(os.path.join(workdir, name + ".log")) as handle:
            tail = handle.read()[-3000:]
        raise RuntimeError("LAMMPS failed: %s\n%s\n%s" % (" ".join(cmd), proc.stderr, tail))
    return read_thermo(os.path.join(workdir, name + ".log"))


def read_thermo(logfile):
    """Thermo rows of all runs in a log: dicts keyed by column name."""
    rows, columns = [], None
    with open(logfile) as handle:
        for line in handle:
            words = line.split()
            if words and words[0] == "Step":
                columns = words
                continue
            if columns and len(words) == len(columns):
                try:
                    rows.append(dict(zip(columns, (float(w) for w in words))))
                except ValueError:
                    columns = None
            elif columns and words[:1] == ["Loop"]:
                columns = None
    return rows


class WallConservation(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name
        cls.runs = {n: run_lammps("in.wall_drum", n, cls.dir, "np%d" % n, nsteps=NSTEPS)
                    for n in (1, 2)}

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def assert_conserved(self, rows, label, reference=None):
        self.assertGreaterEqual(len(rows), 3, label)
        initial = reference if reference else rows[0]["c_budget[4]"]
        self.assertGreater(initial, 0.0)
        worst = 0.0
        for row in rows:
            # the budget's parts add up, the walls' part is this fix's bridges and reservoir
            parts = row["c_budget[1]"] + row["c_budget[2]"] + row["c_budget[3]"]
            self.assertLess(abs(parts - row["c_budget[4]"]) / initial, 1e-14, label)
            self.assertLess(abs(row["c_budget[3]"] - row["f_drum[2]"] - row["f_drum[3]"]),
                            1e-14 * initial, label)
            worst = max(worst, abs(row["c_budget[4]"] - initial) / initial)
        self.assertLess(worst, 1e-12, "%s: liquid drifts by %.3g relative" % (label, worst))
        return worst

    def test_drum_conserves_liquid_on_one_and_two_ranks(self):
        reference = self.runs[1][0]["c_budget[4]"]
        for nprocs, rows in self.runs.items():
            label = "%d ranks" % nprocs
            worst = self.assert_conserved(rows, label, reference)
            print("%s: largest relative drift %.3g" % (label, worst))
            last = rows[-1]
            self.assertEqual(last["Step"], NSTEPS, label)
            # wall bridges live at once, many formed and ruptured; pair bridges too
            self.assertGreater(last["f_drum[1]"], 50, label)
            self.assertGreater(last["f_drum[4]"], 100, label)
            self.assertGreater(last["f_drum[5]"], 10, label)
            self.assertGreater(last["c_pb[1]"], 100, label)
            # the drum took liquid from ruptured bridges (reservoir, or in its bridges again)
            self.assertGreater(max(r["f_drum[3]"] for r in rows), 0.0, label)

    def test_restart_in_the_middle_conserves_liquid(self):
        half = NSTEPS // 2
        first = run_lammps("in.wall_drum", 2, self.dir, "restart_first", restart_at=half,
                           out="restart")
        rows = run_lammps("in.wall_drum_restart", 2, self.dir, "restart_second",
                          nsteps=NSTEPS - half, out="restart")
        reference = self.runs[1][0]["c_budget[4]"]
        self.assert_conserved(rows, "after restart", reference)
        before = first[-1]
        self.assertEqual(before["Step"], half)
        self.assertEqual(rows[0]["Step"], half)
        # wall bridges, reservoir and counters come back as they were written
        for column in ("f_drum[1]", "f_drum[4]", "f_drum[5]"):
            self.assertEqual(rows[0][column], before[column], column)
        self.assertAlmostEqual(rows[0]["f_drum[2]"] / before["f_drum[2]"], 1.0, places=13)
        self.assertEqual(rows[0]["f_drum[3]"], before["f_drum[3]"])


if __name__ == "__main__":
    unittest.main()
