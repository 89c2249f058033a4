#!/usr/bin/python3
"""Plots the blade monitor's per-blade history (theory.md §7.1) of a deformable fan run to one PNG
and prints a table of each blade's peaks:

    scripts/blade_plots.py out/fan_birdstrike_titanium/fan_birdstrike_titanium.csv out/.../blades.png

The struck blades (tip deflection above --threshold mm at any time) are drawn: tip deflection
(axial, tangential), root force (axial, tangential) and bending moment (about the blade's
tangential and axial directions), largest plastic strain and damage; the undisturbed blades'
envelope is drawn grey. Columns <monitor>_<blade>_<quantity>, the monitor named by --monitor.
"""
import argparse
import csv
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("history")
    ap.add_argument("output")
    ap.add_argument("--monitor", default="blades")
    ap.add_argument("--threshold", type=float, default=1.0, help="mm: a blade is struck beyond it")
    ap.add_argument("--title", default="")
    args = ap.parse_args()
    rows = list(csv.DictReader(open(args.history)))
    if not rows:
        sys.exit(args.history + ": no rows")
    pat = re.compile("^" + re.escape(args.monitor) + r"_(\d+)_tip_axial$")
    blades = sorted(int(m.group(1)) for c in rows[0] for m in [pat.match(c)] if m)
    if not blades:
        sys.exit("%s: no columns %s_<blade>_tip_axial (is a 'Blades' monitor named '%s' in the input?)"
                 % (args.history, args.monitor, args.monitor))
    t = [float(r["time"]) for r in rows]

    def col(b, q):
        name = "%s_%0*d_%s" % (args.monitor, 3 if max(blades) >= 100 else 2, b, q)
        return [float(r[name]) for r in rows]

    struck = [b for b in blades
              if max(max(abs(v) for v in col(b, "tip_axial")), max(abs(v) for v in col(b, "tip_tangential"))) > args.threshold]
    calm = [b for b in blades if b not in struck]
    panels = [("tip deflection, axial (mm)", "tip_axial", 1), ("tip deflection, tangential (mm)", "tip_tangential", 1),
              ("root force, axial (kN)", "root_force_axial", 1), ("root force, tangential (kN)", "root_force_tangential", 1),
              ("root bending moment about e_t (kN m)", "root_moment_tangential", 1e-3),
              ("root moment about the axis (kN m)", "root_moment_axial", 1e-3),
              ("largest plastic strain", "max_plastic_strain", 1), ("largest damage", "max_damage", 1)]
    fig, axes = plt.subplots(4, 2, figsize=(11, 12), sharex=True)
    for ax, (label, q, scale) in zip(axes.flat, panels):
        if calm:
            lo = [min(scale * col(b, q)[k] for b in calm) for k in range(len(t))]
            hi = [max(scale * col(b, q)[k] for b in calm) for k in range(len(t))]
            ax.fill_between(t, lo, hi, color="0.8", label="%d undisturbed blades" % len(calm))
        for b in struck:
            ax.plot(t, [scale * v for v in col(b, q)], label="blade %d" % b)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("time (ms)")
    axes[0][0].legend(fontsize=8)
    fig.suptitle(args.title or "Per-blade history (%s)" % args.history, fontsize=11)
    fig.tight_layout()
    fig.savefig(args.output, dpi=90)
    print("blades: " + args.output)
    print("| blade | tip axial (mm) | tip tangential (mm) | root force axial / tangential (kN) | "
          "root bending about e_t (kN m) | plastic strain | damage | eroded mass (kg) |")
    print("|---|---|---|---|---|---|---|---|")

    def span(v, scale=1):
        return "%.3g … %.3g" % (scale * min(v), scale * max(v))

    for b in struck:
        print("| %d | %s | %s | %s / %s | %s | %.4f | %.3f | %.3g |" % (
            b, span(col(b, "tip_axial")), span(col(b, "tip_tangential")), span(col(b, "root_force_axial")),
            span(col(b, "root_force_tangential")), span(col(b, "root_moment_tangential"), 1e-3),
            max(col(b, "max_plastic_strain")), max(col(b, "max_damage")), max(col(b, "eroded_mass"))))


if __name__ == "__main__":
    main()
