"""Grains as spheres of their own radius, coloured by speed (or any point array), in ParaView.

    pvpython scripts/paraview_grains.py RUN/grains.pvd [--color-by speed_m_s|latitude_deg|...]
                                        [--screenshot frame.png] [--time T]
    paraview --script=scripts/paraview_grains.py     (with REGOLITH_GRAINS=RUN/grains.pvd)

Reads a .pvd series or one .vtp (`regolith run`, or a lune run's grains.pvd / snapshots), adds
speed_m_s = |velocity_m_s|, draws a sphere glyph per grain scaled by radius_m (the sphere
source has radius 1/2, hence the factor 2) and colours it. With --screenshot it renders the last
time step (or --time) off-screen to a PNG and exits; in the GUI it leaves the pipeline to
explore. Needs ParaView's Python (pvpython, 5.10 or later); headless, run it under xvfb-run.
"""

import argparse
import os
import sys

from paraview import simple as pv


def build(path, color_by):
    reader = pv.OpenDataFile(path)
    if reader is None:
        raise SystemExit(f"paraview_grains: cannot read {path}")
    speed = pv.Calculator(Input=reader)
    speed.ResultArrayName = "speed_m_s"
    speed.Function = "mag(velocity_m_s)"
    glyph = pv.Glyph(Input=speed, GlyphType="Sphere")
    glyph.OrientationArray = ["POINTS", "No orientation array"]
    glyph.ScaleArray = ["POINTS", "radius_m"]
    glyph.ScaleFactor = 2.0
    glyph.GlyphMode = "All Points"
    glyph.GlyphType.ThetaResolution = 16
    glyph.GlyphType.PhiResolution = 12
    view = pv.GetActiveViewOrCreate("RenderView")
    display = pv.Show(glyph, view)
    pv.ColorBy(display, ("POINTS", color_by))
    display.SetScalarBarVisibility(view, True)
    camera = view.GetActiveCamera()
    camera.Elevation(-60.0)  # from the side and above, not straight down the z axis
    camera.Azimuth(30.0)
    view.ResetCamera()
    return reader, view, display


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("grains", nargs="?", default=os.environ.get("REGOLITH_GRAINS"),
                        help="grains.pvd or a grains .vtp")
    parser.add_argument("--color-by", default="speed_m_s")
    parser.add_argument("--screenshot", default=None, help="render one frame to this PNG")
    parser.add_argument("--time", type=float, default=None,
                        help="simulated time [s] (default: the last step)")
    args = parser.parse_args(argv)
    if not args.grains:
        parser.error("give the grains file (or set REGOLITH_GRAINS)")
    reader, view, display = build(args.grains, args.color_by)
    times = list(getattr(reader, "TimestepValues", []) or [])
    if times:
        view.ViewTime = args.time if args.time is not None else times[-1]
    display.RescaleTransferFunctionToDataRange(False, True)  # the shown time's range
    if args.screenshot:
        pv.SaveScreenshot(args.screenshot, view, ImageResolution=[1200, 800])
        print(args.screenshot)
    else:
        pv.Render(view)


if __name__ == "__main__":
    main(sys.argv[1:])
