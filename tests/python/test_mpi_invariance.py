"""Per-atom liquid and orientation are the same, by atom ID and bit for bit, whatever the
number of MPI ranks, and after a restart in the middle of the run. The deck moves wet
particles through a periodic box so that they migrate between ranks many times.

The particles here do not interact (pair_style zero): bit-for-bit equality across rank counts
holds only without forces, whose sums depend on the order of the neighbor lists. This test
proves the transport of the per-atom liquid and orientation (exchange, borders, sorting,
restart). Interacting wet particles with bridges forming and rupturing are compared across
1, 2 and 4 ranks and newton on/off, per atom to 1e-10, in test_pair_conservation.py
(test_per_atom_liquid_independent_of_ranks_and_newton) and test_compute_invariance.py."""
import math
import os
import tempfile
import unittest


from granliq_testing import read_dump as read_dump_any, run_lammps as run_deck, write_sphere_data


def run_lammps(deck, nprocs, workdir, **variables):
    run_deck(deck, nprocs, workdir, "log.%s.%d" % (variables.get("out", "run"), nprocs),
             variables, timeout=600)


def write_data_file(path):
    """512 beads on a jittered cubic lattice in a 2 cm periodic box; every other one is the
    small additive (r = 0.46 mm), the rest filler (r = 0.92 mm); glass, 2500 kg/m^3."""
    atoms = []
    for ix in range(8):
        for iy in range(8):
            for iz in range(8):
                atom_id = len(atoms) + 1
                jitter = [0.0002 * math.sin(atom_id * f) for f in (1.1, 2.3, 3.7)]
                pos = [0.0025 * (i + 0.5) + j for i, j in zip((ix, iy, iz), jitter)]
                kind = 1 if (ix + iy + iz) % 2 == 0 else 2
                atoms.append((kind, 0.00184 if kind == 1 else 0.00092, 2500, *pos))
    write_sphere_data(path, (0.02, 0.02, 0.02), atoms, title="filler and additive beads")


def read_dump(path):
    """Rows of the last snapshot keyed by atom ID, as the exact text LAMMPS wrote."""
    return read_dump_any(path, as_text=True)


class MpiInvariance(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name
        write_data_file(os.path.join(cls.dir, "data.migration"))
        for nprocs in (1, 2, 4):
            run_lammps("in.migration", nprocs, cls.dir, out="np%d" % nprocs, nsteps=2000)
        cls.reference = read_dump(os.path.join(cls.dir, "np1.dump"))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_reference_is_wet_and_has_moved(self):
        self.assertEqual(len(self.reference), 512)
        liquid = sum(float(row[6]) for row in self.reference.values())
        # filler beads at 5 wt.% (0.125 V_p each), additive beads with 2e-12 m^3 each
        filler_volume = 0.125 * 4.0 / 3.0 * 3.141592653589793 * 0.00092 ** 3
        nfiller = sum(1 for row in self.reference.values() if float(row[6]) > 1e-11)
        self.assertEqual(nfiller, 256)
        expected = nfiller * filler_volume + (512 - nfiller) * 2e-12
        self.assertAlmostEqual(liquid / expected, 1.0, places=12)
        # the additive's liquid sits on a cap: most of its lattice points are dry
        additive_wet = [sum(1 for v in row[11:] if float(v) > 0.0)
                        for row in self.reference.values() if len(row) > 11 and float(row[6]) < 3e-12]
        self.assertTrue(additive_wet)
        self.assertTrue(all(0 < n < 151 // 4 for n in additive_wet))
        # most atoms crossed a periodic boundary (and so the boundaries between ranks)
        crossed = sum(1 for row in self.reference.values() if any(int(v) != 0 for v in row[3:6]))
        self.assertGreater(crossed, 384)

    def test_two_and_four_ranks_are_bitwise_equal(self):
        for nprocs in (2, 4):
            rows = read_dump(os.path.join(self.dir, "np%d.dump" % nprocs))
            self.assertEqual(rows.keys(), self.reference.keys())
            for atom_id, row in self.reference.items():
                self.assertEqual(rows[atom_id], row, "atom %d on %d ranks" % (atom_id, nprocs))

    def test_large_lattice_migrates_intact(self):
        # N' = 1001: an atom carries more values than LAMMPS's default exchange headroom
        for nprocs in (1, 4):
            run_lammps("in.migration", nprocs, self.dir, out="big%d" % nprocs, nsteps=1000,
                       npoints=1001)
        one = read_dump(os.path.join(self.dir, "big1.dump"))
        four = read_dump(os.path.join(self.dir, "big4.dump"))
        self.assertEqual(len(next(iter(one.values()))), 6 + 1 + 4 + 1001)
        self.assertEqual(one, four)

    def test_restart_in_the_middle_continues_exactly(self):
        for nprocs in (1, 2):
            out = "half%d" % nprocs
            run_lammps("in.migration", nprocs, self.dir, out=out, restart_at=1000)
            run_lammps("in.migration_restart", nprocs, self.dir, out=out, nsteps=1000)
            rows = read_dump(os.path.join(self.dir, out + ".dump"))
            self.assertEqual(rows.keys(), self.reference.keys())
            for atom_id, row in self.reference.items():
                # orientation and liquid bitwise; positions too (same arithmetic after restart)
                self.assertEqual(rows[atom_id], row, "atom %d, restart on %d ranks" % (atom_id, nprocs))


if __name__ == "__main__":
    unittest.main()
