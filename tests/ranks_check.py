#!/usr/bin/python3
"""Rank independence, bit for bit (issue 18; docs/architecture.md "Sums in a fixed order").

  ranks_check.py --shrike EXE --mpiexec "mpirun ..." --input IN.xml --work DIR
                 [--np 1 2 3 4] [--end-time T] [--replace OLD NEW ...] [--set NAME VALUE ...]

Runs the input uninterrupted at each rank count and compares every run with the first: every
column of every time-history row (written with 17 significant digits, so a row reads back as
the run's doubles) and every variable of the last Exodus frame (nodal, element, global;
particles and elements are written by global id) must have the same bits — no tolerance.
Prints the number of differing values and the largest difference when they do not.
--set NAME VALUE sets a parameter's value wherever <Parameter name="NAME" ...> occurs (e.g.
Reproducible false, to see the test fail).
"""
import argparse
import csv
import os
import re
import subprocess
import sys

import case_input
import netCDF4
import numpy as np


def last_frame(path):
    d = netCDF4.Dataset(path)
    out = {}
    for v in d.variables:
        if v.startswith('vals_') or v.startswith('coord'):
            a = d[v]
            out[v] = np.array(a[-1] if v.startswith('vals_') else a[:], dtype=np.float64)
    out['time_whole'] = np.array(d['time_whole'][:], dtype=np.float64)
    d.close()
    return out


def bits(x):
    return np.ascontiguousarray(x, dtype=np.float64).view(np.uint64)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--shrike', required=True)
    ap.add_argument('--mpiexec', required=True)
    ap.add_argument('--input', required=True)
    ap.add_argument('--work', required=True)
    ap.add_argument('--np', type=int, nargs='+', default=[1, 2, 3, 4])
    ap.add_argument('--end-time', type=float)
    ap.add_argument('--replace', nargs=2, action='append', default=[], metavar=('OLD', 'NEW'))
    ap.add_argument('--set', nargs=2, action='append', default=[], metavar=('NAME', 'VALUE'))
    a = ap.parse_args()

    text = case_input.prepare(a.work, a.input, a.replace)
    if a.end_time is not None:
        text, n = re.subn(r'(<Parameter name="End Time" type="double" value=")[^"]*(")',
                          lambda m: m.group(1) + repr(a.end_time) + m.group(2), text)
        if n != 1:
            sys.exit('FAIL: no End Time in the input')
    for name, value in a.set:
        pat = r'(<Parameter name="' + re.escape(name) + r'" type="[^"]*" value=")[^"]*(")'
        text, n = re.subn(pat, lambda m: m.group(1) + value + m.group(2), text)
        if n == 0:
            # Not in the input: a Parallel parameter is added to its list (created if missing).
            block = f'    <Parameter name="{name}" type="bool" value="{value}"/>\n'
            if '<ParameterList name="Parallel">' in text:
                text = text.replace('<ParameterList name="Parallel">',
                                    '<ParameterList name="Parallel">\n' + block, 1)
            else:
                text = text.replace('<ParameterList name="Time">',
                                    '<ParameterList name="Parallel">\n' + block +
                                    '  </ParameterList>\n  <ParameterList name="Time">', 1)
    # Mesh files named relative to the input: made absolute, since the copy lives elsewhere.
    here = os.path.dirname(os.path.abspath(a.input))
    text = re.sub(r'(<Parameter name="File" type="string" value=")([^"/][^"]*)(")',
                  lambda m: m.group(1) + os.path.join(here, m.group(2)) + m.group(3), text)
    xml = os.path.join(a.work, 'case.xml')
    open(xml, 'w').write(text)
    mpi = a.mpiexec.split()

    runs = []
    for np_ in a.np:
        out = os.path.join(a.work, f'np{np_}')
        cmd = mpi + ['-np', str(np_), a.shrike, xml, '--output', out, '--quiet']
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f'FAIL: {" ".join(cmd)} exited with {r.returncode}:\n{r.stdout}\n{r.stderr}')
        rows = list(csv.reader(open(os.path.join(out, 'case.csv'))))
        runs.append((np_, rows, last_frame(os.path.join(out, 'case.e'))))

    errors = []
    np0, rows0, frame0 = runs[0]
    for np_, rows, frame in runs[1:]:
        if rows[0] != rows0[0] or len(rows) != len(rows0):
            errors.append(f'{np_} ranks: history has {len(rows) - 1} rows / columns {len(rows[0])}, '
                          f'{np0} ranks {len(rows0) - 1} / {len(rows0[0])}')
            continue
        A = np.array(rows0[1:], dtype=np.float64)
        B = np.array(rows[1:], dtype=np.float64)
        diff = bits(A) != bits(B)
        if np.any(diff):
            cols = sorted({rows0[0][k] for k in np.nonzero(diff)[1]})
            first = int(np.nonzero(diff.any(axis=1))[0][0])
            worst = float(np.nanmax(np.nanmax(np.abs(A - B), axis=0) / np.maximum(np.nanmax(np.abs(A), axis=0), 1e-300)))
            errors.append(f'{np_} ranks: {int(diff.sum())} history values differ from {np0} ranks '
                          f'(first at row {first + 1}, step {rows0[first + 1][2]}; columns '
                          f'{", ".join(cols[:8])}; largest difference {worst:.3e} of the column largest magnitude)')
        nvals, ndiff, worst, worst_var = 0, 0, 0.0, ''
        for v, x in frame0.items():
            y = frame.get(v)
            if y is None or y.shape != x.shape:
                errors.append(f'{np_} ranks: last frame {v} missing or of another shape')
                continue
            d = bits(x) != bits(y)
            nvals += x.size
            if np.any(d):
                ndiff += int(d.sum())
                rel = float(np.nanmax(np.abs(x - y)) / max(np.nanmax(np.abs(x)), 1e-300))
                if rel >= worst:
                    worst, worst_var = rel, v
        if ndiff:
            errors.append(f'{np_} ranks: {ndiff} of {nvals} values of the last frame differ from '
                          f'{np0} ranks (largest {worst:.3e} of its magnitude, in {worst_var})')
        else:
            print(f'{np_} ranks: {len(rows) - 1} history rows x {len(rows[0])} columns and '
                  f'{nvals} values of the last frame: the same bits as at {np0} rank(s)')
    if errors:
        print('FAIL:\n  ' + '\n  '.join(errors))
        sys.exit(1)
    print('PASS')


if __name__ == '__main__':
    main()
