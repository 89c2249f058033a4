#!/usr/bin/python3
"""Renders the kinogram of a fan bird-strike run: the bird and the blades near it at the paper's
nine times, in a 3 x 3 sheet, to one PNG. Run headless with ParaView's Python:

    xvfb-run -a pvpython scripts/kinogram.py out/fan/fan_birdstrike.e -o out/fan/kinogram.png

The bird's particles are coloured by pressure (GPa); the blades are drawn within 400 mm of the
bird's aim point (--aim, default 0, 600, 0), seen from outside the fan along -y (x, the flight
direction, to the right): grey, or coloured by an element field of the blades with a colour bar
(deformable blades: --blade-field PLASTIC_STRAIN --blade-range 0,0.05).
"""
import argparse
import os
import sys

from paraview.simple import (ExodusIIReader, ExtractBlock, Clip, Show, Hide, Render,
                             GetActiveViewOrCreate, ColorBy, GetColorTransferFunction,
                             GetScalarBar, SaveScreenshot, UpdatePipeline)

from sheet import assemble, render_frames, white_view


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results")
    ap.add_argument("-o", "--output", default="kinogram.png")
    ap.add_argument("--times", default="0.3,0.6,0.9,1.5,1.8,2.1,2.7,3.0,3.3")
    ap.add_argument("--bird", default="bird")
    ap.add_argument("--bird-label", default="SPH bird",
                    help="the bird in the sheet's title (a hex8 bird: 'Lagrangian bird')")
    ap.add_argument("--blades", default="fan_blades")
    ap.add_argument("--aim", default="0,600,0", help="the bird's aim point x,y,z (mm)")
    ap.add_argument("--blade-field", default="", help="element field colouring the blades")
    ap.add_argument("--blade-range", default="0,0.05", help="its colour range lo,hi")
    args = ap.parse_args()
    aim = [float(v) for v in args.aim.split(",")]
    if not os.path.exists(args.results):
        sys.exit("kinogram.py: no such results file: " + args.results)
    times = [float(t) for t in args.times.split(",")]

    reader = ExodusIIReader(FileName=[args.results])
    reader.ApplyDisplacements = 1
    reader.ElementVariables = ["PRESSURE"] + ([args.blade_field] if args.blade_field else [])
    reader.UpdatePipelineInformation()
    available = list(reader.TimestepValues)
    names = list(reader.GetProperty("ElementBlocks").Available) if hasattr(reader.GetProperty("ElementBlocks"), "Available") else []
    view = white_view(GetActiveViewOrCreate, [700, 560])

    bird = ExtractBlock(Input=reader)
    blades = ExtractBlock(Input=reader)
    try:
        bird.Selectors = ["/Root/ElementBlocks/" + args.bird]
        blades.Selectors = ["/Root/ElementBlocks/" + args.blades]
    except AttributeError:
        bird.BlockIndices = [1]
        blades.BlockIndices = [2]
    near = Clip(Input=blades)
    near.ClipType = "Sphere"
    near.ClipType.Center = aim
    near.ClipType.Radius = 400
    near.Invert = 1
    bd = Show(bird, view)
    bd.SetRepresentationType("Points")
    bd.PointSize = 3
    ColorBy(bd, ("CELLS", "PRESSURE"))
    lut = GetColorTransferFunction("PRESSURE")
    lut.ApplyPreset("Jet", True)
    lut.RescaleTransferFunction(0.0, 0.05)
    bd.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = "bird pressure (GPa)"
    bar.ComponentTitle = ""
    nd = Show(near, view)
    if args.blade_field:
        lo, hi = (float(v) for v in args.blade_range.split(","))
        ColorBy(nd, ("CELLS", args.blade_field))
        blut = GetColorTransferFunction(args.blade_field)
        blut.ApplyPreset("Reds", True)
        blut.InvertTransferFunction()  # white at 0
        blut.RescaleTransferFunction(lo, hi)
        nd.SetScalarBarVisibility(view, True)
        bbar = GetScalarBar(blut, view)
        bbar.Title = "blades: " + args.blade_field.lower().replace("_", " ")
        bbar.ComponentTitle = ""
        bbar.WindowLocation = "Upper Left Corner"
    else:
        nd.DiffuseColor = [0.55, 0.57, 0.62]
        nd.AmbientColor = [0.55, 0.57, 0.62]
        nd.ColorArrayName = ["POINTS", ""]
    for b in (bar,):
        b.WindowLocation = "Upper Right Corner"
    for b in [bar] + ([bbar] if args.blade_field else []):
        b.TitleColor = b.LabelColor = [0.1, 0.1, 0.1]
        b.TitleFontSize = b.LabelFontSize = 12

    view.CameraPosition = [100, aim[1] + 1800, aim[2]]
    view.CameraFocalPoint = [100, aim[1], aim[2]]
    view.CameraViewUp = [0, 0, -1]  # x (the flight) to the right
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 300

    out_dir = os.path.dirname(os.path.abspath(args.output))
    frames = render_frames(view, available, times, out_dir, "kinogram", [700, 560], Render,
                           SaveScreenshot)
    what = ("blades coloured by " + args.blade_field.lower().replace("_", " ") + " " + args.blade_range.replace(",", "-")) if args.blade_field else "nearby blades"
    assemble(frames, args.output,
             "Bird strike on a fan at 3500 rpm: " + args.bird_label + " (pressure 0-0.05 GPa) and "
             + what,
             3, 3, (12, 9.8))
    print("kinogram: " + args.output)


if __name__ == "__main__":
    main()
