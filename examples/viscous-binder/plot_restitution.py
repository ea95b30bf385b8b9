#!/usr/bin/python3
"""Wet restitution against the viscous Stokes number from a run of in.viscous_binder.

    /usr/bin/python3 plot_restitution.py LOG DUMP OUT.png [--table OUT.txt]

Reads the bridge volume V from the log (line "VOLUME ...") and the beads' final state from
the dump (id type x y z vz f_v0), and draws e_wet/e_dry (e = rebound speed / impact speed,
e_dry of the dry bead at the same speed) against St = m v0 / (6 pi mu R^2), with the curves
of lubrication theory for the model's normal force (docs/liquid_bridge_models.rst):

    through the bridge (Ennis, Tardos & Pfeffer 1991):  e_wet/e_dry = 1 - (1 + 1/e_dry) I / St
    first impact (the bridge forms at contact):         e_wet/e_dry = 1 - I / (e_dry St)

with I = the dimensionless integral of one leg, ln(h0/h_a) in Ennis' notation: the
finite-bridge force 6 pi mu R^2 (dh/dt) (1 - h/H)^2 / max(h, s0), H^2 = h^2 + V/(pi R), from
s0 to the rupture distance plus the stretch below s0 (1 + ln(sqrt(V/(pi R)) / (4 s0)) for
s0 << sqrt(V/(pi R)) << S_c). Beads still bridged at the end are drawn at 0 (held).
The curves leave out the capillary force and the lubrication force while the bodies
overlap (a dashpot 6 pi mu R^2 f0 / s0 in parallel with the contact); the points have both.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "tools"))
from lammps_output import read_last_dump  # noqa: E402

R = 1.0e-3
DENSITY = 2500.0
MASS = 4.0 / 3.0 * math.pi * R**3 * DENSITY
S0 = 1.0e-6
H0 = 1.0e-4
PITCH = 0.004
# type: (label, viscosity [Pa s], colour, viscous_overlap)
LIQUIDS = {2: ("water", 0.001, "tab:blue", True),
           3: ("binder 0.1 Pa s", 0.1, "tab:orange", True),
           4: ("binder 1 Pa s", 1.0, "tab:red", True),
           5: ("water", 0.001, "tab:blue", False),
           6: ("binder 0.1 Pa s", 0.1, "tab:orange", False),
           7: ("binder 1 Pa s", 1.0, "tab:red", False)}


def leg(h, c):
    return math.log(h) - 2.0 * math.asinh(h / math.sqrt(c)) + 0.5 * math.log(h * h + c)


def integrals(volume):
    """one leg's integral from s0 to h0 (approach) and to S_c (rebound), and S_c (Mikami
    particle-wall rupture distance, theta = 0)"""
    c = volume / (math.pi * R)
    f0 = (1.0 - S0 / math.sqrt(S0 * S0 + c))**2
    s_c = R * 0.95 * (volume / R**3)**0.32
    return [leg(h, c) - leg(S0, c) + f0 for h in (H0, s_c)], s_c


def read(log_path, dump_path):
    volume = None
    with open(log_path) as handle:
        for line in handle:
            if line.startswith("VOLUME"):
                volume = float(line.split()[1])
    if volume is None:
        sys.exit("no VOLUME line in %s" % log_path)
    beads = []
    for w in read_last_dump(dump_path)[1]:
        kind, y, z, vz, v0 = int(w[1]), w[3], w[4], w[5], w[6]
        series = (int(round(y / PITCH)) + 1) % 2    # 1: launched through the bridge
        beads.append({"type": kind, "series": series, "speed": -v0, "gap": z - R, "vz": vz})
    return volume, beads


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("log")
    parser.add_argument("dump")
    parser.add_argument("png")
    parser.add_argument("--table", default=None)
    args = parser.parse_args()
    volume, beads = read(args.log, args.dump)
    (i_in, i_out), s_c = integrals(volume)
    dry = {(b["series"], round(b["speed"], 6)): b["vz"] / b["speed"]
           for b in beads if b["type"] == 1}
    e_dry = sum(dry.values()) / len(dry)
    rows = []
    for b in beads:
        if b["type"] == 1:
            continue
        name, mu, _, _ = LIQUIDS[b["type"]]
        held = b["gap"] < s_c
        e_wet = 0.0 if held else b["vz"] / b["speed"]
        stokes = MASS * b["speed"] / (6.0 * math.pi * mu * R * R)
        rows.append((b["type"], b["series"], b["speed"], stokes,
                     e_wet / dry[(b["series"], round(b["speed"], 6))], held))
    rows.sort()
    lines = ["# V = %.6g m^3, S_c = %.6g m, I(approach from h0 = %g m) = %.4f, "
             "I(rebound to S_c) = %.4f, mean e_dry = %.4f" % (volume, s_c, H0, i_in, i_out,
                                                               e_dry),
             "# liquid mu[Pa_s] viscous_overlap series v0[m/s] St e_wet/e_dry held"]
    for kind, series, speed, stokes, ratio, held in rows:
        name, mu, _, overlap = LIQUIDS[kind]
        lines.append("%-6s %6g %-3s %-14s %7.3f %10.4g %8.4f %s" % (
            name.split()[0], mu, "yes" if overlap else "no",
            "through_bridge" if series else "first_impact", speed, stokes, ratio,
            "held" if held else "-"))
    text = "\n".join(lines) + "\n"
    print(text, end="")
    if args.table:
        with open(args.table, "w") as handle:
            handle.write(text)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(12, 5), sharey=True)
    grid = [10**(k / 50.0) for k in range(-100, 201)]
    st_ennis = (1.0 + 1.0 / e_dry) * 0.5 * (i_in + i_out)
    st_first = i_out / e_dry
    for ax, overlap in zip(axes, (True, False)):
        ax.plot(grid, [max(0.0, 1.0 - st_ennis / st) for st in grid], "k-", lw=1.2,
                label="Ennis et al.: 1 - (1 + 1/e_dry) I / St, St_c = %.1f" % st_ennis)
        ax.plot(grid, [max(0.0, 1.0 - st_first / st) for st in grid], "k--", lw=1.2,
                label="rebound leg only: 1 - I / (e_dry St), St_c = %.1f" % st_first)
        for kind, (name, mu, colour, kind_overlap) in LIQUIDS.items():
            if kind_overlap != overlap:
                continue
            for series, marker, fill in ((1, "o", colour), (0, "s", "none")):
                pts = [(st, ratio) for k, s_, _, st, ratio, _ in rows
                       if k == kind and s_ == series]
                ax.plot([p[0] for p in pts], [p[1] for p in pts], marker, color=colour,
                        mfc=fill, ms=6, ls="none",
                        label="%s, %s" % (name, "through the bridge" if series
                                          else "first impact"))
        ax.set_xscale("log")
        ax.set_xlim(0.02, 1e4)
        ax.set_ylim(-0.03, 1.05)
        ax.set_xlabel("viscous Stokes number St = m v0 / (6 pi mu R^2)")
        ax.set_title("viscous_overlap %s" % ("yes (default)" if overlap else "no"),
                     fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, loc="upper left")
    axes[0].set_ylabel("e_wet / e_dry")
    fig.suptitle("Glass bead (R = 1 mm, Hertz, e_dry = %.2f) onto a wet wall: bridge V = %.2g "
                 "m^3, min_gap s0 = %g um, one leg I = %.2f" % (e_dry, volume, S0 * 1e6, i_out),
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
