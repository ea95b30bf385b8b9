"""Spray nozzles and drying on a moving, sheared bed with real bridges, on 1, 2 and 4 MPI ranks
(in.spray): the budget's total (particles + bridges + walls + removed - added + to_walls +
evaporated - sprayed) stays constant to round-off while both nozzles spray and the beads
and their bridges dry (also with newton off on 2 ranks), the columns agree with the fixes'
own counts, and the per-atom lattice liquid is the same for every rank count."""
import os
import tempfile
import unittest

from granliq_testing import read_dump, read_thermo, run_lammps
from test_pair_conservation import write_bed

RANKS = (1, 2, 4)
PARTICLES, BRIDGES, WALLS, TOTAL, REMOVED, ADDED, SPRAYED, TO_WALLS, EVAPORATED = (
    "c_budget[%d]" % k for k in range(1, 10))


class SprayParallel(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        data = os.path.join(cls.tmp.name, "data.spray")
        write_bed(data, n=5, spacing=0.002)
        cls.rows, cls.dumps = {}, {}
        for nprocs in RANKS:
            out = "np%d" % nprocs
            log = run_lammps("in.spray", nprocs, cls.tmp.name, "log." + out,
                             {"data": data, "out": out}, timeout=900)
            cls.rows[nprocs] = read_thermo(log)
            cls.dumps[nprocs] = read_dump(os.path.join(cls.tmp.name, out + ".dump"),
                                          as_text=True)
        # newton off: two ranks hold each bridge across their boundary and dry it alike
        log = run_lammps("in.spray", 2, cls.tmp.name, "log.newton_off",
                         {"data": data, "out": "newton_off", "newton": "off"}, timeout=900)
        cls.newton_off = read_thermo(log)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_budget_total_is_constant(self):
        for nprocs, rows in self.rows.items():
            initial = rows[0][TOTAL]
            self.assertGreater(initial, 0.0)
            worst = max(abs(row[TOTAL] - initial) / initial for row in rows)
            self.assertLess(worst, 1e-13, "%d ranks: total drifts by %.3g" % (nprocs, worst))
            for row in rows:
                total = (row[PARTICLES] + row[BRIDGES] + row[WALLS] + row[REMOVED] - row[ADDED] +
                         row[TO_WALLS] + row[EVAPORATED] - row[SPRAYED])
                self.assertAlmostEqual(total / row[TOTAL], 1.0, places=13)

    def test_budget_holds_with_newton_off(self):
        rows = self.newton_off
        initial = rows[0][TOTAL]
        worst = max(abs(row[TOTAL] - initial) / initial for row in rows)
        self.assertLess(worst, 1e-13, "newton off: total drifts by %.3g" % worst)
        self.assertGreater(rows[-1]["f_dry[2]"], 0.0)
        self.assertGreater(rows[-1]["c_pb[1]"], 10)

    def test_sources_and_sinks_were_active(self):
        for nprocs, rows in self.rows.items():
            last = rows[-1]
            self.assertGreater(last["c_pb[1]"], 10, "bridges present")
            self.assertGreater(last["f_cone[2]"], 100, "cone drops on particles")
            self.assertGreater(last["f_fan[2]"], 10, "fan drops on particles")
            self.assertGreater(last[EVAPORATED], 0.0)
            # the budget's columns are the fixes' counts
            sprayed = last["f_cone[4]"] + last["f_fan[4]"]
            self.assertAlmostEqual(last[SPRAYED] / sprayed, 1.0, places=13)
            if last["f_cone[5]"] + last["f_fan[5]"] > 0.0:
                self.assertAlmostEqual(
                    last[TO_WALLS] / (last["f_cone[5]"] + last["f_fan[5]"]), 1.0, places=13)
            self.assertAlmostEqual(last[EVAPORATED] / last["f_dry"], 1.0, places=13)
            # both the lattice points and the bridges dried
            self.assertGreater(last["f_dry[1]"], 0.0)
            self.assertGreater(last["f_dry[2]"], 0.0)
            self.assertAlmostEqual((last["f_dry[1]"] + last["f_dry[2]"]) / last["f_dry"], 1.0,
                                   places=13)

    def test_same_drops_for_every_rank_count(self):
        reference = self.rows[1]
        for nprocs in RANKS[1:]:
            rows = self.rows[nprocs]
            self.assertEqual(len(rows), len(reference))
            for a, b in zip(rows, reference):
                for key in ("f_cone[1]", "f_cone[2]", "f_cone[3]", "f_fan[1]", "f_fan[2]",
                            "f_fan[3]"):
                    self.assertEqual(a[key], b[key], "%d ranks, step %d: %s" %
                                     (nprocs, a["Step"], key))

    def test_per_atom_liquid_does_not_depend_on_the_rank_count(self):
        # bit for bit: every rank draws the same rays, the first hit is found exactly (minimum
        # ray parameter, ties to the lower atom ID) and each atom's drops land in ray order
        reference = self.dumps[1]
        self.assertEqual(len(reference), 250)
        wet = sum(1 for values in reference.values() if any(float(v) > 0.0 for v in values))
        self.assertGreater(wet, 125)    # the 125 filler beads and some of the additive
        for nprocs in RANKS[1:]:
            dump = self.dumps[nprocs]
            self.assertEqual(sorted(dump), sorted(reference))
            differing = [atom_id for atom_id in reference if dump[atom_id] != reference[atom_id]]
            self.assertEqual(differing, [], "%d ranks: atoms whose lattice liquid differs" %
                             nprocs)


if __name__ == "__main__":
    unittest.main()
