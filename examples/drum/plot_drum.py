#!/usr/bin/env python3
"""Plots the drum example's history (fix ave/time output): kinetic energy, liquid budget and
the additive's loading and wetted fraction. Usage: plot_drum.py HISTORY_FILE OUTPUT_PNG"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "tools"))
from lammps_output import read_ave_time as read_history  # noqa: E402


def main():
    history = read_history(sys.argv[1])
    time = history["v_time"]
    liquid = history["v_liqsum"]
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    axes[0].plot(time, history["v_ke"], color="black")
    axes[0].set_xlabel("time [s]")
    axes[0].set_ylabel("kinetic energy [J]")
    axes[0].set_yscale("log")
    axes[0].set_title("filling, then rotation")
    drift = [(v - liquid[0]) / liquid[0] for v in liquid]
    axes[1].plot(time, drift, color="tab:blue")
    axes[1].set_xlabel("time [s]")
    axes[1].set_ylabel("relative change of total liquid")
    axes[1].set_title("liquid budget: particles + bridges (%.4g m$^3$)" % liquid[0])
    axes[1].ticklabel_format(axis="y", style="sci", scilimits=(0, 0))
    axes[2].plot(time, [100 * v for v in history["v_a_j"]], label="occupancy rate $a_j$")
    axes[2].plot(time, [100 * v for v in history["v_y_w"]], label="water fraction $y_{w,j}$")
    axes[2].plot(time, [100 * v for v in history["c_load_add"]], label="loading $X_{w,j}$")
    axes[2].set_xlabel("time [s]")
    axes[2].set_ylabel("additive [%]")
    axes[2].set_yscale("symlog", linthresh=0.01)
    axes[2].set_title("additive (initially dry)")
    axes[2].legend()
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)


if __name__ == "__main__":
    main()
