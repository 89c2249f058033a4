#!/usr/bin/python3
"""Compares the loads on the fan of several bird-strike runs (issue 7: the SPH bird against the
Lagrangian bird, as the LS-DYNA reference studies did): the contact force on the fan (axial x
and tangential z at the aim point y = 600 mm, z = 0 on a +x rotation; summed over the
interfaces named "... on fan") and the moment about the fan axis (the sum of the rigid bodies' moment_x columns), in one PNG; prints a Markdown table
of first contact, peaks and impulses.

    scripts/fan_compare.py -o docs/img/fan_sph_vs_lagrangian.png \
        "SPH bird=out/fan_birdstrike/fan_birdstrike.csv" \
        "Lagrangian bird=out/fan_birdstrike_lagrangian/fan_birdstrike_lagrangian.csv"
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def load(path):
    """Time, the force on the fan (the sum over the contact interfaces named '... on fan': the
    hybrid bird has one for its nodes and one for its particles) and the moment about the axis."""
    rows = list(csv.DictReader(open(path)))
    if not rows:
        sys.exit(path + ": no rows")
    t = [float(r["time"]) for r in rows]
    force = [c for c in rows[0] if c.startswith("contact_") and c.endswith("_force_x")]
    if not force:
        sys.exit(path + ": no contact force columns")
    onFan = [c for c in force if c.endswith(" on fan_force_x")]
    bases = [c[: -len("_force_x")] for c in (onFan or force[:1])]
    col = lambda n: [float(r[n]) for r in rows]
    f = {c: [sum(v) for v in zip(*(col(b + "_force_" + c) for b in bases))] for c in "xyz"}
    m = [0.0] * len(t)
    for c in rows[0]:
        if c.startswith("rigid_") and c.endswith("_moment_x"):
            m = [a + b for a, b in zip(m, col(c))]
    return t, f, m


def integral(t, y):
    return sum(0.5 * (y[i] + y[i - 1]) * (t[i] - t[i - 1]) for i in range(1, len(t)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+", help="LABEL=HISTORY.csv")
    ap.add_argument("-o", "--output", required=True, help="the PNG to write")
    ap.add_argument("--end", type=float, default=float("inf"),
                    help="compare up to this time (ms): a common window for runs of different lengths")
    a = ap.parse_args()
    fig, ax = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    if a.end < float("inf"):
        print("over 0 - %g ms" % a.end)
    print("| quantity | " + " | ".join(r.split("=", 1)[0] for r in a.runs) + " |")
    print("|---|" + "---|" * len(a.runs))
    table = {}
    for run in a.runs:
        if "=" not in run:
            sys.exit("give each run as LABEL=HISTORY.csv, not '%s'" % run)
        label, path = run.split("=", 1)
        t, f, m = load(path)
        n = sum(1 for ti in t if ti <= a.end * (1 + 1e-9))
        t, m = t[:n], m[:n]
        f = {c: v[:n] for c, v in f.items()}
        ax[0].plot(t, f["x"], label=label)
        ax[1].plot(t, f["z"], label=label)
        ax[2].plot(t, [v / 1000 for v in m], label=label)
        mag = [(x * x + y * y + z * z) ** 0.5 for x, y, z in zip(f["x"], f["y"], f["z"])]
        first = next((ti for ti, v in zip(t, mag) if v > 1e-6 * max(max(mag), 1e-300)), float("nan"))
        ipk = max(range(len(t)), key=lambda i: mag[i])
        rows = [
            ("first contact (ms)", "%.3f" % first),
            ("peak force magnitude (kN), at (ms)", "%.0f at %.3f" % (mag[ipk], t[ipk])),
            ("peak axial force F_x (kN)", "%.0f" % max(f["x"], key=abs)),
            ("peak tangential force F_z (kN)", "%.0f" % max(f["z"], key=abs)),
            ("impulse axial / tangential (kN ms)", "%.0f / %.0f" % (integral(t, f["x"]), integral(t, f["z"]))),
            ("peak moment about the axis (kN m)", "%.0f" % (max(m, key=abs) / 1000)),
            ("angular impulse (kN m ms)", "%.0f" % (integral(t, m) / 1000)),
        ]
        for k, v in rows:
            table.setdefault(k, []).append(v)
    for k, v in table.items():
        print("| %s | %s |" % (k, " | ".join(v)))
    ax[0].set_ylabel("axial force F_x (kN)")
    ax[1].set_ylabel("tangential force F_z (kN)\n(at the aim point)")
    ax[2].set_ylabel("moment about the fan axis (kN m)")
    ax[2].set_xlabel("time (ms)")
    for x in ax:
        x.axhline(0, color="grey", lw=0.5)
        x.legend()
    fig.suptitle("Bird strike on the fan: contact force on the fan and moment about its axis")
    fig.tight_layout()
    fig.savefig(a.output, dpi=110)
    print("plot: " + a.output)


if __name__ == "__main__":
    main()
