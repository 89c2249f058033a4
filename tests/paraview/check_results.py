"""Checks a Shrike results file the way a user sees it: through ParaView's Exodus reader.

    xvfb-run -a pvpython tests/paraview/check_results.py RESULTS.e \
        --blocks left,right --points 2000 --min-steps 5 [--end-time 0.01] \
        [--point-vars DISPL,VEL] [--cell-vars DENSITY,PRESSURE] [--global-vars kinetic_energy]
        [--min-displacement 0.1]

Opens RESULTS.e with paraview.simple.ExodusIIReader and checks: the element block names, the
total number of points, the number of time steps (and the last time), that the displacement and
the other variables exist, and that with ApplyDisplacements on every block's bounds at the last
time differ from those at the first (the blocks moved), and optionally that the largest
displacement over all steps reaches --min-displacement. Exits 1 with a message per failed check.
"""

import argparse
import math
import os
import sys


def fail_usage(msg):
    print("check_results.py: " + msg, file=sys.stderr)
    sys.exit(2)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", help="the Exodus II results file (.e)")
    ap.add_argument("--blocks", required=True, help="comma-separated element block names, exactly")
    ap.add_argument("--points", type=int, required=True, help="total number of points (nodes)")
    ap.add_argument("--min-steps", type=int, default=2, help="least number of time steps")
    ap.add_argument("--end-time", type=float, default=None, help="the time of the last step")
    ap.add_argument("--point-vars", default="DISPL,VEL",
                    help="point variables that must exist (ParaView groups DISPLX/Y/Z as DISPL)")
    ap.add_argument("--cell-vars", default="DENSITY,PRESSURE", help="element variables that must exist")
    ap.add_argument("--global-vars", default="kinetic_energy,total_energy", help="global variables that must exist")
    ap.add_argument("--min-motion", type=float, default=1e-6,
                    help="least change of a block's bounds between the first and last time, "
                         "relative to its size")
    ap.add_argument("--min-displacement", type=float, default=0.0,
                    help="least largest |DISPL| over all time steps (absolute, mesh units)")
    a = ap.parse_args()

    if not os.path.isfile(a.results):
        fail_usage("no results file '%s'" % a.results)

    # Imported here so that `--help` and the file check work without a display.
    from paraview import servermanager
    from paraview.simple import ExodusIIReader
    from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet, vtkDataObjectTreeIterator

    errors = []

    def check(ok, msg):
        if not ok:
            errors.append(msg)
        return ok

    def as_list(s):
        return [x for x in (t.strip() for t in s.split(",")) if x]

    reader = ExodusIIReader(FileName=[a.results])
    reader.UpdatePipelineInformation()

    # Block names.
    blocks = list(reader.ElementBlocks.Available)
    want_blocks = as_list(a.blocks)
    blocks_ok = check(sorted(blocks) == sorted(want_blocks),
          "element blocks are %s, expected %s" % (blocks, want_blocks))

    # Variables. ParaView groups DISPLX, DISPLY, DISPLZ into the vector DISPL.
    def check_vars(kind, available, wanted):
        available = list(available)
        for v in wanted:
            check(v in available or (v + "X") in available,
                  "%s variable '%s' missing; the file has %s" % (kind, v, available))
    point_vars = list(reader.PointVariables.Available)
    check_vars("point", point_vars, as_list(a.point_vars))
    check_vars("element", reader.ElementVariables.Available, as_list(a.cell_vars))
    check_vars("global", reader.GlobalVariables.Available, as_list(a.global_vars))
    has_displ = check("DISPL" in point_vars or "DISPLX" in point_vars,
                      "no displacement variable DISPL (DISPLX, DISPLY, DISPLZ); point variables: %s"
                      % point_vars)

    # Time steps.
    times = list(reader.TimestepValues or [])
    check(len(times) >= a.min_steps, "%d time steps, expected at least %d" % (len(times), a.min_steps))
    check(all(t1 > t0 for t0, t1 in zip(times, times[1:])), "times do not increase: %s" % times)
    if a.end_time is not None and times:
        check(math.isclose(times[-1], a.end_time, rel_tol=1e-6, abs_tol=1e-12),
              "last time %.9g, expected %.9g" % (times[-1], a.end_time))

    reader.ElementBlocks = blocks
    reader.PointVariables = point_vars
    reader.ElementVariables = list(reader.ElementVariables.Available)
    reader.GlobalVariables = list(reader.GlobalVariables.Available)
    reader.ApplyDisplacements = 1
    reader.DisplacementMagnitude = 1.0

    def block_bounds(t):
        """{block name: (number of points, bounds)} at time t, displacements applied."""
        reader.UpdatePipeline(t)
        data = servermanager.Fetch(reader)
        out = {}
        it = vtkDataObjectTreeIterator()
        it.SetDataSet(data)
        it.VisitOnlyLeavesOn()
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            name = it.GetCurrentMetaData().Get(vtkCompositeDataSet.NAME())
            ds = it.GetCurrentDataObject()
            if ds is not None and ds.GetNumberOfPoints() > 0 and name in blocks:
                out[name] = (ds.GetNumberOfPoints(), ds.GetBounds())
            it.GoToNextItem()
        return out

    if times and blocks_ok:
        first, last = block_bounds(times[0]), block_bounds(times[-1])
        check(sorted(first) == sorted(blocks),
              "blocks with points at the first time: %s, expected %s" % (sorted(first), sorted(blocks)))
        total = sum(n for n, _ in first.values())
        check(total == a.points, "%d points in total, expected %d" % (total, a.points))
        total_last = sum(n for n, _ in last.values())
        check(total_last == total, "%d points at the last time, %d at the first" % (total_last, total))
        for name in blocks:
            if name not in first or name not in last:
                continue
            b0, b1 = first[name][1], last[name][1]
            size = max(b0[1] - b0[0], b0[3] - b0[2], b0[5] - b0[4], 1e-300)
            change = max(abs(x - y) for x, y in zip(b0, b1))
            check(all(math.isfinite(x) for x in b1), "block '%s': non-finite bounds %s at the last time" % (name, b1))
            check(not has_displ or change > a.min_motion * size,
                  "block '%s' did not move: bounds %s at t=%g and %s at t=%g (ApplyDisplacements on)"
                  % (name, b0, times[0], b1, times[-1]))
        # The largest displacement over the run (the blocks may come back by the last time).
        largest, when = 0.0, times[0]
        if has_displ:
            name = "DISPL" if "DISPL" in point_vars else "DISPLX"
            for t in times:
                reader.UpdatePipeline(t)
                arr = reader.PointData[name]
                d = arr.GetRange(-1)[1] if name == "DISPL" else max(abs(x) for x in arr.GetRange(0))
                if d > largest:
                    largest, when = d, t
            check(largest >= a.min_displacement,
                  "largest |%s| over the run is %g, expected at least %g" % (name, largest, a.min_displacement))
        print("%s: blocks %s, %d points, %d time steps (t = %g .. %g), largest displacement %g at t=%g"
              % (a.results, blocks, total, len(times), times[0], times[-1], largest, when))
        for name in blocks:
            if name in first and name in last:
                print("  %-10s x %9.4f .. %9.4f at t=%g -> %9.4f .. %9.4f at t=%g"
                      % (name, first[name][1][0], first[name][1][1], times[0],
                         last[name][1][0], last[name][1][1], times[-1]))

    if errors:
        for e in errors:
            print("check_results.py: FAIL: " + e, file=sys.stderr)
        sys.exit(1)
    print("check_results.py: PASS")


if __name__ == "__main__":
    main()
