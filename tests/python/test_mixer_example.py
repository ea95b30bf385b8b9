"""The vertical mixer example, shortened: examples/vertical-mixer/in.mixer (reduced variant,
2 x 2000 beads, tool walls with liquid bridges) fills and turns the tool on 2 ranks; its RSD
table obeys the sampling rules of compute rsd, the liquid budget is the filler's 5 wt.% and
stays constant, and plot_mixer.py draws the figures from the run's files."""
import math
import os
import subprocess
import tempfile
import unittest

from granliq_testing import SOURCE, assert_png, read_ave_time, read_thermo, run_lammps

MIXER = os.path.join(SOURCE, "examples", "vertical-mixer")
# 2000 filler beads, r = 0.92 mm, 5 wt.% water of density 1000 on glass of density 2500
FILLER_WATER = 2000 * 0.05 * 2500.0 / 1000.0 * 4.0 / 3.0 * math.pi * 0.00092 ** 3


class MixerExample(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name
        cls.log = run_lammps(os.path.join(MIXER, "in.mixer"), 2, cls.dir, "log.mixer",
                             {"tfill": 0.004, "trot": 0.002, "out": "short"})
        cls.plot = subprocess.run(
            ["/usr/bin/python3", os.path.join(MIXER, "plot_mixer.py"), "mixer.png",
             "short=short run"], cwd=cls.dir, check=True, timeout=300, capture_output=True,
            text=True)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_rsd_table_follows_the_sampling_rules(self):
        rows = read_ave_time(os.path.join(self.dir, "short.rsd.txt"))
        self.assertGreater(len(rows), 10)
        used_rows = 0
        for row in rows:
            # 16 samples, each used or excluded (fewer than min_count particles)
            self.assertEqual(row["c_mix[4]"] + row["c_mix[5]"], 16)
            if row["c_mix[4]"] == 0:
                # the bed is still falling through the samples: no sample, all measures 0
                self.assertEqual([row["c_mix[%d]" % k] for k in (1, 2, 3, 7, 8)], [0] * 5)
                continue
            used_rows += 1
            # random-mixture limit for the target fraction 0.5: sqrt(p (1 - p) / Z) / p
            self.assertAlmostEqual(row["c_mix[2]"], 1.0 / math.sqrt(row["c_mix[3]"]), places=5)
            self.assertGreaterEqual(row["c_mix[1]"], 0.0)
            self.assertLessEqual(row["c_mix[1]"], 1.0 + 1e-9)
            # the samples lie in the wet filler: their loading stays near its 5 % (bridges
            # move some water between filler beads, and to the dry additive)
            self.assertGreater(row["c_mix[7]"], 0.04)
            self.assertLess(row["c_mix[7]"], 0.06)
        self.assertGreater(used_rows, 10)

    def test_liquid_is_the_fillers_and_is_conserved(self):
        rows = read_thermo(self.log)
        self.assertGreater(len(rows), 3)
        totals = [row["v_liqsum"] for row in rows]
        self.assertAlmostEqual(totals[0] / FILLER_WATER, 1.0, places=6)
        for total in totals:
            self.assertAlmostEqual(total / totals[0], 1.0, places=7)

    def test_pictures_and_plots_are_png(self):
        names = sorted(f for f in os.listdir(self.dir) if f.endswith(".png"))
        for view in ("side", "bottom", "liquid"):
            self.assertEqual(len([n for n in names if n.startswith("short.%s." % view)]), 3)
        for name in names:
            assert_png(self, os.path.join(self.dir, name), 5000)
        self.assertIn("mixer.png", names)
        self.assertIn("RSD", self.plot.stdout)


if __name__ == "__main__":
    unittest.main()
