#!/usr/bin/python3
"""The Wilbeck bird's pressure at the centre of the plate at several resolutions, against P_H.

usage: scripts/wilbeck_resolution.py [BUILD_DIR] [--flat | --quarter] [--radius R]
                                     [--damping Z] [SPACING ...]
  default    input/bird_plate_coarse.xml (the whole bird) to 0.3 ms, probe radius D/4 = 27.8
             mm, spacings 8 5.5 4 2.75 mm;
  --flat     the bird replaced by a flat-ended cylinder of the same diameter, L = D, to 0.12 ms
             (the case where Wilbeck's P_H holds over the whole struck face, not only at the
             nose);
  --quarter  input/bird_plate_quarter.xml: the quarter y, z >= 0 of the bird with two symmetry
             planes, its first 60 us, probe radius r_c = R u0 / Us = 3.6 mm (the region where a
             hemispherical nose's contact edge outruns the shock, so that P_H holds there),
             spacings 2 1.4 1 mm;
  --radius R the probe's radius (mm); --damping Z the contact's viscous damping (fraction of
             critical, theory.md eq. 52a; default 0.2); --end T the end time (ms); --reuse: take
             a run's history from an earlier call with the same settings instead of running it.

Runs the input with the bird's lattice spacing changed (everything else the same), on 2 ranks,
with the contact's pressure probe (theory.md §5.6) on the disc at the plate's centre: the normal
contact force of the particles in contact there over the disc's area, evaluated every step.
From the time history it takes
  - the probe's peak over all steps (its running maximum `_probe_peak`, so that a spike
    shorter than the history interval is not missed) and its time;
  - the largest pressure of any particle in contact (the interface's `max_pressure`).
Wilbeck's Hugoniot pressure P_H = rho0 Us u0 with the EOS's full Us(u) (VERIFICATION.md) is the
reference for the initial shock at the centre. Writes docs/img/wilbeck_resolution*.png and
prints the table that docs/verification.md quotes.
"""
import csv
import os
import re
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
args = sys.argv[1:]
BUILD = args.pop(0) if args and not args[0].startswith("--") and not re.match(r"^[0-9.]+$", args[0]) \
    else os.path.join(ROOT, "build")
FLAT = QUARTER = False
RADIUS = None
DAMPING = 0.2
WINDOW = 0.015  # ms: the quarter model's early peak, after the first contact on the disc
END = None
REUSE = False
while args and args[0].startswith("--"):
    opt = args.pop(0)
    if opt == "--flat":
        FLAT = True
    elif opt == "--quarter":
        QUARTER = True
    elif opt == "--radius":
        RADIUS = float(args.pop(0))
    elif opt == "--damping":
        DAMPING = float(args.pop(0))
    elif opt == "--end":
        END = float(args.pop(0))
    elif opt == "--reuse":
        REUSE = True
    else:
        sys.exit("wilbeck_resolution.py: unknown option '%s' (valid: --flat, --quarter, --radius R, "
                 "--damping Z, --end T, --reuse)" % opt)
if FLAT and QUARTER:
    sys.exit("wilbeck_resolution.py: --flat and --quarter exclude each other")
if RADIUS is None:
    RADIUS = 3.6 if QUARTER else 111.2 / 4
SPACINGS = [float(a) for a in args] or ([2.0, 1.4, 1.0] if QUARTER else [8.0, 5.5, 4.0, 2.75])
OUT = os.path.join(BUILD, "wilbeck_resolution")
IMG = os.path.join(ROOT, "docs", "img")
MPI = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2"]

RHO0, C, S1, S2, S3, U0, D = 1e-6, 1500.0, 2.5599999, -1.9859999, 0.2268, 116.0, 111.2
# Us = C + S1 u + S2 (u/Us) u + S3 (u/Us)^2 u (VERIFICATION.md case 6), by fixed-point iteration.
US = C + S1 * U0
for _ in range(100):
    US = C + S1 * U0 + S2 * (U0 / US) * U0 + S3 * (U0 / US) ** 2 * U0
PH = RHO0 * US * U0  # GPa (kg/mm^3 * mm/ms * mm/ms)


def run(spacing):
    base = open(os.path.join(ROOT, "input", "bird_plate_quarter.xml" if QUARTER else "bird_plate_coarse.xml")).read()
    text = re.sub(r'(name="Spacing" type="double" value=")[0-9.]+', r"\g<1>%g" % spacing, base)
    if not QUARTER:
        text = re.sub(r'(name="End Time" type="double" value=")[0-9.]+', r"\g<1>0.3", text)
        text = re.sub(r'(name="Interval" type="double" value=")[0-9.]+', r"\g<1>0.05", text)
        text = re.sub(r'(name="History Interval" type="double" value=")[0-9.]+', r"\g<1>0.0005", text)
    if FLAT:
        # A flat-ended cylinder, L = D, from its base centre along +x; its face 5.8 mm from the
        # plate (as the bird's nose).
        text = text.replace('value="Bird"', 'value="Cylinder"')
        text = re.sub(r'(name="Center" type="Array\(double\)" value=")\{-117, 0, 0\}',
                      r"\g<1>{%g, 0, 0}" % (-D - 5.8), text)
        text = text.replace('<Parameter name="Diameter" type="double" value="111.2"/>',
                            '<Parameter name="Radius" type="double" value="%g"/>' % (D / 2))
        text = text.replace('<Parameter name="Length" type="double" value="222.4"/>',
                            '<Parameter name="Length" type="double" value="%g"/>' % D)
        text = re.sub(r'(name="End Time" type="double" value=")[0-9.]+', r"\g<1>0.12", text)
    if END is not None:
        text = re.sub(r'(name="End Time" type="double" value=")[0-9.]+', r"\g<1>%g" % END, text)
    # The probe: a disc of radius RADIUS on the plate's face, on the axis; the damping.
    for k in ("Probe Radius", "Probe Center", "Damping"):
        text = re.sub(r'\s*<Parameter name="%s"[^>]*/>' % k, "", text)
    probe = ('<Parameter name="Probe Radius" type="double" value="%g"/>\n'
             '      <Parameter name="Probe Center" type="Array(double)" value="{0, 0, 0}"/>\n'
             '      <Parameter name="Damping" type="double" value="%g"/>\n'
             '      <Parameter name="Master Parts"' % (RADIUS, DAMPING))
    text = text.replace('<Parameter name="Master Parts"', probe, 1)
    name = "wilbeck_%s%gmm_r%g_d%g%s" % ("flat_" if FLAT else "quarter_" if QUARTER else "", spacing,
                                          RADIUS, DAMPING, "" if END is None else "_end%g" % END)
    os.makedirs(OUT, exist_ok=True)
    inp = os.path.join(OUT, name.replace(".", "p") + ".xml")
    open(inp, "w").write(text)
    d = os.path.join(OUT, "out")
    stem = os.path.splitext(os.path.basename(inp))[0]
    if not (REUSE and os.path.exists(os.path.join(d, stem + ".csv"))):
        subprocess.run(MPI + [os.path.join(BUILD, "apps", "shrike"), inp, "--output", d, "--quiet"],
                       check=True)
    rows = list(csv.DictReader(open(os.path.join(d, stem + ".csv"))))
    col = lambda k: np.array([float(r[k]) for r in rows])
    return dict(t=col("time"), probe=col("contact_strike_probe_pressure"),
                running=col("contact_strike_probe_peak"), peak=col("contact_strike_probe_peak")[-1],
                largest=col("contact_strike_max_pressure").max(),
                particles=int(float(rows[0]["particles"])))


def main():
    os.makedirs(IMG, exist_ok=True)
    fig, ax = plt.subplots(figsize=(7, 4.2))
    print("P_H = %.4f GPa (Us = %.0f m/s)" % (PH, US))
    print("| spacing (mm) | particles | probe peak, every step (GPa) | / P_H | at t (us) | "
          "largest pressure of a particle in contact (GPa) | / P_H |%s"
          % (" probe peak in the first %g us after the first contact / P_H |" % (1000 * WINDOW)
             if QUARTER else ""))
    print("|---|---|---|---|---|---|---|%s" % ("---|" if QUARTER else ""))
    for s in SPACINGS:
        r = run(s)
        k = int(np.argmax(r["probe"]))
        # Quarter model: times from the first contact on the disc (the lattice's first layer
        # sits a spacing-dependent distance behind the nose).
        touched = np.nonzero(r["probe"] > 0)[0]
        t0 = r["t"][touched[0]] if QUARTER and len(touched) else 0.0
        # The probe's running maximum (over every step) at t0 + WINDOW.
        early = ""
        if QUARTER:
            j = np.searchsorted(r["t"], t0 + WINDOW)
            early = " %.3f |" % (r["running"][min(j, len(r["t"]) - 1)] / PH) if j < len(r["t"]) else " (run too short) |"
        print("| %g | %d | %.4f | %.3f | %.1f%s | %.4f | %.3f |%s"
              % (s, r["particles"], r["peak"], r["peak"] / PH, 1000 * (r["t"][k] - t0),
                 " after the first contact at %.1f" % (1000 * t0) if QUARTER else "", r["largest"],
                 r["largest"] / PH, early), flush=True)
        ax.plot(1000 * (r["t"] - t0), r["probe"] / PH, lw=0.9,
                label="%g mm (%d particles): peak %.2f P_H" % (s, r["particles"], r["peak"] / PH))
    ax.axhline(1.0, color="k", ls="--", label="P_H (Wilbeck)")
    ax.axhline(RHO0 * U0 * U0 / 2 / PH, color="k", ls=":", label="stagnation ρ0 u0²/2")
    ax.set_xlabel("time after the first contact on the disc (µs)" if QUARTER else "time (µs)")
    ax.set_ylabel("probe pressure / P_H")
    what = "flat-ended cylinder" if FLAT else "bird, quarter model" if QUARTER else "bird"
    ax.set_title("%s: contact pressure on the plate within %.1f mm of the axis\n"
                 "(probe every step), contact damping %g" % (what, RADIUS, DAMPING),
                 fontsize=9)
    if QUARTER:
        ax.set_xlim(-2, None)
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    suffix = ("_quarter" if QUARTER else "") + ("_flat" if FLAT else "")
    if abs(RADIUS - (3.6 if QUARTER else D / 4)) > 1e-9:
        suffix += "_r%g" % RADIUS
    fig.savefig(os.path.join(IMG, "wilbeck_resolution%s.png" % suffix), dpi=110)


if __name__ == "__main__":
    main()
