#!/usr/bin/python3
"""Capillary force against separation: the closed-form laws of liquid_bridge_laws.cpp
(re-implemented here from docs/liquid_bridge_models.rst) against the exact Young-Laplace
grid tests/reference/yl_force_grid.txt. Writes docs/figures/force_laws.png.

Run with the system python (numpy and matplotlib from Debian):
    /usr/bin/python3 docs/scripts/plot_force_laws.py
"""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
GRID = os.path.join(ROOT, "tests", "reference", "yl_force_grid.txt")
OUT = os.path.join(ROOT, "docs", "figures", "force_laws.png")
LN10 = math.log(10.0)


def mikami_pp(s, v, th, literal_ln=False):
    """F/(pi R gamma), particle-particle; default = log10 reading (Soulie coefficients)."""
    lnv = math.log(v)
    bt, bl, cl = (0.34, 0.019, 0.0042) if literal_ln else (0.148, 0.0082, 0.0018)
    a = -1.1 * v ** -0.53
    b = (-bt * lnv - 0.96) * th * th - bl * lnv + 0.48
    c = cl * lnv + 0.078
    return np.maximum(0.0, np.exp(a * s + b) + c)


def mikami_pw(s, v, th, literal_ln=False):
    """F/(pi R gamma), particle-wall, set E; default log10, else natural log."""
    lg = math.log(v) if literal_ln else math.log(v) / LN10
    a = -1.9 * v ** -0.51
    b = (-0.16 * lg - 0.76) * th * th - 0.012 * lg + 1.2
    c = 0.013 * lg + 0.18
    return np.maximum(0.0, np.exp(a * s + b) + c)


def willett_closed(s_plus, th):
    """F/(2 pi Rh gamma)."""
    return math.cos(th) / (1.0 + 2.1 * s_plus + 10.0 * s_plus ** 2)


def willett_numeric(s_plus, v, t):
    """F/(2 pi Rh gamma), v = V/Rh^3; Willett et al. 2000 appendix fit."""
    t2 = t * t
    x = math.log(v)
    f1 = ((-0.44507 + 0.050832 * t - 1.1466 * t2) + (-0.1119 - 0.000411 * t - 0.1490 * t2) * x
          + (-0.012101 - 0.0036456 * t - 0.01255 * t2) * x ** 2
          + (-0.0005 - 0.0003505 * t - 0.00029076 * t2) * x ** 3)
    f2 = ((1.9222 - 0.57473 * t - 1.2918 * t2) + (-0.0668 - 0.1201 * t - 0.22574 * t2) * x
          + (-0.0013375 - 0.0068988 * t - 0.01137 * t2) * x ** 2)
    f3 = ((1.268 - 0.01396 * t - 0.23566 * t2) + (0.198 + 0.092 * t - 0.06418 * t2) * x
          + (0.02232 + 0.02238 * t - 0.009853 * t2) * x ** 2
          + (0.0008585 + 0.001318 * t - 0.00053 * t2) * x ** 3)
    f4 = ((-0.010703 + 0.073776 * t - 0.34742 * t2) + (0.03345 + 0.04543 * t - 0.09056 * t2) * x
          + (0.0018574 + 0.004456 * t - 0.006257 * t2) * x ** 2)
    s = np.maximum(s_plus, 1e-300)
    ls = np.log(s)
    lnf = f1 - f2 * np.exp(np.minimum(700.0, f3 * ls + f4 * ls * ls))
    return np.exp(np.clip(lnf, -700.0, 0.0))


def read_grid():
    rows = []
    with open(GRID) as f:
        for line in f:
            if not line.strip() or line.startswith("#"):
                continue
            tok = line.split()
            kv = dict(t.split("=", 1) for t in tok[4:])
            rows.append((int(tok[0]), float(tok[1]), float(tok[2]), float(tok[3]),
                         kv["ok"] == "1", float(kv["F*"])))
    return rows


def main():
    rows = read_grid()
    cases = [(0, 0.0, 1e-3), (0, 40.0, 1e-2), (1, 0.0, 1e-2), (1, 20.0, 1e-3)]
    fig, axes = plt.subplots(2, 2, figsize=(10, 8))
    for ax, (mode, th_deg, v) in zip(axes.flat, cases):
        th = math.radians(th_deg)
        if mode == 0:
            sc = (0.99 + 0.62 * th) * v ** 0.34      # Mikami pp rupture, S_c/R
        else:
            sc = (0.95 + 0.22 * th) * v ** 0.32      # Mikami pw rupture
        s = np.linspace(0.0, 1.1 * max(sc, 0.2 if v >= 1e-2 else 0.1), 300)
        if mode == 0:
            # equal spheres, Rh = R: F/(pi R gamma) = 2 F+, S+ = (S/2) sqrt(R/V)
            sp = 0.5 * s / math.sqrt(v)
            ax.plot(s, mikami_pp(s, v, th), label="Mikami (log10 reading, default)")
            ax.plot(s, mikami_pp(s, v, th, True), "--", label="Mikami (literal ln)")
            ax.plot(s, 2.0 * willett_closed(sp, th), label="Willett closed form")
            ax.plot(s, 2.0 * willett_numeric(sp, v, th), label="Willett numeric")
            ax.axhline(2.0 * math.cos(th), color="grey", lw=0.8, ls=":",
                       label="limit 2 cos(theta)")
            title = "sphere-sphere"
        else:
            # sphere-plane, Willett with Rh = 2R: F/(pi R gamma) = 4 F+, S+ = (S/2) sqrt(2R/V)
            sp = 0.5 * s * math.sqrt(2.0 / v)
            ax.plot(s, mikami_pw(s, v, th), label="Mikami wall (log10 reading, default)")
            ax.plot(s, mikami_pw(s, v, th, True), "--", label="Mikami wall (literal ln)")
            ax.plot(s, 4.0 * willett_closed(sp, th), label="Willett closed form, Rh = 2R")
            ax.plot(s, 4.0 * willett_numeric(sp, v / 8.0, th), label="Willett numeric, Rh = 2R")
            ax.axhline(4.0 * math.cos(th), color="grey", lw=0.8, ls=":",
                       label="limit 4 cos(theta)")
            title = "sphere-plane"
        ex = [(r[2], r[5]) for r in rows
              if r[0] == mode and r[1] == th_deg and r[3] == v and r[4]]
        if ex:
            xs, ys = zip(*ex)
            ax.plot(xs, ys, "ko", label="exact Young-Laplace")
        ax.axvline(sc, color="k", lw=0.8, ls="-.", label="Mikami rupture S_c")
        ax.set_title(f"{title}, theta = {th_deg:g} deg, V/R^3 = {v:g}")
        ax.set_xlabel("S / R (full gap)")
        ax.set_ylabel("F / (pi R gamma)")
        ax.set_ylim(bottom=0.0)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    fig.savefig(OUT, dpi=110)
    print("wrote", OUT)


if __name__ == "__main__":
    main()
