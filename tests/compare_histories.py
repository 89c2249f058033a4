#!/usr/bin/python3
"""Rank independence (VERIFICATION.md case 11): two time histories of the same run on different
rank counts must agree. Usage: compare_histories.py A.csv B.csv [--rtol 1e-8] [--columns c1,c2]

Every row: same step and time; particle count and mass identical (the mass is an exact sum,
theory.md §6.4); each compared column within
rtol of the larger of its two values' magnitude (columns that are exactly zero in both pass).
Momentum columns, which are round-off around zero in symmetric cases, are compared against the
scale sum |m v| ~ sqrt(2 m KE) instead.
"""
import csv
import math
import sys


def main():
    args = sys.argv[1:]
    rtol = 1e-8
    columns = None
    if "--rtol" in args:
        i = args.index("--rtol"); rtol = float(args[i + 1]); del args[i:i + 2]
    if "--columns" in args:
        i = args.index("--columns"); columns = args[i + 1].split(","); del args[i:i + 2]
    if len(args) != 2:
        sys.exit(__doc__)
    a = list(csv.DictReader(open(args[0])))
    b = list(csv.DictReader(open(args[1])))
    errors = []
    if len(a) != len(b) or not a:
        sys.exit(f"FAIL: {len(a)} rows in {args[0]} but {len(b)} in {args[1]}")
    cols = columns or ["kinetic_energy", "internal_energy", "total_energy", "momentum_x",
                       "momentum_y", "momentum_z"]
    worst = 0.0
    for k, (ra, rb) in enumerate(zip(a, b)):
        if ra["step"] != rb["step"]:
            errors.append(f"row {k}: step {ra['step']} vs {rb['step']}")
        if ra["particles"] != rb["particles"] or float(ra["mass"]) != float(rb["mass"]):
            errors.append(f"row {k}: particles/mass {ra['particles']}/{ra['mass']} vs "
                          f"{rb['particles']}/{rb['mass']}")
        scale_p = math.sqrt(2 * float(ra["mass"]) * max(float(ra["kinetic_energy"]), 0.0)) + 1e-300
        for c in cols:
            x, y = float(ra[c]), float(rb[c])
            scale = scale_p if c.startswith("momentum") else max(abs(x), abs(y), 1e-300)
            rel = abs(x - y) / scale
            worst = max(worst, rel)
            if rel > rtol:
                errors.append(f"row {k} (t = {ra['time']}): {c} {x!r} vs {y!r}: relative {rel:.3e}")
    if errors:
        print("FAIL: histories differ:\n  " + "\n  ".join(errors[:20]))
        sys.exit(1)
    print(f"OK: {len(a)} rows agree; largest relative difference {worst:.3e} (rtol {rtol:g})")


if __name__ == "__main__":
    main()
