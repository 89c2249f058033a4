#!/usr/bin/python3
"""Checkpoint and restart from the command line (docs/architecture.md, "Checkpoint and restart").

  restart_check.py --shrike EXE --mpiexec "mpirun ..." --input IN.xml --work DIR
                   [--end-time T] [--every N] [--np-first A] [--np-second B]
                   [--signal TERM|INT|USR1|USR2 [--to ranks|mpirun] [--kill-timeout S] [--repeat N]
                    | --wall-limit MIN | --each [--max-steps M] | --no-restart]
                   [--rtol R | --exact] [--require-active COLUMN] [--replace OLD NEW ...]

Runs the input to its end uninterrupted at A ranks (the reference), then again at A ranks with a
checkpoint every N steps, stopped
- by its step limit ('Max Steps' = N: the checkpoint at step N; the default);
- with --signal, by that signal once the first checkpoint exists: sent to the ranks (mpirun's
  children, as srun or a batch system's time limit does) or to mpirun (--to mpirun: as a
  Ctrl-C or a time limit that signals the launcher does; Open MPI's mpirun forwards SIGUSR1 and
  SIGUSR2, and on SIGTERM or SIGINT sends the ranks SIGTERM after odls_base_sigkill_timeout
  seconds, --kill-timeout, and SIGKILL as long again after that). The run must print
  "shrike: stopped by SIG... at step S ...: checkpoint FILE ..." and exit with 75: mpirun's exit
  code when only the ranks were signalled or the signal was forwarded; when mpirun itself was
  told to end (TERM, INT) its own code is Open MPI's (1) whatever the ranks return, so the
  ranks' codes are taken from a wrapper (tests/rank_exit.sh) and must be 75 (at least one rank
  must have written its code: mpirun may kill a rank once another has ended);
- with --wall-limit, by its 'Wall Time Limit' (minutes): the same message and exit 75;
- with --each, by 'Max Steps' = M (default: the end), every checkpoint kept.
The run is then continued with --restart at B ranks to the end: from the checkpoint the stop
message names (it must be the newest of the series), or with --each from every checkpoint of
the series, each continuation in a copy of the outputs. Passes when every continuation's final
result frame (every nodal and element variable and every global) agrees with the reference's
and its time history has the reference's rows: with --exact bit for bit (the history is
written with 17 significant digits, so equal text is equal bits), otherwise within rtol of each
variable's largest magnitude (momentum within rtol of sqrt(2 m KE), vector components within
rtol of the vector's size); and its result series has the reference's frame times. No
temporary checkpoint may be left. --require-active COLUMN: at least one continued checkpoint's
step has COLUMN > 0 in the reference history (a checkpoint in the middle of a contact).
--replace edits the input first (each OLD must occur in it; e.g. a shorter gap so that a
contact starts within a short test).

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

import case_input
import netCDF4
import numpy as np

STOP = re.compile(r'shrike: stopped by (SIGTERM|SIGINT|SIGUSR1|SIGUSR2|the wall time limit)'
                  r'.* at step (\d+), time \S+ ms: checkpoint (\S+) and the last result frame '
                  r'written; continue with --restart (\S+) \(exit code 75\)')


def edited(text, end_time, every, max_steps, keep=None, wall_limit=None):
    lines = [f'    <Parameter name="Interval Steps" type="int" value="{every}"/>']
    if keep is not None:
        lines.append(f'    <Parameter name="Keep" type="int" value="{keep}"/>')
    if wall_limit is not None:
        lines.append(f'    <Parameter name="Wall Time Limit" type="double" value="{wall_limit!r}"/>')
    block = '  <ParameterList name="Checkpoint">\n' + '\n'.join(lines) + '\n  </ParameterList>\n'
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
    d.set_auto_mask(False)
    out = {}
    for v in d.variables:
        if v.startswith('vals_'):
            out[v] = np.array(d[v][-1], dtype=np.float64)
    out['time'] = np.array(d['time_whole'][:], dtype=np.float64)
    d.close()
    return out


def history(path):
    return list(csv.reader(open(path)))


def compare(ref_dir, got_dir, a):
    """The differences of got_dir's final frame and history from ref_dir's; and a summary."""
    ref = final_frame(os.path.join(ref_dir, 'case.e'))
    got = final_frame(os.path.join(got_dir, 'case.e'))
    errors = []
    if a.exact:
        if ref['time'].shape != got['time'].shape or np.any(ref['time'] != got['time']):
            errors.append(f'frame times differ: {ref["time"]} vs {got["time"]}')
    elif ref['time'].shape != got['time'].shape or np.any(
            np.abs(ref['time'] - got['time']) > a.rtol * max(1e-300, np.max(np.abs(ref['time'])))):
        errors.append(f'frame times differ: {ref["time"]} vs {got["time"]}')
    worst, worst_var, nvar = 0.0, '', 0
    for v, x in ref.items():
        if v == 'time':
            continue
        y = got.get(v)
        if y is None or y.shape != x.shape:
            errors.append(f'{v}: missing or of another shape')
            continue
        nvar += 1
        if a.exact:
            bad = np.count_nonzero(x.view(np.uint64) != y.view(np.uint64))
            if bad:
                scale = max(np.max(np.abs(x)), 1e-300)
                errors.append(f'final frame {v}: {bad} of {x.size} values differ in their bits '
                              f'(largest difference {np.max(np.abs(x - y)) / scale:.3e} of its '
                              f'largest magnitude)')
            continue
        scale = max(np.max(np.abs(x)), 1e-300)
        rel = float(np.max(np.abs(x - y)) / scale)
        if rel >= worst:
            worst, worst_var = rel, v
        if rel > a.rtol:
            errors.append(f'final frame {v}: largest difference {rel:.3e} of its largest magnitude')
    ra = history(os.path.join(ref_dir, 'case.csv'))
    rb = history(os.path.join(got_dir, 'case.csv'))
    hworst, hworst_col = 0.0, ''
    if len(ra) != len(rb) or ra[0] != rb[0]:
        errors.append(f'history: {len(ra)} rows vs {len(rb)}')
    elif a.exact:
        for k, (x, y) in enumerate(zip(ra[1:], rb[1:])):
            cols = [ra[0][j] for j in range(len(x)) if x[j] != y[j]]
            if cols:
                errors.append(f'history row {k + 1} (step {x[2]}): {len(cols)} column(s) differ in '
                              f'their bits: {", ".join(cols[:6])}: e.g. {x[ra[0].index(cols[0])]} '
                              f'vs {y[ra[0].index(cols[0])]}')
                if len(errors) > 10:
                    break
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
    if a.exact:
        summary = (f'bit for bit: {nvar} variables of the final frame, history ({len(ra) - 1} '
                   f'rows x {len(ra[0])} columns)')
    else:
        summary = (f'final frame agrees to {worst:.3e} ({worst_var}), history ({len(ra) - 1} rows) '
                   f'to {hworst:.3e} ({hworst_col}) (rtol {a.rtol:g})')
    return errors, summary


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
    ap.add_argument('--signal', choices=['TERM', 'INT', 'USR1', 'USR2'])
    ap.add_argument('--to', choices=['ranks', 'mpirun'], default='ranks')
    ap.add_argument('--kill-timeout', type=int,
                    help="mpirun's odls_base_sigkill_timeout (s), set in its environment")
    ap.add_argument('--repeat', type=int, default=1,
                    help='send the signal to the ranks this many times, 5 ms apart')
    ap.add_argument('--wall-limit', type=float, help="'Wall Time Limit' (min)")
    ap.add_argument('--each', action='store_true')
    ap.add_argument('--max-steps', type=int)
    ap.add_argument('--no-restart', action='store_true')
    ap.add_argument('--rtol', type=float, default=1e-12)
    ap.add_argument('--exact', action='store_true')
    ap.add_argument('--require-active')
    ap.add_argument('--replace', nargs=2, action='append', default=[], metavar=('OLD', 'NEW'))
    a = ap.parse_args()

    text = case_input.prepare(a.work, a.input, a.replace)
    mpi = a.mpiexec.split()

    def run(np_, xml, out, extra=(), expect=0):
        cmd = mpi + ['-np', str(np_), a.shrike, xml, '--output', out, '--quiet'] + list(extra)
        t0 = time.time()
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != expect:
            sys.exit(f'FAIL: {" ".join(cmd)} exited with {r.returncode}, expected {expect}:\n'
                     f'{r.stdout}\n{r.stderr}')
        return r, time.time() - t0

    xml = os.path.join(a.work, 'case.xml')
    open(xml, 'w').write(edited(text, a.end_time, 0, None))
    _, ref_seconds = run(a.np_first, xml, os.path.join(a.work, 'ref'))
    print(f'reference: {ref_seconds:.1f} s at {a.np_first} rank(s)')

    part_dir = os.path.join(a.work, 'part')
    named = None  # the checkpoint the stop message names
    if a.no_restart:
        run(a.np_second, xml, part_dir)
        print(f'the same run at {a.np_second} rank(s)')
    elif a.signal or a.wall_limit is not None:
        if a.signal:
            open(xml, 'w').write(edited(text, a.end_time, a.every, None))
        else:
            open(xml, 'w').write(edited(text, a.end_time, 0, None, wall_limit=a.wall_limit))
        env = dict(os.environ)
        if a.kill_timeout is not None:
            env['OMPI_MCA_odls_base_sigkill_timeout'] = str(a.kill_timeout)
        rc_dir = os.path.join(a.work, 'rc')
        os.makedirs(rc_dir)
        wrapper = ([os.path.join(os.path.dirname(os.path.abspath(__file__)), 'rank_exit.sh'), rc_dir]
                   if a.signal and a.to == 'mpirun' else [])
        cmd = mpi + ['-np', str(a.np_first)] + wrapper + [a.shrike, xml, '--output', part_dir, '--quiet']
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
        t0 = time.time()
        if a.signal:
            while not glob.glob(os.path.join(part_dir, '*.ckpt.*.h5')):
                if p.poll() is not None:
                    sys.exit(f'FAIL: the run ended before its first checkpoint:\n{p.stdout.read()}')
                if time.time() - t0 > 120:
                    p.kill()
                    sys.exit('FAIL: no checkpoint within 120 s')
                time.sleep(0.02)
            sig = getattr(signal, 'SIG' + a.signal)
            if a.to == 'mpirun':
                os.kill(p.pid, sig)
                print(f'SIG{a.signal} sent to mpirun after {time.time() - t0:.1f} s')
            else:
                ranks = subprocess.run(['pgrep', '-P', str(p.pid)], capture_output=True,
                                       text=True).stdout.split()
                if not ranks:
                    p.kill()
                    sys.exit('FAIL: no rank processes found under mpirun')
                # --repeat: the same signal again every 5 ms while the ranks live (while they
                # finish the step and write the checkpoint: a second signal must change nothing).
                sent = 0
                for k in range(a.repeat):
                    for r in ranks:
                        try:
                            os.kill(int(r), sig)
                            sent += 1
                        except ProcessLookupError:
                            pass
                    if p.poll() is not None:
                        break
                    time.sleep(0.005)
                print(f'SIG{a.signal} sent to {len(ranks)} rank(s) after {time.time() - t0:.1f} s'
                      + (f' ({sent} signals in all)' if a.repeat > 1 else ''))
        out, _ = p.communicate(timeout=300)
        seconds = time.time() - t0
        m = STOP.search(out or '')
        if not m:
            sys.exit(f'FAIL: no stop message (exit code {p.returncode}):\n{out}')
        expected = 'the wall time limit' if a.signal is None else (
            'SIGTERM' if a.to == 'mpirun' and a.signal in ('TERM', 'INT') else 'SIG' + a.signal)
        if m.group(1) != expected:
            sys.exit(f'FAIL: stopped by {m.group(1)}, expected {expected}:\n{out}')
        if wrapper:
            codes = {}
            for f in sorted(glob.glob(os.path.join(rc_dir, 'rc.*'))):
                codes[f.rsplit('.', 1)[1]] = int(open(f).read())
            # A rank still in its last half second when another has ended may be killed by
            # mpirun before its wrapper writes: every code written must be 75, at least one.
            if not codes or any(c != 75 for c in codes.values()):
                sys.exit(f'FAIL: the ranks exited with {codes} (rank: code), expected 75:\n{out}')
            # mpirun told to end reports its own code (Open MPI: 1); forwarded signals pass 75.
            allowed = (75, 1) if a.signal in ('TERM', 'INT') else (75,)
            if p.returncode not in allowed:
                sys.exit(f'FAIL: mpirun exited with {p.returncode}, expected one of {allowed}:\n{out}')
            print(f'stopped run: rank(s) {", ".join(sorted(codes))} of {a.np_first} exited with 75 '
                  f'(wrapper), mpirun with {p.returncode}')
        elif p.returncode != 75:
            sys.exit(f'FAIL: the stopped run exited with {p.returncode}, expected 75:\n{out}')
        else:
            print('stopped run: exit 75')
        named = m.group(3)
        if m.group(4) != named or not os.path.isfile(named):
            sys.exit(f'FAIL: the message names {named}, which is not a checkpoint:\n{out}')
        print(f'  {m.group(0)} ({seconds:.1f} s)')
    elif a.each:
        open(xml, 'w').write(edited(text, a.end_time, a.every, a.max_steps, keep=1000))
        run(a.np_first, xml, part_dir)
    else:
        open(xml, 'w').write(edited(text, a.end_time, a.every, a.every))
        run(a.np_first, xml, part_dir)

    if a.no_restart:
        errors, summary = compare(os.path.join(a.work, 'ref'), part_dir, a)
        if errors:
            print('FAIL:\n  ' + '\n  '.join(errors[:30]))
            sys.exit(1)
        print('OK: ' + summary)
        return

    series = sorted(glob.glob(os.path.join(part_dir, '*.ckpt.*.h5')))
    if not series:
        sys.exit('FAIL: no checkpoint written')
    if glob.glob(os.path.join(part_dir, '*.tmp')):
        sys.exit('FAIL: a temporary checkpoint was left behind')
    if named is not None and os.path.abspath(named) != os.path.abspath(series[-1]):
        sys.exit(f'FAIL: the stop message names {named}, the newest checkpoint is {series[-1]}')
    chosen = series if a.each else [series[-1]]
    ref_hist = history(os.path.join(a.work, 'ref', 'case.csv'))
    active_col = None
    if a.require_active:
        if a.require_active not in ref_hist[0]:
            sys.exit(f'FAIL: --require-active: no column {a.require_active} in the history')
        active_col = ref_hist[0].index(a.require_active)
    # The continuation runs to the end (no step limit).
    open(xml, 'w').write(edited(text, a.end_time, a.every, None))
    failed, active_seen = False, False
    for ckpt in chosen:
        step = int(re.search(r'\.ckpt\.(\d+)\.h5$', ckpt).group(1))
        cont = os.path.join(a.work, f'continued.{step}')
        shutil.copytree(part_dir, cont)
        note = ''
        if active_col is not None:
            rows = [r for r in ref_hist[1:] if int(r[2]) == step]
            active = float(rows[0][active_col]) if rows else 0.0
            active_seen = active_seen or active > 0
            note = f', {a.require_active} = {active:g} at that step'
        _, seconds = run(a.np_second, xml, cont, ['--restart', os.path.join(cont, os.path.basename(ckpt))])
        errors, summary = compare(os.path.join(a.work, 'ref'), cont, a)
        print(f'continued from step {step} at {a.np_second} rank(s) ({seconds:.1f} s{note}): ' +
              ('FAIL' if errors else 'OK: ' + summary))
        for e in errors[:30]:
            print('  ' + e)
        failed = failed or bool(errors)
    if active_col is not None and not active_seen:
        print(f'FAIL: no continued checkpoint is at a step with {a.require_active} > 0')
        failed = True
    if failed:
        sys.exit(1)
    print(f'OK: {len(chosen)} continuation(s)')


if __name__ == '__main__':
    main()
