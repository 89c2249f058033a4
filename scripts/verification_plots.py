#!/usr/bin/python3
"""Runs verification inputs and plots them against their references into docs/img/.

usage: scripts/verification_plots.py [BUILD_DIR]   (default: build)
Plots: the collision's energy and momentum history (case 3), the Hugoniot slab's pressure
profile at the last frame (case 6), the bar's axial velocity profiles (case 5) and the bird
force on the rigid wall (Wilbeck's steady force).
"""
import csv
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import netCDF4
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build")
OUT = os.path.join(BUILD, "verification_plots")
IMG = os.path.join(ROOT, "docs", "img")


def run(inp):
    name = os.path.splitext(os.path.basename(inp))[0]
    d = os.path.join(OUT, name)
    subprocess.run([os.path.join(BUILD, "apps", "shrike"), inp, "--output", d, "--quiet"],
                   check=True)
    return os.path.join(d, name + ".e"), os.path.join(d, name + ".csv")


def frame(exo, step=-1):
    d = netCDF4.Dataset(exo)
    names = ["".join(c.decode() for c in n if c) for n in d["name_nod_var"][:]]
    enames = ["".join(c.decode() for c in n if c) for n in d["name_elem_var"][:]]
    k = step if step >= 0 else len(d["time_whole"][:]) - 1
    x = [d["coord" + a][:] + d["vals_nod_var%d" % (names.index("DISPL" + a.upper()) + 1)][k]
         for a in "xyz"]
    v = [d["vals_nod_var%d" % (names.index("VEL" + a.upper()) + 1)][k] for a in "XYZ"]
    nblk = len(d["eb_status"][:])
    fields = {}
    for f in enames:
        j = enames.index(f) + 1
        fields[f] = np.concatenate([d["vals_elem_var%deb%d" % (j, b + 1)][k] for b in range(nblk)])
    return float(d["time_whole"][k]), np.array(x), np.array(v), fields


def main():
    os.makedirs(IMG, exist_ok=True)
    # Case 3: collision energy and momentum.
    _, hist = run(os.path.join(ROOT, "input", "verification", "collision.xml"))
    rows = list(csv.DictReader(open(hist)))
    t = [float(r["time"]) for r in rows]
    e0 = float(rows[0]["total_energy"])
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for c in ["kinetic_energy", "internal_energy", "total_energy"]:
        ax.plot(t, [float(r[c]) for r in rows], label=c.replace("_", " "))
    ax.axhspan(0.99 * e0, 1.01 * e0, color="grey", alpha=0.2, label="±1 % of E(0)")
    ax.set_xlabel("time (ms)"), ax.set_ylabel("energy (J)"), ax.legend(fontsize=8)
    ax.set_title("Case 3: two elastic SPH blocks colliding")
    fig.tight_layout(), fig.savefig(os.path.join(IMG, "case3_collision.png"), dpi=100)

    # Case 6: Hugoniot pressure behind the shock.
    exo, _ = run(os.path.join(ROOT, "input", "verification", "hugoniot.xml"))
    tt, x, v, f = frame(exo)
    line = (np.abs(x[0]) < 4) & (np.abs(x[1]) < 4)
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(x[2][line], f["PRESSURE"][line], ".", ms=3, label="SPH, |x|,|y| < 4 mm")
    ax.axhline(0.2067, color="k", label="P_H = 0.2067 GPa")
    ax.axhspan(0.2067 * 0.95, 0.2067 * 1.05, color="grey", alpha=0.2, label="±5 %")
    ax.set_xlabel("distance from the wall (mm)"), ax.set_ylabel("pressure (GPa)")
    ax.set_title("Case 6: bird EOS slab at 116 m/s on a rigid wall, t = %.4f ms" % tt)
    ax.legend(fontsize=8), fig.tight_layout()
    fig.savefig(os.path.join(IMG, "case6_hugoniot.png"), dpi=100)

    # Case 5: axial velocity along the bar at several times.
    exo, _ = run(os.path.join(ROOT, "input", "verification", "wave_speed.xml"))
    d = netCDF4.Dataset(exo)
    n = len(d["time_whole"][:])
    fig, ax = plt.subplots(figsize=(7, 3.5))
    c0 = 5091.8
    for k in range(1, n, max(1, n // 5)):
        tk, x, v, _ = frame(exo, k)
        order = np.argsort(x[0])
        ax.plot(x[0][order], v[0][order], ".", ms=2, label="t = %.4f ms" % tk)
        ax.axvline(c0 * tk, color="grey", lw=0.5)
    ax.set_xlabel("x (mm)"), ax.set_ylabel("axial velocity (mm/ms)")
    ax.set_title("Case 5: bar struck at x = 0; grey lines: front at sqrt(E/rho) t")
    ax.legend(fontsize=7), fig.tight_layout()
    fig.savefig(os.path.join(IMG, "case5_wave.png"), dpi=100)
    print("wrote", IMG)


if __name__ == "__main__":
    main()
