"""The main job's pieces, shortened: examples/drum/in.drum runs (filling, then rotation of
the drum with liquid bridges between particles and to the wall), writes its pictures, and
plot_drum.py draws its history; the pictures and plot are real PNG files and the liquid
budget (particles + pair bridges + wall bridges) is conserved to 1e-12 relative."""
import os
import subprocess
import tempfile
import unittest

from granliq_testing import SOURCE, assert_png, read_ave_time, run_lammps

DRUM = os.path.join(SOURCE, "examples", "drum")


class DrumExample(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name
        run_lammps(os.path.join(DRUM, "in.drum"), 2, cls.dir, "log.drum",
                   {"tfill": 0.01, "trot": 0.004, "nimg": 2500})
        subprocess.run(["/usr/bin/python3", os.path.join(DRUM, "plot_drum.py"),
                        "drum.history.txt", "drum.history.png"], cwd=cls.dir, check=True,
                       timeout=300)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def assert_png(self, name):
        assert_png(self, os.path.join(self.dir, name), 5000)

    def test_pictures_and_plot_are_png(self):
        pictures = sorted(f for f in os.listdir(self.dir) if f.endswith(".png"))
        types = [f for f in pictures if f.startswith("drum.type.")]
        liquid = [f for f in pictures if f.startswith("drum.liquid.")]
        self.assertGreaterEqual(len(types), 2)
        self.assertEqual(len(types), len(liquid))
        for name in types + liquid + ["drum.history.png"]:
            self.assert_png(name)

    def test_liquid_budget_is_conserved(self):
        rows = read_ave_time(os.path.join(self.dir, "drum.history.txt"))
        self.assertGreater(len(rows), 5)
        initial = rows[0]["v_liqsum"]
        # 1000 filler beads with 5 wt.% water: 0.125 V_p each
        self.assertAlmostEqual(initial / (1000 * 0.125 * 4.0 / 3.0 * 3.141592653589793 *
                                          0.00092 ** 3), 1.0, places=9)
        for row in rows:
            self.assertLess(abs(row["v_liqsum"] - initial) / initial, 1e-12)
        # bridges between particles and to the wall formed during the short run
        self.assertGreater(max(row["c_bridges[1]"] for row in rows), 0)
        self.assertGreater(max(row["f_wall[1]"] for row in rows), 0)

    def test_compare_drum_reads_the_runs(self):
        """compare_drum.py (the validation's comparisons) draws two runs and prints a_j at
        the end of the rotation as the history holds it; a label may contain '='."""
        result = subprocess.run(
            ["/usr/bin/python3", os.path.join(DRUM, "compare_drum.py"), "compare.png",
             "--tfill", "0.01", "a=b=drum.history.txt", "second=drum.history.txt"],
            cwd=self.dir, check=True, timeout=300, capture_output=True, text=True)
        self.assert_png("compare.png")
        rows = read_ave_time(os.path.join(self.dir, "drum.history.txt"))
        printed = [line for line in result.stdout.splitlines() if "a_j [%]" in line]
        self.assertEqual(len(printed), 2)
        self.assertTrue(printed[0].startswith("a=b "))
        last_a_j = float(printed[0].split()[-1])
        self.assertAlmostEqual(last_a_j, 100 * rows[-1]["v_a_j"], delta=1e-3 * last_a_j + 1e-9)
        self.assertIn("budget drift", result.stdout)


if __name__ == "__main__":
    unittest.main()
