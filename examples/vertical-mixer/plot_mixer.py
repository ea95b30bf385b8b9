#!/usr/bin/env python3
"""Plots of the vertical mixer (paper sec. 4.2): RSD(t) with the random-mixture limit RSD_Z
(Fig. 14), the loading distribution q_r(X_w,j) of the additive at t/t_max = 0, 0.5, 1
(Fig. 16) and the mean sample loading with the standard deviation over the samples (Fig. 18).

Usage: plot_mixer.py OUTPUT_PNG PREFIX[=LABEL] [PREFIX[=LABEL] ...]
  PREFIX is the `out` variable of in.mixer (files PREFIX.rsd.txt and PREFIX.qr.txt), e.g.
  plot_mixer.py mixer.png out/film="film (N'=1)" out/lattice="lattice (N'=151)"
Prints the first and last RSD, RSD_Z and mean sample loading of each run."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "tools"))
from lammps_output import read_ave_histo as read_histo  # noqa: E402
from lammps_output import read_ave_time  # noqa: E402

IDEAL = 0.05 / 1.125  # 5 wt.% on the filler spread over filler + additive (r_j = r_i / 2)


def main():
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    runs = []
    for arg in sys.argv[2:]:
        prefix, _, name = arg.partition("=")
        runs.append((prefix, name or prefix))
    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    ax_rsd, ax_load = axes[0]
    qr_axes = list(axes[1])
    colors = ["tab:blue", "tab:red", "tab:green", "tab:purple"]
    for k, (prefix, name) in enumerate(runs):
        rsd = read_ave_time(prefix + ".rsd.txt")
        t = rsd["v_tmix"]
        tmax = t[-1] or 1.0
        x = [v / tmax for v in t]
        color = colors[k % len(colors)]
        ax_rsd.plot(x, rsd["c_mix[1]"], color=color, label="RSD, " + name)
        ax_rsd.plot(x, rsd["c_mix[2]"], color=color, ls="--", lw=0.9, label="RSD$_Z$, " + name)
        mean = [100 * v for v in rsd["c_mix[7]"]]
        std = [100 * v for v in rsd["c_mix[8]"]]
        ax_load.errorbar(x, mean, yerr=std, color=color, capsize=2, lw=1, label=name)
        print("%s: t_max = %.4g s, RSD %.4f -> %.4f, RSD_Z %.4f, mean Z %.1f, samples %d used "
              "%d excluded, mean sample loading %.4f %% -> %.4f %% (sd %.4f %%), a_j %.4f, "
              "y_w,j %.4f" % (name, tmax, rsd["c_mix[1]"][0], rsd["c_mix[1]"][-1],
                              rsd["c_mix[2]"][-1], rsd["c_mix[3]"][-1], rsd["c_mix[4]"][-1],
                              rsd["c_mix[5]"][-1], mean[0], mean[-1], std[-1],
                              rsd["v_a_j"][-1], rsd["v_y_w"][-1]))
        if k < len(qr_axes):
            ax = qr_axes[k]
            blocks = read_histo(prefix + ".qr.txt")
            first = blocks[0][0]
            last = blocks[-1][0] - first or 1
            for step, coords, frac in blocks:
                inner = coords[1:-1] if len(coords) > 2 else coords
                width = (inner[-1] - inner[0]) / (len(inner) - 1) if len(inner) > 1 else 1.0
                ax.step([100 * c for c in coords], [f / (100 * width) for f in frac],
                        where="mid", label="$t_M/t_\\max$ = %.2g" % ((step - first) / last))
            ax.set_yscale("log")
            ax.set_xlabel("particle loading $X_{w,j}$ [%]")
            ax.set_ylabel("$q_0(X_{w,j})$ [1/%]")
            ax.set_title("additive loading, " + name, fontsize=10)
            ax.legend(fontsize=8)
    ax_rsd.set_xlabel("$t_M / t_\\max$")
    ax_rsd.set_ylabel("RSD")
    ax_rsd.set_ylim(bottom=0)
    ax_rsd.set_title("mixing quality, 16 fixed samples (cf. paper Fig. 14)", fontsize=10)
    ax_rsd.legend(fontsize=8)
    ax_load.axhline(100 * IDEAL, color="gray", ls=":", label="ideal 4.44 %")
    ax_load.axhline(5.0, color="gray", ls="-.", lw=0.8, label="filler 5 %")
    ax_load.set_xlabel("$t_M / t_\\max$")
    ax_load.set_ylabel("mean sample loading $\\bar X_{w}$ [%]")
    ax_load.set_title("sample loading, error bar = sd over samples (cf. Fig. 18)", fontsize=10)
    ax_load.legend(fontsize=8)
    for ax in qr_axes[len(runs):]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(sys.argv[1], dpi=110)
    print("wrote", sys.argv[1])


if __name__ == "__main__":
    main()
