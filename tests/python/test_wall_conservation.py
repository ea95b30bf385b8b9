"""fix wall/gran/region/liquid conserves liquid: in a rotating drum of about 300 wet and dry
beads (pair style granular/liquid between them, the drum keeping a share of every ruptured
wall bridge), particles + pair bridges + wall bridges and reservoir stay constant to 1e-12
relative over 10^5 steps, on 1 and 2 MPI ranks and across a restart in the middle; also with
the viscous force of a binder on all bridges (viscosity 0.1 Pa s, issue 17), which moves the
particles differently but leaves the liquid as it is."""
import os
import tempfile
import unittest

from granliq_testing import HERE, read_thermo, run_lammps as run_deck

NSTEPS = int(os.environ.get("GRANLIQ_CONSERVATION_STEPS", "100000"))
# the viscous run: the filling and the first 10^4 steps of rotation (bridges to the drum and
# between beads forming all the time); a shorter run keeps the test's time
VISCOUS_STEPS = min(20000, NSTEPS)
VISCOUS = "viscosity 0.1 min_gap 1e-6"


def run_lammps(deck, nprocs, workdir, name, **variables):
    variables.setdefault("out", name)
    variables["dir"] = HERE
    return read_thermo(run_deck(deck, nprocs, workdir, name + ".log", variables))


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

    def test_viscous_bridges_conserve_liquid(self):
        rows = run_lammps("in.wall_drum", 2, self.dir, "viscous", nsteps=VISCOUS_STEPS,
                          viscous=VISCOUS)
        reference = self.runs[1][0]["c_budget[4]"]
        worst = self.assert_conserved(rows, "viscous", reference)
        print("viscous: largest relative drift %.3g" % worst)
        last = rows[-1]
        self.assertEqual(last["Step"], VISCOUS_STEPS)
        self.assertGreater(last["c_pb[3]"], 100)
        self.assertGreater(last["f_drum[4]"], 10)
        # the viscous force acted: the liquid is elsewhere than without it at the same step
        plain = {row["Step"]: row for row in self.runs[2]}[VISCOUS_STEPS]
        self.assertNotEqual(last["c_budget[1]"], plain["c_budget[1]"])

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
