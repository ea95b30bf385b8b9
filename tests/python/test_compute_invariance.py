"""compute rsd, liquid/occupancy, liquid/fraction and liquid/budget give the same numbers on
1, 2 and 4 MPI ranks (sample centres and counts bit for bit, liquid sums to round-off), and
defining them does not change the simulation: the run with and without them writes the same
dump, bit for bit. The deck in.computes moves wet beads through a periodic box so that they
cross rank boundaries and move between samples; the filler beads collide through pair_style
granular/liquid, so bridges form and rupture (the additive's caps are left alone)."""
import math
import os
import tempfile
import unittest

from granliq_testing import HERE, run_lammps as run_deck, write_sphere_data

# columns of the global file (after the step): three compute rsd blocks of 9, then
# liquid/occupancy (3), liquid/fraction (3), liquid/budget (9)
RSD_BLOCK = 9
RSD_LIQUID_COLUMNS = (6, 7)    # mean and standard deviation of the sample loading
NGLOBAL = 3 * RSD_BLOCK + 3 + 3 + 9


def exact_global_columns():
    """Columns derived from integer counts only: equal bit for bit on any rank count."""
    exact = []
    for block in range(3):
        exact += [block * RSD_BLOCK + k for k in range(RSD_BLOCK) if k not in RSD_LIQUID_COLUMNS]
    exact += [3 * RSD_BLOCK + k for k in range(3)]    # occupancy
    return exact


def run_lammps(nprocs, workdir, **variables):
    variables.setdefault("measures_file", os.path.join(HERE, "in.computes_measures"))
    run_deck("in.computes", nprocs, workdir, "log.%s" % variables["out"], variables, timeout=600)


def write_data_file(path):
    """512 beads on a jittered cubic lattice in a 2 cm periodic box, filler (r = 0.92 mm) or
    additive (r = 0.46 mm) by a hash of the atom ID; glass, 2500 kg/m^3."""
    atoms = []
    for ix in range(8):
        for iy in range(8):
            for iz in range(8):
                atom_id = len(atoms) + 1
                jitter = [0.0002 * math.sin(atom_id * f) for f in (1.3, 2.9, 3.1)]
                pos = [0.0025 * (i + 0.5) + j for i, j in zip((ix, iy, iz), jitter)]
                kind = 2 if (atom_id * 7919) % 13 < 6 else 1
                atoms.append((kind, 0.00184 if kind == 1 else 0.00092, 2500, *pos))
    write_sphere_data(path, (0.02, 0.02, 0.02), atoms, title="filler and additive beads")


def read_global(path):
    """{step: [values]} of a fix ave/time file in scalar mode, as the exact text written."""
    rows = {}
    with open(path) as handle:
        for line in handle:
            if line.startswith("#") or not line.strip():
                continue
            words = line.split()
            rows[int(words[0])] = words[1:]
    return rows


def read_vector(path):
    """{step: [[row values]]} of a fix ave/time file in vector mode."""
    blocks = {}
    with open(path) as handle:
        lines = [line for line in handle if not line.startswith("#") and line.strip()]
    i = 0
    while i < len(lines):
        step, nrows = (int(w) for w in lines[i].split()[:2])
        blocks[step] = [lines[i + 1 + r].split()[1:] for r in range(nrows)]
        i += 1 + nrows
    return blocks


def read_dump(path):
    with open(path) as handle:
        lines = handle.read().splitlines()
    start = max(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS")) + 1
    return {int(line.split()[0]): line.split()[1:] for line in lines[start:]}


class ComputeInvariance(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name
        write_data_file(os.path.join(cls.dir, "data.computes"))
        for nprocs in (1, 2, 4):
            run_lammps(nprocs, cls.dir, out="with%d" % nprocs, measures=1, nsteps=1000)
        for nprocs in (1, 2):
            run_lammps(nprocs, cls.dir, out="without%d" % nprocs, measures=0, nsteps=1000)
        cls.reference = read_global(os.path.join(cls.dir, "with1.global"))
        cls.samples = read_vector(os.path.join(cls.dir, "with1.samples"))
        cls.bridges = read_global(os.path.join(cls.dir, "with1.bridges"))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_reference_is_meaningful(self):
        self.assertEqual(sorted(self.reference), list(range(0, 1001, 100)))
        for step, row in self.reference.items():
            self.assertEqual(len(row), NGLOBAL)
            values = [float(v) for v in row]
            self.assertGreater(values[0], 0.0, "RSD of the random samples, step %d" % step)
            self.assertEqual(values[3] + values[4], 16.0)    # used + excluded samples
            self.assertEqual(values[RSD_BLOCK + 3] + values[RSD_BLOCK + 4], 64.0)    # 4^3 cells
            self.assertEqual(values[2 * RSD_BLOCK + 3], 2.0)
            self.assertGreater(values[27], 0.0)    # occupancy of the additive: its caps
            self.assertLess(values[27], 0.5)
            # budget: particles and bridges hold the liquid (no walls), and it is conserved
            budget = values[33:42]
            in_bridges = float(self.bridges[step][1])    # compute pair granular/liquid
            if in_bridges > 0.0:
                self.assertAlmostEqual(budget[1] / in_bridges, 1.0, places=12)
            else:
                self.assertEqual(budget[1], 0.0)
            self.assertEqual(budget[2], 0.0)
            self.assertAlmostEqual((budget[0] + budget[1]) / budget[3], 1.0, places=14)
            # nothing removed with particles, nothing added after the start
            self.assertEqual(budget[4], 0.0)
            self.assertEqual(budget[5], 0.0)
            # no spray, no drying
            self.assertEqual(budget[6:9], [0.0, 0.0, 0.0])
            first = [float(v) for v in self.reference[0]]
            self.assertAlmostEqual(budget[3] / first[36], 1.0, places=13)
            # liquid/fraction: the additive holds its 2e-12 m^3 caps, of all liquid in the box
            self.assertAlmostEqual(values[31] / (values[28] * 2e-12), 1.0, places=13)
            self.assertAlmostEqual(values[32] / budget[3], 1.0, places=12)
            self.assertAlmostEqual(values[30], values[31] / values[32], places=15)
        # bridges live at some of the steps, and some formed and ruptured
        self.assertGreater(max(float(row[0]) for row in self.bridges.values()), 0.0)
        self.assertGreater(float(self.bridges[1000][2]), 10)
        self.assertGreater(float(self.bridges[1000][3]), 10)
        # the beads move between samples: the sample compositions change over time
        self.assertNotEqual(self.reference[0][0], self.reference[1000][0])
        # the sample spheres stay where they were drawn
        centres = [[row[4:7] for row in block] for block in self.samples.values()]
        self.assertTrue(all(c == centres[0] for c in centres))

    def test_two_and_four_ranks_give_the_same_numbers(self):
        exact = exact_global_columns()
        for nprocs in (2, 4):
            rows = read_global(os.path.join(self.dir, "with%d.global" % nprocs))
            self.assertEqual(rows.keys(), self.reference.keys())
            for step, ref in self.reference.items():
                for col in range(NGLOBAL):
                    if col in exact:
                        self.assertEqual(rows[step][col], ref[col],
                                         "column %d, step %d, %d ranks" % (col, step, nprocs))
                    else:
                        a, b = float(rows[step][col]), float(ref[col])
                        self.assertLessEqual(abs(a - b), 1e-12 * max(abs(a), abs(b), 1e-300),
                                             "column %d, step %d, %d ranks" % (col, step, nprocs))
            # the bridge counts exactly, their liquid to round-off
            bridges = read_global(os.path.join(self.dir, "with%d.bridges" % nprocs))
            self.assertEqual(bridges.keys(), self.bridges.keys())
            for step, ref in self.bridges.items():
                for col in (0, 2, 3):
                    self.assertEqual(bridges[step][col], ref[col], "step %d, %d ranks" % (step, nprocs))
                a, b = float(bridges[step][1]), float(ref[1])
                self.assertLessEqual(abs(a - b), 1e-12 * max(abs(a), abs(b), 1e-300))
            samples = read_vector(os.path.join(self.dir, "with%d.samples" % nprocs))
            self.assertEqual(samples.keys(), self.samples.keys())
            for step, block in self.samples.items():
                for ref_row, row in zip(block, samples[step]):
                    # q, Z, used and the centre exactly; the loading to round-off
                    for col in (0, 1, 2, 4, 5, 6):
                        self.assertEqual(row[col], ref_row[col])
                    a, b = float(row[3]), float(ref_row[3])
                    self.assertLessEqual(abs(a - b), 1e-12 * max(abs(a), abs(b), 1e-300))

    def test_computes_do_not_change_the_run(self):
        for nprocs in (1, 2):
            with_computes = read_dump(os.path.join(self.dir, "with%d.dump" % nprocs))
            without = read_dump(os.path.join(self.dir, "without%d.dump" % nprocs))
            self.assertEqual(len(with_computes), 512)
            self.assertEqual(with_computes.keys(), without.keys())
            for atom_id, row in without.items():
                self.assertEqual(with_computes[atom_id], row,
                                 "atom %d, %d ranks" % (atom_id, nprocs))


if __name__ == "__main__":
    unittest.main()
