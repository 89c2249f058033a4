#!/usr/bin/python3
"""Runs the FE and contact verification inputs and plots them against their references into
docs/img/ (the SPH cases are in scripts/verification_plots.py).

usage: scripts/fe_verification_plots.py [BUILD_DIR]   (default: build)
Plots: the hex8 bar's energies over 10 transits (case 8), the hex8 cantilever's tip deflection
against the Euler-Bernoulli period (case 9), the sphere-on-plate energies and momentum (case 10),
the FE-FE block on the free elastic plate (energies, contact force, penetration) and the bird's
force on the rigid plate against Wilbeck's steady force (bird_plate_coarse).
"""
import csv
import math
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
OUT = os.path.join(BUILD, "fe_verification_plots")
IMG = os.path.join(ROOT, "docs", "img")


def run(inp):
    name = os.path.splitext(os.path.basename(inp))[0]
    d = os.path.join(OUT, name)
    subprocess.run([os.path.join(BUILD, "apps", "shrike"), inp, "--output", d, "--quiet"], check=True)
    return os.path.join(d, name + ".e"), os.path.join(d, name + ".csv")


def history(path):
    rows = list(csv.DictReader(open(path)))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def fe_fe_contact(ver):
    """FE-FE contact: the hex8 block on the free elastic hex8 plate (contact_fe_block.xml)."""
    _, c = run(os.path.join(ver, "contact_fe_block.xml"))
    h = history(c)
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for k in ("kinetic_energy", "internal_energy", "hourglass_energy", "contact_energy", "total_energy"):
        ax[0].plot(h["time"], h[k], label=k.replace("_", " "))
    e0 = h["total_energy"][0]
    ax[0].axhspan(0.99 * e0, 1.01 * e0, color="grey", alpha=0.2, label="±1 %")
    ax[0].set_xlabel("time (ms)"), ax[0].set_ylabel("energy (J)"), ax[0].legend(fontsize=7)
    ax[1].plot(h["time"], -h["contact_impact_force_z"], label="force on the plate, −z (kN)")
    ax[1].set_xlabel("time (ms)"), ax[1].set_ylabel("force (kN)")
    a2 = ax[1].twinx()
    a2.plot(h["time"], 1e3 * h["contact_impact_max_penetration"], color="C3", label="largest penetration")
    a2.set_ylabel("largest penetration (µm)", color="C3")
    ax[1].legend(fontsize=7, loc="upper right")
    fig.suptitle("FE–FE contact: hex8 block at 20 m/s on a free hex8 plate (symmetric Nodes to Surface)")
    fig.tight_layout(), fig.savefig(os.path.join(IMG, "fe_fe_contact_block.png"), dpi=110)


def main():
    os.makedirs(IMG, exist_ok=True)
    ver = os.path.join(ROOT, "input", "verification")

    # Case 8: bar energies.
    _, c = run(os.path.join(ver, "fe_bar.xml"))
    h = history(c)
    fig, ax = plt.subplots(figsize=(7, 4))
    for k in ("kinetic_energy", "internal_energy", "hourglass_energy", "total_energy"):
        ax.plot(h["time"], 1e3 * h[k], label=k.replace("_", " "))
    e0 = 1e3 * h["total_energy"][0]
    ax.axhspan(0.995 * e0, 1.005 * e0, color="grey", alpha=0.2, label="±0.5 % of the initial energy")
    ax.set_xlabel("time (ms)"), ax.set_ylabel("energy (mJ)")
    ax.set_title("Case 8: hex8 bar held at one end, 10 transits (CFL 0.5)")
    ax.legend(fontsize=8)
    fig.tight_layout(), fig.savefig(os.path.join(IMG, "case8_fe_bar.png"), dpi=110)

    # Case 9: cantilever tip deflection (mean over the tip nodes) against the theory's period.
    e, _ = run(os.path.join(ver, "fe_cantilever.xml"))
    d = netCDF4.Dataset(e)
    names = ["".join(ch.decode() for ch in n if ch) for n in d["name_nod_var"][:]]
    x = d["coordx"][:]
    uz = d["vals_nod_var%d" % (names.index("DISPLZ") + 1)][:]
    t = d["time_whole"][:]
    tip = x > x.max() - 1e-6
    u = uz[:, tip].mean(axis=1)
    E, rho, hh, L = 210.0, 7.85e-6, 10.0, 100.0
    w = 1.8751 ** 2 * math.sqrt(E * hh * hh / 12 / (rho * L ** 4))
    amp = np.abs(u).max()
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(t, u, "o-", ms=3, label="hex8 tip deflection")
    tt = np.linspace(0, t[-1], 400)
    ax.plot(tt, amp * np.sin(w * tt), "--", label="A sin(ω1 t), Euler–Bernoulli ω1 = %.3f rad/ms" % w)
    ax.set_xlabel("time (ms)"), ax.set_ylabel("tip deflection (mm)")
    ax.set_title("Case 9: cantilever 20 × 2 × 4 hex8 (the test measures ω1 −4.06 %)")
    ax.legend(fontsize=8)
    fig.tight_layout(), fig.savefig(os.path.join(IMG, "case9_fe_cantilever.png"), dpi=110)

    # Case 10: sphere on the free elastic plate.
    _, c = run(os.path.join(ver, "contact_sphere.xml"))
    h = history(c)
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for k in ("kinetic_energy", "internal_energy", "hourglass_energy", "contact_energy", "total_energy"):
        ax[0].plot(h["time"], h[k], label=k.replace("_", " "))
    e0 = h["total_energy"][0]
    ax[0].axhspan(0.99 * e0, 1.01 * e0, color="grey", alpha=0.2, label="±1 %")
    ax[0].set_xlabel("time (ms)"), ax[0].set_ylabel("energy (J)"), ax[0].legend(fontsize=7)
    ax[1].plot(h["time"], (h["momentum_z"] - h["momentum_z"][0]) / abs(h["momentum_z"][0]))
    ax[1].set_xlabel("time (ms)"), ax[1].set_ylabel("relative change of the z momentum")
    fig.suptitle("Case 10: SPH sphere on a free elastic hex8 plate")
    fig.tight_layout(), fig.savefig(os.path.join(IMG, "case10_contact_sphere.png"), dpi=110)

    fe_fe_contact(ver)

    # Wilbeck: bird force on the rigid plate.
    _, c = run(os.path.join(ROOT, "input", "bird_plate_coarse.xml"))
    h = history(c)
    F = h["contact_strike_force_x"]
    rho0, u0, D, Lb = 1e-6, 116.0, 111.2, 222.4
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(h["time"], F, label="SPH bird, 8 mm lattice")
    ax.axhline(rho0 * math.pi * D * D / 4 * u0 * u0, color="k", ls="--", label="ρ0 A u0² (Wilbeck steady force)")
    ax.axvspan(0.2 * Lb / u0, 0.8 * Lb / u0, color="grey", alpha=0.15, label="steady-phase window")
    ax.set_xlabel("time (ms)"), ax.set_ylabel("force on the plate (kN)")
    ax.set_title("Bird on a rigid plate at 116 m/s")
    ax.legend(fontsize=8)
    fig.tight_layout(), fig.savefig(os.path.join(IMG, "wilbeck_force.png"), dpi=110)
    print("plots in " + IMG)


if __name__ == "__main__":
    main()
