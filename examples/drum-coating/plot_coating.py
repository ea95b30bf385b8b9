#!/usr/bin/env python3
"""Plots of the spray-coating drum (in.coating): coating uniformity (coefficient of variation
of the liquid loading between the beads) and occupancy rate over time, film model against
the lattice, the liquid budget, and pictures of the lattice liquid of the last state seen from
the nozzle and from below. Usage:
    plot_coating.py FILM_HISTORY LATTICE_HISTORY LATTICE_FINAL_DUMP PREFIX
writes PREFIX.history.png and PREFIX.lattice.png and prints the numbers it shows."""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "tools"))
from lammps_output import read_ave_time, read_last_dump  # noqa: E402

NOZZLE = np.array([0.0, 0.0, 0.012])    # in.coating: nozzle 0 0 0.012


def read_history(path):
    return {name: np.array(values) for name, values in read_ave_time(path).items()}


def read_dump(path):
    names, rows = read_last_dump(path)
    return names, np.array(rows)


def fibonacci_lattice(npoints):
    """Body-frame points of the package's lattice (index k + N, k = -N..N)."""
    nhalf = (npoints - 1) // 2
    k = np.arange(-nhalf, nhalf + 1)
    lat = np.arcsin(2.0 * k / npoints)
    lon = 2.0 * math.pi * k / ((1.0 + math.sqrt(5.0)) / 2.0)
    return np.stack([np.cos(lat) * np.cos(lon), np.cos(lat) * np.sin(lon), np.sin(lat)], axis=1)


def body_to_world(q, v):
    """q (n, 4) = (w, x, y, z), v (m, 3) body-frame points -> (n, m, 3) world directions."""
    w, x, y, z = (q[:, i][:, None] for i in range(4))
    vx, vy, vz = (v[:, i][None, :] for i in range(3))
    tx, ty, tz = 2 * (y * vz - z * vy), 2 * (z * vx - x * vz), 2 * (x * vy - y * vx)
    return np.stack([vx + w * tx + (y * tz - z * ty), vy + w * ty + (z * tx - x * tz),
                     vz + w * tz + (x * ty - y * tx)], axis=2)


def lattice_state(path):
    names, data = read_dump(path)
    col = {name: i for i, name in enumerate(names)}
    pos = data[:, [col["x"], col["y"], col["z"]]]
    radius = data[:, col["radius"]]
    quat = data[:, [col["c_q[%d]" % k] for k in range(1, 5)]]
    lat_cols = sorted((int(n[6:-1]), i) for n, i in col.items() if n.startswith("c_lat["))
    liquid = data[:, [i for _, i in lat_cols]]
    dirs = body_to_world(quat, fibonacci_lattice(liquid.shape[1]))
    return pos, radius, dirs, liquid


def facing_fraction(pos, dirs, liquid):
    """Per bead: the fraction of its lattice liquid on points facing the nozzle."""
    to_nozzle = NOZZLE[None, :] - pos
    to_nozzle /= np.linalg.norm(to_nozzle, axis=1)[:, None]
    facing = np.einsum("nmk,nk->nm", dirs, to_nozzle) > 0.0
    total = liquid.sum(axis=1)
    wet = total > 0.0
    frac = (liquid * facing).sum(axis=1)[wet] / total[wet]
    return frac, (liquid * facing).sum() / liquid.sum()


def draw_view(ax, pos, radius, dirs, liquid, from_above, vmax):
    """Lattice points of every bead on the side facing the viewer, painted back to front."""
    sign = 1.0 if from_above else -1.0
    pts = pos[:, None, :] + radius[:, None, None] * dirs
    visible = sign * dirs[:, :, 2] > 0.0
    x, y, z = pts[..., 0][visible], pts[..., 1][visible], pts[..., 2][visible]
    v = liquid[visible]
    order = np.argsort(sign * z)
    xs = x[order] if from_above else -x[order]
    sc = ax.scatter(1e3 * xs, 1e3 * y[order], c=v[order], s=2.0, cmap="Blues", vmin=0.0,
                    vmax=vmax, edgecolors="none")
    ax.set_aspect("equal")
    ax.set_xlabel("x [mm]" if from_above else "-x [mm]")
    ax.set_ylabel("y [mm]")
    return sc


def main():
    film, lattice = read_history(sys.argv[1]), read_history(sys.argv[2])
    prefix = sys.argv[4]
    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    for name, hist, style in (("film (N' = 1)", film, "--"), ("lattice (N' = 151)", lattice, "-")):
        t = hist["v_time"]
        wet = hist["c_cv[2]"] > 0.0    # CV is defined once there is liquid
        axes[0, 0].plot(t[wet], hist["c_cv[1]"][wet], style, label=name)
        axes[0, 1].plot(t, 100 * hist["c_occupancy"], style, label=name)
        total = hist["v_total"]
        axes[1, 0].plot(t, (total - total[0]) / max(abs(hist["c_budget[7]"]).max(), 1e-300), style,
                        label=name)
        axes[1, 1].plot(t, hist["c_budget[7]"], style, label="sprayed, " + name)
        axes[1, 1].plot(t, hist["c_budget[1]"] + hist["c_budget[2]"], style,
                        label="on beads + bridges, " + name)
        axes[1, 1].plot(t, hist["c_budget[9]"], style, label="evaporated, " + name)
        print("%s: CV %.4f (first wet row) -> %.4f, occupancy %.4f, sprayed %.4g m^3 (to walls %.4g), "
              "evaporated %.4g, budget drift %.3g of the sprayed" %
              (name, hist["c_cv[1]"][wet][0] if wet.any() else 0.0, hist["c_cv[1]"][-1], hist["c_occupancy"][-1],
               hist["c_budget[7]"][-1], hist["c_budget[8]"][-1], hist["c_budget[9]"][-1],
               abs(total - total[0]).max() / max(hist["c_budget[7]"][-1], 1e-300)))
    axes[0, 0].set_ylabel("CV of the liquid loading between beads")
    axes[0, 0].set_yscale("log")
    axes[0, 0].set_title("coating uniformity (lower is more uniform)")
    axes[0, 1].set_ylabel("occupancy rate a [%]")
    axes[0, 1].set_title("wetted lattice points (film: wet beads)")
    axes[1, 0].set_ylabel("(total - total(0)) / sprayed")
    axes[1, 0].set_title("liquid budget: particles + bridges + walls\n+ to walls + evaporated - sprayed")
    axes[1, 1].set_ylabel("liquid volume [m$^3$]")
    axes[1, 1].set_title("sprayed, held and evaporated")
    for ax in axes.flat:
        ax.set_xlabel("time [s]")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(prefix + ".history.png", dpi=120)

    pos, radius, dirs, liquid = lattice_state(sys.argv[3])
    per_bead, overall = facing_fraction(pos, dirs, liquid)
    print("lattice, last state: %.1f %% of the lattice liquid on the points facing the nozzle "
          "(half of the surface); per wet bead: median %.1f %%, %d wet beads" %
          (100 * overall, 100 * np.median(per_bead), per_bead.size))
    vmax = np.percentile(liquid[liquid > 0], 95) if (liquid > 0).any() else 1.0
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.8))
    sc = draw_view(axes[0], pos, radius, dirs, liquid, True, vmax)
    axes[0].set_title("lattice liquid seen from the nozzle (above)")
    draw_view(axes[1], pos, radius, dirs, liquid, False, vmax)
    axes[1].set_title("the same beads seen from below")
    fig.colorbar(sc, ax=axes[:2], label="liquid on a lattice point [m$^3$]", shrink=0.8)
    axes[2].hist(100 * per_bead, bins=20, range=(0, 100), color="tab:blue")
    axes[2].axvline(50, color="black", lw=0.8)
    axes[2].set_xlabel("liquid on the half of the bead facing the nozzle [%]")
    axes[2].set_ylabel("wet beads")
    axes[2].set_title("all beads: %.0f %% faces the nozzle" % (100 * overall))
    fig.savefig(prefix + ".lattice.png", dpi=120, bbox_inches="tight")


if __name__ == "__main__":
    main()
