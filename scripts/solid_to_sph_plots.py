#!/usr/bin/python3
"""Plots of the debris case (issue 20 part 2, theory.md §4.6): the energies with the conversion's
term, and the mass and momentum against their values at t = 0, from the time history of
input/verification/solid_to_sph_perforation.xml.

usage: solid_to_sph_plots.py HISTORY.csv OUT.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{sys.argv[1]}: no rows")
    col = lambda n: [float(r[n]) for r in rows]
    t = col("time")
    e0 = col("total_energy")[0]
    fig, ax = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    for c, label in [("kinetic_energy", "kinetic"), ("internal_energy", "internal"),
                     ("hourglass_energy", "hourglass"), ("contact_energy", "contact"),
                     ("conversion_energy", "conversion (eq. 82)"), ("total_energy", "total")]:
        ax[0].plot(t, col(c), label=label)
    ax[0].set_ylabel("energy (J)")
    ax[0].legend(fontsize=8)
    ax[0].set_title("rigid projectile through a plate whose failed elements become particles")
    ax[1].plot(t, [100 * (e - e0) / e0 for e in col("total_energy")], label="energy balance")
    ax[1].set_ylabel("E(t) - E(0), % of E(0)")
    ax2 = ax[1].twinx()
    ax2.plot(t, col("converted_elements"), color="tab:red", label="converted elements")
    ax2.set_ylabel("converted elements", color="tab:red")
    m0 = col("mass")[0]
    p0 = [col(f"momentum_{d}")[0] for d in "xyz"]
    norm = sum(p * p for p in p0) ** 0.5
    ax[2].semilogy(t, [abs(m - m0) / m0 + 1e-18 for m in col("mass")], label="|m - m0| / m0")
    dp = [max(abs(col(f"momentum_{d}")[i] - p0[k]) for k, d in enumerate("xyz")) / norm + 1e-18
          for i in range(len(rows))]
    ax[2].semilogy(t, dp, label="max |P - P0| / |P0|")
    ax[2].set_ylabel("relative change (+1e-18)")
    ax[2].set_ylim(1e-18, 1e-10)
    ax[2].legend(fontsize=8)
    ax[-1].set_xlabel("time (ms)")
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)


if __name__ == "__main__":
    main()
