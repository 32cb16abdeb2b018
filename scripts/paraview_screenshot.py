# SPDX-License-Identifier: MIT
"""A picture of one frame of a `capillary repose --out DIR` run, made by ParaView's Python from
DIR/run.pvd, the way a user would view it in ParaView: the beads as spheres (Glyph, scaled by
radius), the liquid bridges as tubes coloured by their force, the cylinder and the base as
translucent surfaces.

Usage (Debian: apt-get install paraview, which gives pvpython):
    pvpython --force-offscreen-rendering scripts/paraview_screenshot.py DIR OUT.png [TIME]
TIME: the simulated time of the frame to draw [s] (default: the last frame).
"""
import sys

from paraview.simple import (  # noqa: E402 (pvpython's module)
    ColorBy, ExtractBlock, GetActiveViewOrCreate, GetAnimationScene, GetColorTransferFunction,
    Glyph, PVDReader, Render, SaveScreenshot, Show, Tube, UpdatePipeline)


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    run_dir, png = argv[1], argv[2]
    reader = PVDReader(FileName=run_dir + "/run.pvd")
    times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
    t = float(argv[3]) if len(argv) > 3 else times[-1]
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = t
    UpdatePipeline(time=t, proxy=reader)
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [1200, 900]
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
    beads.ScaleFactor = 2.0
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

    walls = block(2)
    d = Show(walls, view)
    ColorBy(d, None)
    d.DiffuseColor = [0.55, 0.65, 0.80]
    d.Opacity = 0.25

    view.CameraPosition = [0.0, -0.16, 0.06]
    view.CameraFocalPoint = [0.0, 0.0, 0.008]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 22
    Render(view)
    SaveScreenshot(png, view, ImageResolution=[1200, 900])
    print(f"{png}: t = {t} s of {len(times)} frames")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
