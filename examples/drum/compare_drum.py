#!/usr/bin/env python3
"""Compares drum runs of in.drum (one history file each, fix ave/time output) as the paper's
Figs. 11 and 12 do: the additive's occupancy rate a_j and transferred water fraction y_w,j
over the rotation time, and prints them at a few times with the liquid budget's drift.

Usage: compare_drum.py OUTPUT_PNG [--tmax T] [--tfill T] LABEL=HISTORY_FILE [LABEL=HISTORY_FILE ...]

--tmax T: the rotation time all runs are compared over (default: the shortest run's);
--tfill T: the filling time of the runs (default 0.08 s, as in.drum). The
rotation starts at the time of the first sample after the filling (in.drum: tfill)."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "tools"))
from lammps_output import read_ave_time as read_history  # noqa: E402


def rotation_part(history, tfill):
    """Rows of the rotation (time >= tfill), with the time counted from the start of rotation."""
    keep = [k for k, t in enumerate(history["v_time"]) if t >= tfill - 1e-9]
    part = {name: [values[k] for k in keep] for name, values in history.items()}
    part["t_rot"] = [t - tfill for t in part["v_time"]]
    return part


def value_at(part, key, t):
    """Sample of key at the last row with t_rot <= t."""
    best = None
    for k, tr in enumerate(part["t_rot"]):
        if tr <= t + 1e-9:
            best = part[key][k]
    return best


def main(argv):
    if len(argv) < 2:
        raise SystemExit(__doc__)
    out = argv[0]
    args = argv[1:]
    tmax = None
    tfill = 0.08
    runs = []
    while args:
        word = args.pop(0)
        if word == "--tmax":
            tmax = float(args.pop(0))
        elif word == "--tfill":
            tfill = float(args.pop(0))
        elif "=" in word:
            label, path = word.rsplit("=", 1)
            runs.append((label, rotation_part(read_history(path), tfill)))
        else:
            raise SystemExit("unknown argument %r\n%s" % (word, __doc__))
    if not runs:
        raise SystemExit("no runs given\n" + __doc__)
    if tmax is None:
        tmax = min(part["t_rot"][-1] for _, part in runs)

    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2))
    for label, part in runs:
        x = [t / tmax for t in part["t_rot"] if t <= tmax + 1e-9]
        n = len(x)
        axes[0].plot(x, [100 * v for v in part["v_a_j"][:n]], label=label)
        axes[1].plot(x, [100 * v for v in part["v_y_w"][:n]], label=label)
    axes[0].set_ylabel("occupancy rate $a_j$ [%]")
    axes[0].set_title("additive occupancy rate (cf. paper Fig. 11)", fontsize=10)
    axes[1].set_ylabel("transferred water fraction $y_{w,j}$ [%]")
    axes[1].set_title("water on the additive (cf. paper Fig. 12)", fontsize=10)
    for ax in axes:
        ax.set_xlabel(r"$t_M / t_\mathrm{max}$  ($t_\mathrm{max}$ = %.3g s of rotation)" % tmax)
        ax.set_xlim(0, 1)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)

    times = [0.0, 0.1 * tmax, 0.25 * tmax, 0.5 * tmax, tmax]
    print("t_rot [s]: " + "  ".join("%.3g" % t for t in times))
    for label, part in runs:
        total = part["v_liqsum"]
        drift = max(abs(v - total[0]) for v in total) / total[0]
        print("%-22s a_j [%%]:   %s" % (label, "  ".join(
            "%.4g" % (100 * value_at(part, "v_a_j", t)) for t in times)))
        print("%-22s y_w,j [%%]: %s" % ("", "  ".join(
            "%.4g" % (100 * value_at(part, "v_y_w", t)) for t in times)))
        print("%-22s X_w,j [%%]: %s   budget drift over the run %.1e" % ("", "  ".join(
            "%.4g" % (100 * value_at(part, "c_load_add", t)) for t in times), drift))
    print("figure:", out)


if __name__ == "__main__":
    main(sys.argv[1:])
