"""The viscous-binder example as it is (a couple of seconds): examples/viscous-binder/
in.viscous_binder drops glass beads onto a wet wall (water, binders of 0.1 and 1 Pa s;
viscous_overlap yes and no; first impact and through the bridge) at 8 speeds, and
plot_restitution.py draws e_wet/e_dry against St and writes the table. Checked: the dry beads
rebound with e_dry = 0.9; the wet ones lose energy, the less the larger St; at equal speed the
more viscous liquid keeps less; water loses little; with viscous_overlap no the binders follow
lubrication theory (Ennis et al. through the bridge, the rebound leg only on a first impact)
and the overlap dashpot of viscous_overlap yes costs more; the rows agree with the reference
run of the example (restitution.16Dec26.txt)."""
import math
import os
import re
import subprocess
import sys
import tempfile
import unittest

from granliq_testing import SOURCE, assert_png, run_lammps

EXAMPLE = os.path.join(SOURCE, "examples", "viscous-binder")
SPEEDS = [0.5 * 25.0**(k / 7.0) for k in range(8)]
VISCOSITIES = (0.001, 0.1, 1.0)


def read_table(path):
    """header values (V, S_c, I's, e_dry) and rows keyed by (mu, overlap, series, v0)"""
    header, rows = None, {}
    with open(path) as handle:
        for line in handle:
            if line.startswith("# V ="):
                header = line
                continue
            if line.startswith("#") or not line.strip():
                continue
            w = line.split()
            key = (float(w[1]), w[2] == "yes", w[3], round(float(w[4]), 3))
            rows[key] = {"liquid": w[0], "St": float(w[5]), "ratio": float(w[6]),
                         "held": w[7] == "held"}
    return header, rows


def header_value(header, name):
    """the number after 'name = ' in the table's first line; name 'I(rebound' or 'I(approach'
    for the integrals, 'I(approach from h0 = 0.0001 m) = 3.4669'"""
    tail = r"[^)]*\) = " if name.startswith("I(") else " = "
    match = re.search(re.escape(name) + tail + r"([-+.0-9eE]+)", header)
    if match is None:
        raise ValueError("no %s in %s" % (name, header))
    return float(match.group(1))


class ViscousBinderExample(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name
        run_lammps(os.path.join(EXAMPLE, "in.viscous_binder"), 1, cls.dir, "log.viscous_binder")
        cls.plot = subprocess.run(
            ["/usr/bin/python3", os.path.join(EXAMPLE, "plot_restitution.py"),
             "log.viscous_binder", "viscous_binder.dump", "restitution.png", "--table",
             "restitution.txt"], cwd=cls.dir, check=True, timeout=300, capture_output=True,
            text=True)
        cls.header, cls.rows = read_table(os.path.join(cls.dir, "restitution.txt"))
        cls.ref_header, cls.ref_rows = read_table(os.path.join(EXAMPLE,
                                                               "restitution.16Dec26.txt"))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def series(self, mu, overlap, series):
        """(St, e_wet/e_dry, held) of one series, by increasing speed"""
        out = []
        for speed in SPEEDS:
            row = self.rows[(mu, overlap, series, round(speed, 3))]
            out.append((row["St"], row["ratio"], row["held"]))
        return out

    def test_every_bead_is_in_the_table(self):
        # 6 wet types x 2 series x 8 speeds; the dry beads give e_dry = 0.9 (the damping model
        # coeff_restitution of the Hertz contact)
        self.assertEqual(len(self.rows), 6 * 2 * len(SPEEDS))
        self.assertAlmostEqual(header_value(self.header, "mean e_dry"), 0.9, delta=2e-3)
        volume = header_value(self.header, "V")
        # 1 wt.% of a 1 mm glass bead, the cap facing the wall: a bridge of about 7e-12 m^3
        self.assertGreater(volume, 5e-12)
        self.assertLess(volume, 1e-11)

    def test_wet_restitution_rises_with_the_stokes_number(self):
        for mu in VISCOSITIES:
            for overlap in (True, False):
                for series in ("first_impact", "through_bridge"):
                    pts = self.series(mu, overlap, series)
                    what = "mu %g overlap %s %s" % (mu, overlap, series)
                    for st, ratio, held in pts:
                        self.assertLess(ratio, 1.0, what)
                        self.assertGreaterEqual(ratio, 0.0, what)
                        self.assertEqual(held, ratio == 0.0, what)
                    # held at the lowest speeds only, then strictly rising with St
                    free = [p for p in pts if not p[2]]
                    self.assertEqual(pts[len(pts) - len(free):], free, what)
                    for (st0, r0, _), (st1, r1, _) in zip(free, free[1:]):
                        self.assertGreater(st1, st0, what)
                        self.assertGreater(r1, r0, what)

    def test_more_viscous_keeps_less(self):
        for overlap in (True, False):
            for series in ("first_impact", "through_bridge"):
                water, binder, glycerol = (self.series(mu, overlap, series)
                                           for mu in VISCOSITIES)
                for w, b, g in zip(water, binder, glycerol):
                    what = "overlap %s %s St_water %g" % (overlap, series, w[0])
                    self.assertGreater(w[1], b[1], what)
                    self.assertGreaterEqual(b[1], g[1], what)
                    if not b[2]:
                        self.assertGreater(b[1], g[1], what)
                # the 1 Pa s binder holds most beads; water none
                self.assertTrue(all(not p[2] for p in water))
                self.assertTrue(glycerol[0][2])

    def test_water_loses_little(self):
        for overlap in (True, False):
            for series in ("first_impact", "through_bridge"):
                pts = self.series(0.001, overlap, series)
                self.assertGreater(pts[0][1], 0.95)     # 0.5 m/s: mostly capillary loss
                self.assertGreater(pts[-1][1], 0.99)    # 12.5 m/s, St = 7000

    def test_binders_follow_lubrication_theory_without_overlap_damping(self):
        # viscous_overlap no: e_wet/e_dry = 1 - (1 + 1/e_dry) I / St through the bridge (Ennis
        # et al., approach and rebound), 1 - I / (e_dry St) on a first impact (rebound only);
        # the points also carry the capillary force, which the curves leave out
        e_dry = header_value(self.header, "mean e_dry")
        i_in = header_value(self.header, "I(approach")
        i_out = header_value(self.header, "I(rebound")
        self.assertGreater(i_out, 3.0)
        self.assertLess(i_out, 4.0)
        st_c = {"through_bridge": (1.0 + 1.0 / e_dry) * 0.5 * (i_in + i_out),
                "first_impact": i_out / e_dry}
        compared = 0
        for mu in (0.1, 1.0):
            for series, critical in st_c.items():
                for st, ratio, held in self.series(mu, False, series):
                    what = "mu %g %s St %g" % (mu, series, st)
                    if st < 0.8 * critical:
                        self.assertTrue(held, what)
                    if st > 1.5 * critical:
                        self.assertAlmostEqual(ratio, 1.0 - critical / st, delta=0.03, msg=what)
                        compared += 1
        self.assertGreaterEqual(compared, 8)
        # the film held at min_gap acts as a dashpot in overlap: with viscous_overlap yes the
        # 0.1 Pa s binder keeps much less at every speed
        for series in st_c:
            for yes, no in zip(self.series(0.1, True, series), self.series(0.1, False, series)):
                if no[2]:
                    self.assertTrue(yes[2], series)
                elif not yes[2]:
                    self.assertLess(yes[1], no[1] - 0.1, series)

    def test_agrees_with_the_reference_run(self):
        # the same rows as the reference run, to the last digit printed (a margin for the
        # rounding of a value next to a printed digit's boundary)
        self.assertEqual(self.header, self.ref_header)
        self.assertEqual(sorted(self.rows), sorted(self.ref_rows))
        for key, row in self.rows.items():
            ref = self.ref_rows[key]
            self.assertEqual(row["held"], ref["held"], key)
            self.assertAlmostEqual(row["ratio"], ref["ratio"], delta=1.5e-4, msg=key)
            self.assertTrue(math.isclose(row["St"], ref["St"], rel_tol=1e-3), key)

    def test_plot_is_png(self):
        assert_png(self, os.path.join(self.dir, "restitution.png"), 40000)


if __name__ == "__main__":
    unittest.main(argv=sys.argv)
