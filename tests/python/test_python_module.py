"""GRANULAR-LIQUID from Python through LAMMPS's own `lammps` module: the styles are there,
liquid set with set_liquid is seen through compute liquid/atom as numpy arrays."""
import math
import unittest

from lammps import LMP_STYLE_ATOM, LMP_TYPE_ARRAY, LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR, lammps


class PythonModule(unittest.TestCase):
    def setUp(self):
        self.lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])

    def tearDown(self):
        self.lmp.close()

    def test_styles_are_registered(self):
        for category, style in (("atom", "sphere/liquid"), ("compute", "liquid/atom"),
                                ("command", "set_liquid")):
            self.assertTrue(self.lmp.has_style(category, style), style)

    def test_liquid_seen_as_numpy_arrays(self):
        lmp = self.lmp
        lmp.commands_string("""
            units si
            atom_style sphere/liquid 151
            atom_modify map array
            region box block 0 0.01 0 0.01 0 0.01
            create_box 2 box
            create_atoms 1 single 0.002 0.002 0.002
            create_atoms 1 single 0.006 0.002 0.002
            create_atoms 2 single 0.002 0.006 0.006
            set type 1 diameter 0.00184
            set type 2 diameter 0.00092
            set type * density 2500
            set_liquid all mass_fraction 0.05 density 1000 type 1
            set_liquid all volume 1.0e-12 type 2 cap 0 0 1 30
            compute liq all liquid/atom density 1000
            compute points all liquid/atom lattice yes
            compute total all reduce sum c_liq[1]
            run 0 post no
        """)
        summary = lmp.numpy.extract_compute("liq", LMP_STYLE_ATOM, LMP_TYPE_ARRAY)
        points = lmp.numpy.extract_compute("points", LMP_STYLE_ATOM, LMP_TYPE_ARRAY)
        types = lmp.numpy.extract_atom("type")
        self.assertEqual(summary.shape, (3, 4))
        self.assertEqual(points.shape, (3, 151))
        filler_volume = 0.125 * 4.0 / 3.0 * math.pi * 0.00092 ** 3
        for i in range(3):
            self.assertAlmostEqual(summary[i, 0] / points[i].sum(), 1.0, places=14)
            if types[i] == 1:
                self.assertAlmostEqual(summary[i, 1], 0.05, places=15)
                self.assertAlmostEqual(summary[i, 0] / filler_volume, 1.0, places=12)
                self.assertEqual(summary[i, 2], 151)
            else:
                self.assertAlmostEqual(summary[i, 0] / 1.0e-12, 1.0, places=12)
                # a 30 degree cap holds about 151 (1 - cos 30)/2 = 10 points
                self.assertTrue(5 <= summary[i, 2] <= 15, summary[i, 2])
                self.assertAlmostEqual(summary[i, 3], summary[i, 2] / 151, places=15)
        total = lmp.extract_compute("total", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR)
        self.assertAlmostEqual(total / (2 * filler_volume + 1.0e-12), 1.0, places=12)


if __name__ == "__main__":
    unittest.main()
