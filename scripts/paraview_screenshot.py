# SPDX-License-Identifier: MIT
"""A picture of one frame of a `capillary repose --out DIR` run, made by ParaView's Python from
DIR/run.pvd, the way a user would view it in ParaView: the beads as spheres (Glyph, scaled by
radius; drawn at half their size so that the bridges between touching beads show), the liquid
bridges as tubes coloured by their force, the cylinder and the base as translucent surfaces.

Usage (Debian: apt-get install paraview, which gives pvpython; it renders through X, so on a
headless machine start a virtual one, apt-get install xvfb):
    Xvfb :77 -screen 0 1280x1024x24 &
    DISPLAY=:77 pvpython scripts/paraview_screenshot.py DIR OUT.png [TIME]
TIME: the simulated time of the frame to draw [s] (default: the last frame).
"""
import os
import sys

from paraview.simple import (  # noqa: E402 (pvpython's module)
    ColorBy, ExtractBlock, GetActiveViewOrCreate, GetAnimationScene, GetColorTransferFunction, GetScalarBar,
    Glyph, PVDReader, Render, SaveScreenshot, Show, Tube, UpdatePipeline)


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    run_dir, png = argv[1], os.path.abspath(argv[2])  # SaveScreenshot wants an absolute path
    reader = PVDReader(FileName=run_dir + "/run.pvd")
    times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
    t = float(argv[3]) if len(argv) > 3 else times[-1]
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = t
    UpdatePipeline(time=t, proxy=reader)
    view = GetActiveViewOrCreate("RenderView")
    view.Background = [1, 1, 1]
    try:  # ParaView >= 5.10 has a palette that would override Background
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.OrientationAxesVisibility = 0

    # parts of the collection: 0 particles, 1 bridges, 2 walls (io/vtk_xml.hpp)
    def block(index):
        b = ExtractBlock(Input=reader)
        try:
            b.Selectors = [f"/Root/Block{index}"]  # ParaView >= 5.10
        except AttributeError:
            b.BlockIndices = [index + 1]
        return b

    beads = Glyph(Input=block(0), GlyphType="Sphere")
    beads.ScaleArray = ["POINTS", "radius"]
    beads.ScaleFactor = 1.0  # diameter = radius: half size (2.0 is true size)
    beads.GlyphMode = "All Points"
    beads.GlyphType.ThetaResolution = 16
    beads.GlyphType.PhiResolution = 12
    d = Show(beads, view)
    ColorBy(d, None)
    d.DiffuseColor = [0.80, 0.72, 0.55]

    tubes = Tube(Input=block(1))
    tubes.Radius = 0.00012
    tubes.NumberofSides = 8
    d = Show(tubes, view)
    ColorBy(d, ("CELLS", "force_N"))
    lut = GetColorTransferFunction("force_N")
    lut.ApplyPreset("Blue Orange (divergent)", True)
    d.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = "bridge force [N]"
    bar.ComponentTitle = ""
    bar.WindowLocation = "Any Location"
    bar.Position = [0.78, 0.55]
    bar.ScalarBarLength = 0.35
    bar.ScalarBarThickness = 8
    bar.TitleFontSize = 7
    bar.LabelFontSize = 6
    bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]

    walls = block(2)
    d = Show(walls, view)
    ColorBy(d, None)
    d.DiffuseColor = [0.55, 0.65, 0.80]
    d.Opacity = 0.25

    Render(view)  # the first render resets the camera: place it afterwards
    view.CameraPosition = [0.0, -0.065, 0.045]
    view.CameraFocalPoint = [0.0, 0.0, 0.004]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30
    Render(view)
    SaveScreenshot(png, view, ImageResolution=[1000, 750])
    print(f"{png}: t = {t} s of {len(times)} frames")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
