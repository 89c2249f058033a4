#!/usr/bin/python3
"""Plots a Shrike time history (CSV) to PNG: energies, momentum, and any extra columns."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: plot_history.py HISTORY.csv OUT.png")
    with open(sys.argv[1]) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{sys.argv[1]}: no rows")
    t = [float(r["time"]) for r in rows]
    col = lambda n: [float(r[n]) for r in rows]
    base = {"time", "dt", "step", "mass", "particles"}
    energies = ["kinetic_energy", "internal_energy", "hourglass_energy", "contact_energy", "total_energy"]
    momenta = ["momentum_x", "momentum_y", "momentum_z"]
    extra = [c for c in rows[0] if c not in base and c not in energies and c not in momenta]
    n = 2 + (1 if extra else 0)
    fig, ax = plt.subplots(n, 1, figsize=(8, 3.2 * n), sharex=True)
    for c in energies:
        ax[0].plot(t, col(c), label=c.replace("_", " "))
    ax[0].set_ylabel("energy (J)")
    ax[0].legend(fontsize=8)
    for c in momenta:
        ax[1].plot(t, col(c), label=c.replace("_", " "))
    ax[1].set_ylabel("momentum (kg mm/ms)")
    ax[1].legend(fontsize=8)
    if extra:
        for c in extra:
            ax[2].plot(t, col(c), label=c)
        ax[2].set_ylabel("force (kN)")
        ax[2].legend(fontsize=8)
    ax[-1].set_xlabel("time (ms)")
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)
    print(f"wrote {sys.argv[2]}")


if __name__ == "__main__":
    main()
