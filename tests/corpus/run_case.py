#!/usr/bin/env python3
"""Runs one case of the bad-input corpus (tests/inputs/corpus) and checks that shrike fails
cleanly: the exit code the case states (default 1, input error), no signal, no timeout, no sign
of a crash or stack trace, and every `expect:` regex of the case found in the output.

run_case.py --shrike EXE --work DIR [--launcher "mpiexec -np 2"] CASE.xml [CASE.xml ...]
The case is copied into DIR (where make_meshes.py wrote meshes/*.e) and run from there.
"""
import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys

CRASH = re.compile(r"terminate called|[Ss]tack trace|[Bb]acktrace|Segmentation fault|Aborted|core dumped|"
                   r"AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|runtime error:|MPI_ABORT|MPI_Abort|"
                   r"Traceback \(most recent call last\)|internal error")


def directives(text, deck=False):
    if deck:  # an LS-DYNA keyword deck: "$ expect: REGEX" comment lines
        expect = re.findall(r"^\$ expect: (.*)$", text, re.M)
        m = re.search(r"^\$ exit: (\d+)$", text, re.M)
        return expect, int(m.group(1)) if m else 1, "check"
    expect = re.findall(r"<!-- expect: (.*?) -->", text)
    m = re.search(r"<!-- exit: (\d+) -->", text)
    mode = re.search(r"<!-- mode: (\w+) -->", text)
    return expect, int(m.group(1)) if m else 1, mode.group(1) if mode else "check"


def run(case, args):
    name = os.path.basename(case)
    text = open(case, "rb").read().decode("utf-8", "replace")
    deck = case.endswith(".k")
    expect, want, mode = directives(text, deck)
    problems = []
    if not expect:
        problems.append("the case states no expected message (<!-- expect: ... --> or $ expect:)")
    os.makedirs(args.work, exist_ok=True)
    if deck:
        # Run in place (its *INCLUDEs are relative to it), the import written under the work dir.
        out = os.path.join(args.work, name[:-2] + args.suffix)
        cmd = shlex.split(args.launcher) + [args.shrike, os.path.abspath(case), "--check", "--output", out]
    else:
        local = os.path.join(args.work, name[:-4] + args.suffix + ".xml")
        shutil.copyfile(case, local)
        cmd = shlex.split(args.launcher) + [args.shrike, local] + (["--check"] if mode == "check" else ["--quiet"])
    try:
        r = subprocess.run(cmd, cwd=args.work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           timeout=args.timeout)
        out, rc = r.stdout.decode("utf-8", "replace"), r.returncode
    except subprocess.TimeoutExpired as e:
        out, rc = (e.stdout or b"").decode("utf-8", "replace"), None
        problems.append(f"timed out after {args.timeout} s (a hang)")
    if rc is not None:
        if rc < 0 or rc > 128:
            problems.append(f"killed by a signal (exit {rc}): a crash")
        elif rc != want:
            problems.append(f"exit code {rc}, expected {want}")
    m = CRASH.search(out)
    if m:
        problems.append(f"the output shows a crash or an unhandled error: {m.group(0)!r}")
    for e in expect:
        if not re.search(e, out):
            problems.append(f"the output does not match {e!r}")
    status = "PASS" if not problems else "FAIL"
    print(f"{status} {name}: exit {rc}")
    print("  command: " + " ".join(cmd))
    print("  " + "\n  ".join(out.rstrip().splitlines()[-12:]))
    for p in problems:
        print(f"  FAIL: {p}")
    return not problems


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--shrike", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--launcher", default="")
    ap.add_argument("--timeout", type=float, default=120)
    ap.add_argument("--suffix", default="", help="added to the copy's name (runs of one case at once)")
    ap.add_argument("cases", nargs="+")
    args = ap.parse_args()
    failed = [c for c in args.cases if not run(c, args)]
    if len(args.cases) > 1:
        print(f"{len(args.cases) - len(failed)} of {len(args.cases)} cases pass")
        for c in failed:
            print(f"  failed: {os.path.basename(c)}")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
