"""Normal impact through a viscous liquid bridge (issue 17), sphere onto a wet wall (fix
wall/gran/liquid) and sphere onto a wet sphere (pair_style granular/liquid, both free),
for several viscous Stokes numbers St = m* v0 / (6 pi mu R*^2) (m* = reduced mass, R* =
reduced radius; St = m v0 / (6 pi mu R^2) at the wall). No capillary force (surface
tension 0), linear spring-dashpot contact (hooke, damping velocity), the bridge made before
the approach starts at the gap h0 (in.viscous_drop).

1. The relative speed after the bridge has ruptured equals the momentum balance of the
   lubrication force integrated over approach and rebound, computed here from the formulas
   of docs/liquid_bridge_models.rst, not from the package:
     m* dv = -6 pi mu R*^2 (1 - h/H)^2 / h_eff dh,  h_eff = max(h, s0), H^2 = h_eff^2 + V/(pi R*)
   in closed form (G below), each leg from h0 (or the rupture distance S_c) down to s0, plus
   the stretch 0 < h < s0 where the film is held at s0; in contact the held film acts as a
   dashpot K f0 / s0 in parallel with the dry one, so the contact gives exp(-pi b / sqrt(1 -
   b^2)) of the linear oscillator with the sum of both dashpots.
2. e_wet / e_dry falls linearly with 1/St as in Ennis, Tardos & Pfeffer 1991 (same form as
   Barnocky & Davis 1988 for the approach, with e_dry on the way out):
     e_wet / e_dry = 1 - St_c / St,  St_c = (1 + 1/e_dry) ln(h0 / h_a)
   with ln(h0/h_a) = the dimensionless integral of one leg; below St_c the sphere is held by
   the bridge (no rebound).
"""
import math
import os
import tempfile
import unittest

from granliq_testing import run_lammps

R = 1.0e-3              # bead radius [m]
MASS = 4.0 / 3.0 * math.pi * R**3 * 2500.0
S0 = 1.0e-6             # min_gap [m]
V0 = 0.1                # approach speed [m/s]
K_SPRING = 1.0e6        # hooke stiffness [N/m]
DAMP = 0.2              # hooke dashpot [N s/m]
DT = 1.5e-8             # omega dt = 0.0046 (wall), 0.0066 (pair)
STOKES = (15.0, 25.0, 50.0, 100.0, 200.0)
# the contact begins at an arbitrary phase of the step: the rebound speed of the dry
# contact scatters by up to 5e-4 v0 about the closed form at dt = 5e-8, 2e-4 v0 at 2e-8 and
# converges as dt -> 0 (scan of dt 5e-9 ... 5e-8); the viscous legs alone converge to 5e-5 v0
TOLERANCE = 5.0e-4


def leg_integral(h, c):
    """G(h) = integral of (1 - h/H)^2 / h dh, H = sqrt(h^2 + c) (docs: drop test)."""
    return math.log(h) - 2.0 * math.asinh(h / math.sqrt(c)) + 0.5 * math.log(h * h + c)


def finite_factor(h, c):
    return (1.0 - h / math.sqrt(h * h + c))**2


def unbounded_leg_integral(h, c):
    """Reynolds' film (viscous_volume unbounded): the integral of 1/h"""
    return math.log(h)


class Geometry:
    """Reduced mass and radius, and the Mikami rupture distance at theta = 0 of the deck's
    bridge law (Mikami et al. 1998; model-reference 4.1: S_c = Rh (0.99 + 0.62 theta)
    (V/Rh^3)^0.34 between spheres, Rh = harmonic radius = R here; S_c = R (0.95 + 0.22 theta)
    (V/R^3)^0.32 at a wall)."""

    def __init__(self, name):
        self.name = name
        if name == "wall":
            self.mass, self.radius = MASS, R
            self.rupture = lambda v: R * 0.95 * (v / R**3)**0.32
        else:
            self.mass, self.radius = 0.5 * MASS, 0.5 * R
            self.rupture = lambda v: R * 0.99 * (v / R**3)**0.34

    def mu(self, stokes):
        return self.mass * V0 / (6.0 * math.pi * self.radius**2 * stokes)

    def legs(self, volume, h0, unbounded=False):
        """dimensionless integrals of the approach from h0 and of the rebound to S_c, the
        stretch below s0 included, and the factor f0 at s0"""
        c = volume / (math.pi * self.radius)
        f0 = 1.0 if unbounded else finite_factor(S0, c)
        g = unbounded_leg_integral if unbounded else leg_integral
        return [g(h, c) - g(S0, c) + f0 for h in (h0, self.rupture(volume))], f0

    def prediction(self, mu, volume, h0, scale=1.0, overlap=True, unbounded=False):
        """relative speed after rupture (negative: held by the bridge); scale multiplies the
        lubrication force (sensitivity); overlap: the held film's dashpot acts in contact
        (viscous_overlap yes); unbounded: no finite-bridge factor"""
        a = scale * 6.0 * math.pi * mu * self.radius**2 / self.mass
        legs, f0 = self.legs(volume, h0, unbounded)
        dashpot = DAMP
        if overlap:
            dashpot += scale * 6.0 * math.pi * mu * self.radius**2 * f0 / S0
        beta = dashpot / (2.0 * math.sqrt(K_SPRING * self.mass))
        e_contact = math.exp(-math.pi * beta / math.sqrt(1.0 - beta * beta))
        return e_contact * (V0 - a * legs[0]) - a * legs[1], legs


def run_drop(workdir, geometry, mu, h0, nmax=1000000, options=""):
    name = "%s_%.6g_%s" % (geometry, mu, options.replace(" ", "_"))
    log = run_lammps("in.viscous_drop", 1, workdir, name + ".log",
                     {"geometry": geometry, "mu": mu, "s0": S0, "v0": V0, "h0": "%.17g" % h0,
                      "dt": DT, "k": K_SPRING, "damp": DAMP, "nmax": nmax,
                      "options": options})
    out = {}
    with open(log) as handle:
        for line in handle:
            words = line.split()
            if words[:1] == ["BRIDGE"]:
                out["bridges_made"], out["volume"] = float(words[2]), float(words[4])
            elif words[:1] == ["RESULT"]:
                out["bridges"], out["vrel"], out["steps"] = (float(words[2]), float(words[4]),
                                                             int(words[6]))
    return out


class ViscousDrop(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.results, cls.options = {}, {}
        for name in ("wall", "pair"):
            geom = Geometry(name)
            # the dry rebound (no viscosity) gives the bridge volume, hence S_c; the wet
            # approaches start just inside S_c, where the bridge would have formed
            dry = run_drop(cls.tmp.name, name, 0.0, 1.0e-4)
            h0 = 0.999 * geom.rupture(dry["volume"])
            wet = {st: run_drop(cls.tmp.name, name, geom.mu(st), h0) for st in STOKES}
            held = run_drop(cls.tmp.name, name, geom.mu(0.6 * cls.critical(geom, dry, h0)),
                            h0, nmax=200000)
            cases = [("viscous_overlap no", STOKES[1]), ("viscous_overlap no", STOKES[3]),
                     ("viscous_volume unbounded", STOKES[1])]
            options = {(opt, st): run_drop(cls.tmp.name, name, geom.mu(st), h0, options=opt)
                       for opt, st in cases}
            cls.results[name] = (geom, dry, h0, wet, held)
            cls.options[name] = options

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    @staticmethod
    def e_dry(dry):
        return dry["vrel"] / V0

    @classmethod
    def critical(cls, geom, dry, h0):
        """Ennis' St_c with ln(h0/h_a) = the integral of one leg"""
        legs, _ = geom.legs(dry["volume"], h0)
        return (1.0 + 1.0 / cls.e_dry(dry)) * 0.5 * (legs[0] + legs[1])

    def test_dry_rebound_is_the_linear_oscillator(self):
        for name, (geom, dry, _, _, _) in self.results.items():
            self.assertEqual(dry["bridges_made"], 1.0, name)
            self.assertEqual(dry["bridges"], 0.0, name)
            expected, _ = geom.prediction(0.0, dry["volume"], 1.0e-4)
            print("%s: dry v_after/v0 %.6f, closed form %.6f" % (name, dry["vrel"] / V0,
                                                                 expected / V0))
            self.assertLess(abs(dry["vrel"] - expected), TOLERANCE * V0, name)

    def test_rebound_speed_follows_the_lubrication_integral(self):
        for name, (geom, dry, h0, wet, _) in self.results.items():
            for st, run in wet.items():
                label = "%s St %g" % (name, st)
                self.assertEqual(run["bridges_made"], 1.0, label)
                self.assertEqual(run["volume"], dry["volume"], label)
                self.assertEqual(run["bridges"], 0.0, label + ": the bridge ruptured")
                mu = geom.mu(st)
                expected, _ = geom.prediction(mu, run["volume"], h0)
                print("%s: v_after/v0 %.6f, closed form %.6f" % (label, run["vrel"] / V0,
                                                                  expected / V0))
                self.assertLess(abs(run["vrel"] - expected), TOLERANCE * V0, label)
                # the check can tell: 5 % more or less lubrication force moves the rebound
                # by more than twice the tolerance (1 % does at St <= 50)
                for scale in (0.95, 1.05):
                    shifted, _ = geom.prediction(mu, run["volume"], h0, scale)
                    self.assertGreater(abs(shifted - expected), 2.0 * TOLERANCE * V0, label)

    def test_wet_restitution_falls_with_one_over_st_as_ennis(self):
        for name, (geom, dry, h0, wet, held) in self.results.items():
            e_dry = self.e_dry(dry)
            st_c = self.critical(geom, dry, h0)
            # the film thickness and asperity height of Ennis' form that the model implies:
            # ln(h0/h_a) -> 1 + ln(sqrt(V/(pi R*))/(4 s0)) for s0 << sqrt(V/(pi R*)) << S_c
            c = dry["volume"] / (math.pi * geom.radius)
            asymptote = (1.0 + 1.0 / e_dry) * (1.0 + math.log(math.sqrt(c) / (4.0 * S0)))
            self.assertLess(abs(st_c / asymptote - 1.0), 0.01, name)
            ratios = [(1.0 / st, wet[st]["vrel"] / V0 / e_dry) for st in sorted(wet, reverse=True)]
            print("%s: e_dry %.4f, Ennis St_c %.3f; St e_wet/e_dry Ennis:" % (name, e_dry, st_c))
            for inv, ratio in ratios:
                print("  %6.1f %.4f %.4f" % (1.0 / inv, ratio, 1.0 - st_c * inv))
            # falls with 1/St (rising 1/St down the list)
            for (_, high), (_, low) in zip(ratios, ratios[1:]):
                self.assertLess(low, high, name)
            # linear in 1/St with Ennis' St_c: the model adds only the held film's dashpot
            # in contact, about pi f0 delta_max / (2 s0) to St_c (delta_max = v0 sqrt(m*/k);
            # docs), 4-7 % of St_c at this stiffness
            f0 = finite_factor(S0, c)
            contact = math.pi * f0 * V0 * math.sqrt(geom.mass / K_SPRING) / (2.0 * S0)
            self.assertLess(contact, 0.1 * st_c, name)
            for inv, ratio in ratios:
                self.assertLess(abs(ratio - (1.0 - st_c * inv)), 1.25 * contact * inv + 2e-3,
                                "%s St %g" % (name, 1.0 / inv))
            # below St_c the bridge holds the sphere: no rupture, no rebound
            self.assertEqual(held["bridges"], 1.0, name)
            self.assertLess(held["vrel"], 1e-3 * V0, name)

    def test_options_overlap_and_unbounded_bridge(self):
        """viscous_overlap no: no lubrication while the bodies overlap, so the contact gives
        e_dry and e_wet/e_dry is Ennis' form itself; viscous_volume unbounded: Reynolds' film
        without the finite-bridge factor, one leg = 1 + ln(h/s0)"""
        for name, (geom, dry, h0, wet, _) in self.results.items():
            e_dry = self.e_dry(dry)
            for (opt, st), run in self.options[name].items():
                label = "%s St %g %s" % (name, st, opt)
                self.assertEqual(run["bridges"], 0.0, label)
                overlap = opt != "viscous_overlap no"
                unbounded = opt == "viscous_volume unbounded"
                expected, _ = geom.prediction(geom.mu(st), run["volume"], h0, overlap=overlap,
                                              unbounded=unbounded)
                print("%s: v_after/v0 %.6f, closed form %.6f" % (label, run["vrel"] / V0,
                                                                  expected / V0))
                self.assertLess(abs(run["vrel"] - expected), TOLERANCE * V0, label)
                # and differs from the default by several times the tolerance
                self.assertGreater(abs(run["vrel"] - wet[st]["vrel"]), 4.0 * TOLERANCE * V0,
                                   label)
                legs, _ = geom.legs(run["volume"], h0, unbounded)
                if unbounded:
                    self.assertLess(abs(legs[1] - 1.0 - math.log(geom.rupture(run["volume"])
                                                                 / S0)), 1e-12)
                else:
                    st_c = (1.0 + 1.0 / e_dry) * 0.5 * (legs[0] + legs[1])
                    ratio = run["vrel"] / V0 / e_dry
                    self.assertLess(abs(ratio - (1.0 - st_c / st)), 2.0 * TOLERANCE / e_dry,
                                    label)


if __name__ == "__main__":
    unittest.main()
