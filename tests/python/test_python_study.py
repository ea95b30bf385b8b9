"""examples/python-study/study.py in --quick mode: a dry fill of 300 + 300 beads written with
write_data, then two drum cases (film N' = 1 and lattice N' = 75) driven in chunks through the
LAMMPS Python module. Checks that the figures exist and are PNG files, that every case wrote
its time series, and that the liquid (particles + bridges + walls) stayed constant to 1e-12
relative while bridges formed."""
import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest

from granliq_testing import SOURCE, assert_png

STUDY = os.path.join(SOURCE, "examples", "python-study", "study.py")


class PythonStudy(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="granliq_study_")
        cls.out = cls.tmp.name
        cls.proc = subprocess.run([sys.executable, STUDY, "--quick", "--out", cls.out],
                                  capture_output=True, text=True, timeout=300)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_01_runs(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stdout + self.proc.stderr)

    def test_02_figures_are_png(self):
        for name in ("study.a_j.png", "study.y_w.png"):
            assert_png(self, os.path.join(self.out, name), 1000)

    def test_03_time_series(self):
        with open(os.path.join(self.out, "summary.json")) as handle:
            summary = json.load(handle)
        self.assertEqual(sorted(summary["cases"]), ["n1_a60", "n75_a60"])
        for name, case in summary["cases"].items():
            with open(os.path.join(self.out, "case.%s.csv" % name)) as handle:
                rows = list(csv.DictReader(handle))
            self.assertGreaterEqual(len(rows), 5, name)
            self.assertEqual(float(rows[-1]["step"]), 300.0, name)
            self.assertGreater(max(float(r["bridges"]) for r in rows), 0, name)
            for r in rows:
                self.assertTrue(0.0 <= float(r["a_j"]) <= 1.0)
                self.assertTrue(0.0 <= float(r["y_w"]) <= 1.0)

    def test_04_liquid_conserved(self):
        with open(os.path.join(self.out, "summary.json")) as handle:
            summary = json.load(handle)
        for name in summary["cases"]:
            with open(os.path.join(self.out, "case.%s.csv" % name)) as handle:
                rows = list(csv.DictReader(handle))
            total0 = float(rows[0]["total"])
            self.assertGreater(total0, 0.0)
            # liquid moved into bridges, and the sum of the holders is the total
            self.assertGreater(max(float(r["in_bridges"]) for r in rows), 0.0, name)
            for r in rows:
                total = float(r["total"])
                self.assertLess(abs(total - total0) / total0, 1e-12, name)
                parts = float(r["particles"]) + float(r["in_bridges"]) + float(r["on_walls"])
                self.assertLess(abs(parts - total) / total0, 1e-12, name)
            self.assertLess(summary["cases"][name]["budget_rel_drift"], 1e-12, name)


if __name__ == "__main__":
    unittest.main()
