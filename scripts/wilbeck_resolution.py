#!/usr/bin/python3
"""The Wilbeck bird's pressure at the centre of the plate at three resolutions, against P_H.

usage: scripts/wilbeck_resolution.py [BUILD_DIR] [SPACING ...]   (default: build, 8 5.5 4 mm)

Runs input/bird_plate_coarse.xml with the bird's lattice spacing changed (everything else the
same), on 2 ranks, to 0.3 ms with a frame every 2 us, and measures from the Exodus output:
  - the centre pressure: the mean particle pressure of the bird's particles within D/4 of the
    axis and within 1.5 spacings of the plate face, at each frame; its peak over time;
  - the plate pressure: the contact forces (CONTACT_FORCEX) on the plate's face nodes within D/4
    of the axis over their area (the plate's face is meshed in 5 mm cells for this);
  - the largest contact pressure of any particle (the interface's `max_pressure` history).
Wilbeck's Hugoniot pressure P_H = rho0 Us u0 with the EOS's full Us(u) (VERIFICATION.md) is the
reference for the initial shock at the centre. Writes docs/img/wilbeck_resolution.png and prints
the table that docs/verification.md quotes.
"""
import csv
import os
import re
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import netCDF4
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
args = sys.argv[1:]
BUILD = args.pop(0) if args and not re.match(r"^[0-9.]+$", args[0]) else os.path.join(ROOT, "build")
SPACINGS = [float(a) for a in args] or [8.0, 5.5, 4.0]
OUT = os.path.join(BUILD, "wilbeck_resolution")
IMG = os.path.join(ROOT, "docs", "img")
MPI = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2"]
PLATE_CELLS = 100  # across the 500 mm plate: 5 mm cells

RHO0, C, S1, S2, S3, U0, D = 1e-6, 1500.0, 2.5599999, -1.9859999, 0.2268, 116.0, 111.2
# Us = C + S1 u + S2 (u/Us) u + S3 (u/Us)^2 u (VERIFICATION.md case 6), by fixed-point iteration.
US = C + S1 * U0
for _ in range(100):
    US = C + S1 * U0 + S2 * (U0 / US) * U0 + S3 * (U0 / US) ** 2 * U0
PH = RHO0 * US * U0  # GPa (kg/mm^3 * mm/ms * mm/ms)


def names(var):
    return ["".join(c.decode() for c in n if c) for n in var[:]]


def centre_pressure(exo, spacing):
    d = netCDF4.Dataset(exo)
    nod = names(d["name_nod_var"])
    ele = names(d["name_elem_var"])
    ip = ele.index("PRESSURE") + 1
    t = d["time_whole"][:]
    # The bird: the SPHERE block (the plate is a HEX8 block).
    blk = next(b for b in range(len(d["eb_status"][:]))
               if d["connect%d" % (b + 1)].getncattr("elem_type").upper().startswith("SPHERE"))
    nodes = d["connect%d" % (blk + 1)][:, 0] - 1
    x0 = [d["coord" + a][:][nodes] for a in "xyz"]
    disp = [d["vals_nod_var%d" % (nod.index("DISPL" + a.upper()) + 1)] for a in "xyz"]
    pvar = d["vals_elem_var%deb%d" % (ip, blk + 1)]
    mean = np.zeros(len(t))
    count = np.zeros(len(t), dtype=int)
    for k in range(len(t)):
        x = x0[0] + disp[0][k][nodes]
        r = np.hypot(x0[1] + disp[1][k][nodes], x0[2] + disp[2][k][nodes])
        sel = (r < D / 4) & (x > -1.5 * spacing)
        count[k] = int(sel.sum())
        mean[k] = float(pvar[k][sel].mean()) if count[k] else 0.0
    # The plate: its struck face's nodes (x = 0) within D/4 of the axis; their contact forces
    # over their tributary area (one 5 mm cell each) give the mean pressure on that disc.
    cell = 500.0 / PLATE_CELLS
    cx = d["vals_nod_var%d" % (nod.index("CONTACT_FORCEX") + 1)]
    X, Y, Z = (d["coord" + a][:] for a in "xyz")
    plate = next(b for b in range(len(d["eb_status"][:]))
                 if d["connect%d" % (b + 1)].getncattr("elem_type").upper().startswith("HEX"))
    pn = np.unique(d["connect%d" % (plate + 1)][:].ravel() - 1)
    face = pn[(np.abs(X[pn]) < 1e-9) & (np.hypot(Y[pn], Z[pn]) < D / 4)]
    onplate = np.array([float(cx[k][face].sum()) for k in range(len(t))]) / (len(face) * cell * cell)
    return np.array(t), mean, count, onplate


def run(spacing):
    base = open(os.path.join(ROOT, "input", "bird_plate_coarse.xml")).read()
    text = re.sub(r'(name="Spacing" type="double" value=")[0-9.]+', r"\g<1>%g" % spacing, base)
    text = re.sub(r'(name="End Time" type="double" value=")[0-9.]+', r"\g<1>0.3", text)
    text = re.sub(r'(name="Interval" type="double" value=")[0-9.]+', r"\g<1>0.002", text)
    text = re.sub(r'(name="History Interval" type="double" value=")[0-9.]+', r"\g<1>0.001", text)
    # The plate's face in 5 mm cells, so that its nodal contact forces resolve the centre.
    text = text.replace('value="{1, 20, 20}"', 'value="{1, %d, %d}"' % (PLATE_CELLS, PLATE_CELLS))
    name = "wilbeck_%gmm" % spacing
    os.makedirs(OUT, exist_ok=True)
    inp = os.path.join(OUT, name.replace(".", "p") + ".xml")
    open(inp, "w").write(text)
    d = os.path.join(OUT, "out")
    subprocess.run(MPI + [os.path.join(BUILD, "apps", "shrike"), inp, "--output", d, "--quiet"],
                   check=True)
    stem = os.path.splitext(os.path.basename(inp))[0]
    rows = list(csv.DictReader(open(os.path.join(d, stem + ".csv"))))
    peak_contact = max(float(r["contact_strike_max_pressure"]) for r in rows)
    particles = int(float(rows[0]["particles"]))
    return os.path.join(d, stem + ".e"), peak_contact, particles


def main():
    os.makedirs(IMG, exist_ok=True)
    fig, ax = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    print("P_H = %.4f GPa (Us = %.0f m/s)" % (PH, US))
    print("| spacing (mm) | particles | peak particle pressure at the centre (GPa) | / P_H | at t (us) | "
          "peak plate pressure within D/4 (GPa) | / P_H | at t (us) | largest particle contact pressure (GPa) | / P_H |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for s in SPACINGS:
        exo, peak_contact, n = run(s)
        t, p, count, q = centre_pressure(exo, s)
        k, j = int(np.argmax(p)), int(np.argmax(q))
        print("| %g | %d | %.4f | %.3f | %.0f | %.4f | %.3f | %.0f | %.4f | %.3f |"
              % (s, n, p[k], p[k] / PH, 1000 * t[k], q[j], q[j] / PH, 1000 * t[j], peak_contact,
                 peak_contact / PH), flush=True)
        line, = ax[0].plot(1000 * t, p / PH, label="%g mm (%d particles)" % (s, n))
        ax[1].plot(1000 * t, q / PH, color=line.get_color(), label="%g mm" % s)
    for a in ax:
        a.axhline(1.0, color="k", ls="--", label="P_H (Wilbeck)")
        a.axhline(RHO0 * U0 * U0 / 2 / PH, color="k", ls=":", label="stagnation ρ0 u0²/2")
        a.set_xlabel("time (µs)")
        a.legend(fontsize=8)
    ax[0].set_ylabel("pressure / P_H")
    ax[0].set_title("bird particles within D/4 of the axis, at the plate", fontsize=10)
    ax[1].set_title("plate: contact force within D/4 of the axis / area", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(IMG, "wilbeck_resolution.png"), dpi=110)


if __name__ == "__main__":
    main()
