#!/usr/bin/python3
"""Renders the debris case (input/verification/solid_to_sph_perforation.xml, issue 20 part 2):
the projectile, the plate's live elements and the debris particles (the SPH part's own SPHERE
block), each cut in half at y = 0 (seen from -y), the plate coloured by plastic strain and the
debris by speed, at a few times,
in one PNG. Run headless with ParaView's Python:

    xvfb-run -a pvpython scripts/debris_view.py out/solid_to_sph_perforation.e -o debris.png

Elements and particles are kept by STATUS = 0 (ParaView's Threshold): a converted element has
STATUS 3 and leaves the picture; the SPH block holds a dormant particle (STATUS 3, no mass) for
every element that has not converted, at its set-up place, and those are left out the same way.
"""
import argparse
import os
import sys

from paraview.simple import (ExodusIIReader, ExtractBlock, Threshold, Clip, Calculator, Show,
                             Render, GetActiveViewOrCreate, ColorBy, GetColorTransferFunction,
                             GetScalarBar, SaveScreenshot)

from sheet import assemble, render_frames, white_view


def keepLive(source):
    """The cells of `source` with STATUS = 0 (ParaView 5.10+ and the older Threshold API)."""
    t = Threshold(Input=source)
    t.Scalars = ["CELLS", "STATUS"]
    try:
        t.LowerThreshold, t.UpperThreshold = -0.5, 0.5
        t.ThresholdMethod = "Between"
    except AttributeError:
        t.ThresholdRange = [-0.5, 0.5]
    return t


def farHalf(source):
    """The half y > 0 of `source`, whole cells: seen from -y, the section through the crater."""
    c = Clip(Input=source)
    c.ClipType = "Plane"
    c.ClipType.Origin = [0, 0, 0]
    c.ClipType.Normal = [0, 1, 0]
    c.Invert = 0
    c.Crinkleclip = 1
    return c


def block(reader, name, index):
    b = ExtractBlock(Input=reader)
    try:
        b.Selectors = ["/Root/ElementBlocks/" + name]
    except AttributeError:
        b.BlockIndices = [index]
    return b


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results")
    ap.add_argument("-o", "--output", default="debris.png")
    ap.add_argument("--times", default="0.006,0.012,0.03")
    ap.add_argument("--speed-range", default="0,600", help="colour range of the speed (m/s)")
    args = ap.parse_args()
    if not os.path.exists(args.results):
        sys.exit("debris_view.py: no such results file: " + args.results)
    times = [float(t) for t in args.times.split(",")]
    reader = ExodusIIReader(FileName=[args.results])
    reader.ApplyDisplacements = 1
    reader.ElementVariables = ["STATUS", "PLASTIC_STRAIN"]
    reader.PointVariables = ["VEL"]
    reader.UpdatePipelineInformation()
    available = list(reader.TimestepValues)

    view = white_view(GetActiveViewOrCreate, [640, 560])
    projectile = Show(farHalf(block(reader, "projectile", 1)), view)
    projectile.DiffuseColor = projectile.AmbientColor = [0.45, 0.47, 0.52]
    projectile.ColorArrayName = ["POINTS", ""]
    # The plate's live elements, the half y > 0 (the crater in section).
    plate = Show(farHalf(keepLive(block(reader, "plate", 2))), view)
    ColorBy(plate, ("CELLS", "PLASTIC_STRAIN"))
    plut = GetColorTransferFunction("PLASTIC_STRAIN")
    plut.ApplyPreset("Reds", True)
    plut.InvertTransferFunction()
    plut.RescaleTransferFunction(0.0, 0.3)
    plate.SetScalarBarVisibility(view, True)
    pbar = GetScalarBar(plut, view)
    pbar.Title = "plate: plastic strain"
    pbar.WindowLocation = "Upper Left Corner"
    # The debris: active particles, coloured by speed.
    speed = Calculator(Input=farHalf(keepLive(block(reader, "debris", 3))))
    speed.ResultArrayName = "speed"
    speed.Function = "mag(VEL)"
    debris = Show(speed, view)
    debris.SetRepresentationType("Points")
    debris.PointSize = 4
    ColorBy(debris, ("POINTS", "speed"))
    dlut = GetColorTransferFunction("speed")
    dlut.ApplyPreset("Jet", True)
    lo, hi = (float(v) for v in args.speed_range.split(","))
    dlut.RescaleTransferFunction(lo, hi)
    debris.SetScalarBarVisibility(view, True)
    dbar = GetScalarBar(dlut, view)
    dbar.Title = "debris speed (m/s)"
    dbar.WindowLocation = "Upper Right Corner"
    for b in (pbar, dbar):
        b.ComponentTitle = ""
        b.TitleColor = b.LabelColor = [0.1, 0.1, 0.1]
        b.TitleFontSize = b.LabelFontSize = 12
    # Seen from -y, z up (the projectile flies down, along -z).
    view.CameraPosition = [0, -100, -4]
    view.CameraFocalPoint = [0, 0, -4]
    view.CameraViewUp = [0, 0, 1]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 13

    out_dir = os.path.dirname(os.path.abspath(args.output))
    frames = render_frames(view, available, times, out_dir, "debris", [640, 560], Render,
                           SaveScreenshot)
    assemble(frames, args.output,
             "Rigid projectile through an aluminium plate: failed elements become debris "
             "particles (section at y = 0)", 1, len(frames), (4.6 * len(frames), 4.4),
             "t = %.3f ms")
    print("debris view: " + args.output)


if __name__ == "__main__":
    main()
