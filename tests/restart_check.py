#!/usr/bin/python3
"""Checkpoint and restart from the command line (docs/architecture.md, "Checkpoint and restart").

  restart_check.py --shrike EXE --mpiexec "mpirun ..." --input IN.xml --work DIR
                   [--end-time T] [--every N] [--np-first A] [--np-second B]
                   [--signal | --no-restart] [--rtol R] [--replace OLD NEW ...]

Runs the input to its end uninterrupted at A ranks (the reference), then again at A ranks with a
checkpoint every N steps, stopped either by its step limit ('Max Steps' = N: the checkpoint at
step N) or, with --signal, by SIGTERM sent to its ranks once the first checkpoint exists (the
run must exit with 75 after writing a last checkpoint). The run is then continued with
--restart from its newest checkpoint at B ranks to the end. Passes when the continued run's
final result frame (every nodal and element variable and every global) agrees with the
reference's within rtol of each variable's largest magnitude, its time history has the
reference's rows (step by step, each column within rtol of its largest magnitude; momentum
within rtol of sqrt(2 m KE), vector components within rtol of the vector's size), and its
result series has the reference's frame times. --replace edits the input first (each OLD must
occur in it; e.g. a shorter gap so that a contact starts within a short test).

With --no-restart the second run is the same input uninterrupted at B ranks: the comparison is
then of rank independence (issue 4: every particle's fields in the final frame, gathered by
global id, and the history, on A and B ranks).
"""
import argparse
import csv
import glob
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import netCDF4
import numpy as np


def with_checkpoints(text, end_time, every, max_steps):
    block = (f'  <ParameterList name="Checkpoint">\n'
             f'    <Parameter name="Interval Steps" type="int" value="{every}"/>\n'
             f'  </ParameterList>\n')
    text = text.replace('<ParameterList name="Time">', block + '  <ParameterList name="Time">', 1)
    extra = ''
    if end_time is not None:
        text = re.sub(r'(<Parameter name="End Time" type="double" value=")[^"]*(")',
                      lambda m: m.group(1) + repr(end_time) + m.group(2), text)
    if max_steps is not None:
        extra = f'\n    <Parameter name="Max Steps" type="int" value="{max_steps}"/>'
    return text.replace('<ParameterList name="Time">', '<ParameterList name="Time">' + extra, 1)


def final_frame(path):
    d = netCDF4.Dataset(path)
    out = {}
    for v in d.variables:
        if v.startswith('vals_'):
            out[v] = np.array(d[v][-1])
    out['time'] = np.array(d['time_whole'][:])
    d.close()
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--shrike', required=True)
    ap.add_argument('--mpiexec', required=True)
    ap.add_argument('--input', required=True)
    ap.add_argument('--work', required=True)
    ap.add_argument('--end-time', type=float)
    ap.add_argument('--every', type=int, default=50)
    ap.add_argument('--np-first', type=int, default=1)
    ap.add_argument('--np-second', type=int, default=1)
    ap.add_argument('--signal', action='store_true')
    ap.add_argument('--no-restart', action='store_true')
    ap.add_argument('--rtol', type=float, default=1e-12)
    ap.add_argument('--replace', nargs=2, action='append', default=[], metavar=('OLD', 'NEW'))
    a = ap.parse_args()

    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    text = open(a.input).read()
    for old, new in a.replace:
        if old not in text:
            sys.exit(f'FAIL: --replace: {old!r} is not in {a.input}')
        text = text.replace(old, new, 1)
    mpi = a.mpiexec.split()

    def run(np_, xml, out, extra=(), expect=0):
        cmd = mpi + ['-np', str(np_), a.shrike, xml, '--output', out, '--quiet'] + list(extra)
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != expect:
            sys.exit(f'FAIL: {" ".join(cmd)} exited with {r.returncode}, expected {expect}:\n'
                     f'{r.stdout}\n{r.stderr}')
        return r

    ref_xml = os.path.join(a.work, 'case.xml')
    open(ref_xml, 'w').write(with_checkpoints(text, a.end_time, 0, None))
    run(a.np_first, ref_xml, os.path.join(a.work, 'ref'))

    part_dir = os.path.join(a.work, 'part')
    if a.no_restart:
        run(a.np_second, ref_xml, part_dir)
        print(f'the same run at {a.np_second} rank(s)')
    elif a.signal:
        xml = os.path.join(a.work, 'case.xml')
        open(xml, 'w').write(with_checkpoints(text, a.end_time, a.every, None))
        cmd = mpi + ['-np', str(a.np_first), a.shrike, xml, '--output', part_dir, '--quiet']
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        t0 = time.time()
        while not glob.glob(os.path.join(part_dir, '*.ckpt.*.h5')):
            if p.poll() is not None:
                sys.exit(f'FAIL: the run ended before its first checkpoint:\n{p.stdout.read()}')
            if time.time() - t0 > 120:
                p.kill()
                sys.exit('FAIL: no checkpoint within 120 s')
            time.sleep(0.02)
        # SIGTERM to the ranks (mpirun's children), as a batch system does at its time limit.
        ranks = subprocess.run(['pgrep', '-P', str(p.pid)], capture_output=True, text=True).stdout.split()
        if not ranks:
            p.kill()
            sys.exit('FAIL: no rank processes found under mpirun')
        for r in ranks:
            os.kill(int(r), signal.SIGTERM)
        out, _ = p.communicate(timeout=120)
        if p.returncode != 75:
            sys.exit(f'FAIL: the signalled run exited with {p.returncode}, expected 75:\n{out}')
        if not re.search(r'stopped by a signal at step \d+; checkpoint', out or ''):
            sys.exit(f'FAIL: no stop message:\n{out}')
        print(f'signalled run: exit 75 ({len(ranks)} rank(s) signalled)')
    else:
        xml = os.path.join(a.work, 'case.xml')
        open(xml, 'w').write(with_checkpoints(text, a.end_time, a.every, a.every))
        run(a.np_first, xml, part_dir)
    if not a.no_restart:
        series = sorted(glob.glob(os.path.join(part_dir, '*.ckpt.*.h5')))
        if not series:
            sys.exit('FAIL: no checkpoint written')
        if glob.glob(os.path.join(part_dir, '*.tmp')):
            sys.exit('FAIL: a temporary checkpoint was left behind')
        ckpt = series[-1]
        print(f'continuing from {os.path.basename(ckpt)} at {a.np_second} rank(s)')
        # The continuation runs to the end (no step limit).
        open(xml, 'w').write(with_checkpoints(text, a.end_time, a.every, None))
        run(a.np_second, xml, part_dir, ['--restart', ckpt])

    # Final frames.
    ref = final_frame(os.path.join(a.work, 'ref', 'case.e'))
    got = final_frame(os.path.join(part_dir, 'case.e'))
    errors = []
    if ref['time'].shape != got['time'].shape or np.any(np.abs(ref['time'] - got['time']) >
                                                        a.rtol * max(1e-300, np.max(np.abs(ref['time'])))):
        errors.append(f'frame times differ: {ref["time"]} vs {got["time"]}')
    worst, worst_var = 0.0, ''
    for v, x in ref.items():
        if v == 'time':
            continue
        y = got.get(v)
        if y is None or y.shape != x.shape:
            errors.append(f'{v}: missing or of another shape')
            continue
        scale = max(np.max(np.abs(x)), 1e-300)
        rel = float(np.max(np.abs(x - y)) / scale)
        if rel >= worst:
            worst, worst_var = rel, v
        if rel > a.rtol:
            errors.append(f'final frame {v}: largest difference {rel:.3e} of its largest magnitude')
    # Histories: the same rows.
    ra = list(csv.reader(open(os.path.join(a.work, 'ref', 'case.csv'))))
    rb = list(csv.reader(open(os.path.join(part_dir, 'case.csv'))))
    hworst, hworst_col = 0.0, ''
    if len(ra) != len(rb) or ra[0] != rb[0]:
        errors.append(f'history: {len(ra)} rows vs {len(rb)}')
    else:
        A = np.array(ra[1:], dtype=float)
        B = np.array(rb[1:], dtype=float)
        if np.any(A[:, 2] != B[:, 2]):
            errors.append('history: the steps differ')
        scale = np.maximum(np.max(np.abs(A), axis=0), 1e-300)
        # Momentum is round-off around zero in symmetric cases: compared against the scale
        # sum |m v| ~ sqrt(2 m KE), as in compare_histories.py.
        col = {c: k for k, c in enumerate(ra[0])}
        pscale = np.sqrt(2 * np.max(A[:, col['mass']]) * np.max(np.abs(A[:, col['kinetic_energy']])))
        for c in ('momentum_x', 'momentum_y', 'momentum_z'):
            scale[col[c]] = max(scale[col[c]], pscale)
        # Vector columns (<name>_x, _y, _z: forces, moments) against the vector's magnitude: a
        # component that is round-off around zero (the tangential force of a normal impact)
        # has no scale of its own.
        for c, k in col.items():
            if c[-2:] in ('_x', '_y', '_z'):
                ks = [col[c[:-2] + s] for s in ('_x', '_y', '_z') if c[:-2] + s in col]
                scale[k] = max(scale[j] for j in ks)
        rel = np.max(np.abs(A - B), axis=0) / scale
        hworst = float(np.max(rel))
        hworst_col = ra[0][int(np.argmax(rel))]
        for k in np.nonzero(rel > a.rtol)[0]:
            errors.append(f'history column {ra[0][k]}: {rel[k]:.3e}')
    if errors:
        print('FAIL:\n  ' + '\n  '.join(errors[:30]))
        sys.exit(1)
    print(f'OK: final frame agrees to {worst:.3e} ({worst_var}), history ({len(ra) - 1} rows) to '
          f'{hworst:.3e} ({hworst_col}) (rtol {a.rtol:g})')


if __name__ == '__main__':
    main()
