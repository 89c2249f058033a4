#!/usr/bin/python3
"""Weak-scaling efficiency of the SPH step from 1 to 2 ranks, on this machine's two cores.

usage: scripts/parallel_efficiency.py [BUILD_DIR] [--rounds K] [--steps S] [--cube] [N ...]
  N          particles per rank (default 10648 50653: 22^3 and 37^3);
  --rounds K interleaved rounds (default 3); --steps S steps per run (default 200);
  --cube     the 2-rank problem is one cube of 2 N particles (RCB cuts it across the impact,
             so the ranks' work drifts apart and the re-balancing is part of the measure)
             instead of two copies of the N cube side by side (`shrike-bench --weak`).

Each round runs, for each N,
  1. two independent 1-rank `shrike-bench` runs at once (one per core: both cores busy, as in
     the 2-rank run), and
  2. one 2-rank run with N particles per rank,
and reports the 2-rank rate per rank against
  - the slower of the two concurrent 1-rank runs (a 2-rank job moves at its slower rank's
    pace, so this is the loss that is Shrike's: halo, migration, reductions, imbalance), and
  - their mean (the machine's capacity: where the two cores differ, as on this VM, this also
    counts the hardware's imbalance).
The figures go into docs/performance.md.
"""
import os
import re
import statistics
import subprocess
import sys

LINE = re.compile(r"^\s*(\d+)\s+(\d+)\s+(\d+)\s+([0-9.e+]+)\s")


def rate(output):
    for line in output.splitlines():
        m = LINE.match(line)
        if m:
            return float(m.group(4))
    raise RuntimeError("no result line in:\n" + output)


def main(argv):
    build, rounds, steps, cube, sizes = "build", 3, 200, False, []
    args = iter(argv)
    for a in args:
        if a == "--rounds":
            rounds = int(next(args))
        elif a == "--steps":
            steps = int(next(args))
        elif a == "--cube":
            cube = True
        elif a.isdigit():
            sizes.append(int(a))
        else:
            build = a
    sizes = sizes or [10648, 50653]
    bench = os.path.join(build, "apps", "shrike-bench")
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    mpirun = ["mpirun", "--oversubscribe", "-np", "2"]
    rows = {n: [] for n in sizes}
    for k in range(rounds):
        for n in sizes:
            one = [bench, "--particles", str(n), "--steps", str(steps)]
            # Separate scratch directories: the two runs write their inputs and results.
            runs = []
            for c in range(2):
                tmp = f"/tmp/shrike-efficiency-{c}"
                os.makedirs(tmp, exist_ok=True)
                runs.append(subprocess.Popen(one, stdout=subprocess.PIPE, text=True,
                                             env=dict(env, TMPDIR=tmp)))
            solo = sorted(rate(p.communicate()[0]) for p in runs)
            two = [bench, "--particles", str(2 * n if cube else n), "--steps", str(steps)]
            if not cube:
                two.append("--weak")
            out = subprocess.run(mpirun + two, stdout=subprocess.PIPE, text=True, env=env,
                                 check=True).stdout
            per = rate(out) / 2
            eff_slow, eff_mean = per / solo[0], per / statistics.mean(solo)
            rows[n].append((solo, per, eff_slow, eff_mean))
            rb = sum(1 for line in out.splitlines() if line.startswith("rebalance"))
            print(f"round {k + 1}, {n} per rank: 1 rank {solo[0]:.3e} / {solo[1]:.3e}, "
                  f"2 ranks {per:.3e} per rank ({rb} re-balances): "
                  f"{100 * eff_slow:.1f} % of the slower core, {100 * eff_mean:.1f} % of the mean",
                  flush=True)
    print(f"\n{'per rank':>9} {'vs slower core':>22} {'vs mean of the cores':>22}")
    for n in sizes:
        slow = [100 * r[2] for r in rows[n]]
        mean = [100 * r[3] for r in rows[n]]
        print(f"{n:>9} {min(slow):6.1f} - {max(slow):5.1f} (med {statistics.median(slow):5.1f})"
              f" {min(mean):6.1f} - {max(mean):5.1f} (med {statistics.median(mean):5.1f})")


if __name__ == "__main__":
    main(sys.argv[1:])
