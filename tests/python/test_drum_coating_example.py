"""The spray-coating example, shortened: examples/drum-coating/in.coating runs with the film
model and with the lattice (settling, then rotation while the nozzle sprays and the beads
dry), plot_coating.py draws its plots and pictures of the lattice; the budget total stays zero
(the beads start dry) to round-off while liquid is sprayed and evaporates, the coating
uniformity and occupancy columns are filled, and on the lattice the liquid sits on the side of
the beads facing the nozzle."""
import os
import subprocess
import sys
import tempfile
import unittest

from granliq_testing import SOURCE, assert_png, read_ave_time, run_lammps

COATING = os.path.join(SOURCE, "examples", "drum-coating")
SHORT = {"tsettle": 0.002, "tspray": 0.004, "nimg": 1500, "nhist": 200}


class DrumCoatingExample(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name
        for name, npoints in (("film", 1), ("lattice", 151)):
            run_lammps(os.path.join(COATING, "in.coating"), 2, cls.dir, "log." + name,
                       dict(SHORT, npoints=npoints, out=name))
        cls.plot = subprocess.run(
            ["/usr/bin/python3", os.path.join(COATING, "plot_coating.py"), "film.history.txt",
             "lattice.history.txt", "lattice.final.dump", "coating"], cwd=cls.dir, check=True,
            timeout=300, capture_output=True, text=True)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_budget_holds_while_spraying_and_drying(self):
        for name in ("film", "lattice"):
            rows = read_ave_time(os.path.join(self.dir, name + ".history.txt"))
            self.assertGreater(len(rows), 5)
            last = rows[-1]
            sprayed = last["c_budget[7]"]
            self.assertGreater(sprayed, 1e-10, name)
            self.assertGreater(last["c_budget[9]"], 0.0, name)
            for row in rows:
                self.assertLess(abs(row["v_total"]), 1e-13 * sprayed, name)
                held = row["c_budget[1]"] + row["c_budget[2]"] + row["c_budget[3]"]
                gone = row["c_budget[8]"] + row["c_budget[9]"]
                if row["c_budget[7]"] == 0.0:
                    self.assertEqual(held + gone, 0.0, name)
                else:
                    self.assertAlmostEqual((held + gone) / row["c_budget[7]"], 1.0, places=12)
            self.assertGreater(last["c_cv[1]"], 0.0, name)
            self.assertGreater(last["c_occupancy"], 0.0, name)

    def test_lattice_liquid_faces_the_nozzle(self):
        line = [l for l in self.plot.stdout.splitlines() if l.startswith("lattice, last state")]
        self.assertEqual(len(line), 1, self.plot.stdout)
        facing = float(line[0].split("%")[0].split()[-1])
        self.assertGreater(facing, 75.0, line[0])

    def test_plots_are_png(self):
        for name in ("coating.history.png", "coating.lattice.png"):
            assert_png(self, os.path.join(self.dir, name), 20000)
        pictures = [f for f in os.listdir(self.dir) if f.endswith(".png") and ".liquid." in f]
        self.assertGreaterEqual(len(pictures), 4)


if __name__ == "__main__":
    unittest.main(argv=sys.argv)
