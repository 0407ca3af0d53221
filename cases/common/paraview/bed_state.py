# ParaView state (Python) of a coupled run: the view of validation/paper/fig06_07_12_pictures.py.
# The particles of one dump (VTK-particles/particles_<step>.vtk) as spheres of their radius
# coloured by C_m (f_spray[1]), over the gas voidage of the nearest written time (VTK/, foamToVTK)
# cut at mid-depth, grey (the bubbles light); an RFB solved in the rotating frame is turned back to
# the lab so that the spray cone points up, as in the paper's Figs. 6 and 7.
#
#   in ParaView: cd into a run folder (or set RFB_RUN=<run folder>), File > Load State > this file
#   headless:    xvfb-run -a pvbatch cases/common/paraview/bed_state.py RUN_DIR [OUT.png] [STEP]
#                (STEP: the dump's DEM step, default the last dump)
import json
import math
import os
import re
import sys

import paraview.simple as pv  # its filters are made at import: pv.Slice, pv.Glyph, ...


def coupling_value(run, key):
    """The first numeric entry `key` of the run's constant/couplingProperties, None when absent."""
    text = open(os.path.join(run, "constant", "couplingProperties")).read()
    text = re.sub(r"//[^\n]*", "", text)
    m = re.search(r"\b%s\s+([-+0-9.eE]+)\s*;" % re.escape(key), text)
    return float(m.group(1)) if m else None


def main(argv):
    run = os.path.abspath(argv[1] if len(argv) > 1 else os.environ.get("RFB_RUN", os.getcwd()))
    out = argv[2] if len(argv) > 2 else None
    dumps = sorted((int(m.group(1)), f) for f in os.listdir(os.path.join(run, "VTK-particles"))
                   for m in [re.fullmatch(r"particles_([0-9]+)\.vtk", f)] if m)
    if not dumps:
        raise SystemExit("bed_state.py: %s/VTK-particles holds no particles_<step>.vtk" % run)
    step = int(argv[3]) if len(argv) > 3 else dumps[-1][0]
    name = dict(dumps).get(step)
    if name is None:
        raise SystemExit("bed_state.py: no dump of step %d in %s/VTK-particles" % (step, run))
    dt = coupling_value(run, "demTimeStep")
    t = (step - dumps[0][0]) * dt  # time of the coupled run
    omega = coupling_value(run, "vesselOmega") or 0.0
    rotating = coupling_value(run, "labFrame") == 0.0
    # fix rotating/frame turns at omega about +y from the DEM clock's zero: back to the lab
    angle = math.degrees(omega * ((coupling_value(run, "clockOrigin") or 0.0) + t)) if rotating else 0.0
    view = pv.GetActiveViewOrCreate("RenderView")
    view.UseColorPaletteForBackground = 0  # ParaView 5.10+: else the palette's background wins
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 0

    particles = pv.LegacyVTKReader(FileNames=[os.path.join(run, "VTK-particles", name)])
    turned = pv.Transform(Input=particles)
    turned.Transform.Rotate = [0, angle, 0]
    spheres = pv.Glyph(Input=turned, GlyphType="Sphere")
    spheres.ScaleArray = ["POINTS", "radius"]
    spheres.ScaleFactor = 2.0  # the sphere glyph's radius is 0.5: diameter 2 r
    spheres.GlyphMode = "All Points"
    shown = pv.Show(spheres, view)
    pv.ColorBy(shown, ("POINTS", "f_spray[1]"))
    lut = pv.GetColorTransferFunction("f_spray1")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    shown.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    bar.Title = "C_m"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.WindowLocation = "Any Location"
    bar.Position = [0.84, 0.1]
    bar.ScalarBarLength = 0.4

    series = [f for f in os.listdir(os.path.join(run, "VTK")) if f.endswith(".vtm.series")]
    if series:
        files = json.load(open(os.path.join(run, "VTK", series[0])))["files"]
        nearest = min(files, key=lambda e: abs(float(e["time"]) - t))
        gas = pv.XMLMultiBlockDataReader(FileName=[os.path.join(run, "VTK", nearest["name"])])
        gas_turned = pv.Transform(Input=gas)
        gas_turned.Transform.Rotate = [0, angle, 0]
        gas_turned.Transform.Translate = [0, -0.01, 0]  # behind the particles, seen along -y
        cut = pv.Slice(Input=gas_turned)
        cut.SliceType = "Plane"
        cut.SliceType.Origin = [0, -0.01, 0]
        cut.SliceType.Normal = [0, 1, 0]
        cut_shown = pv.Show(cut, view)
        pv.ColorBy(cut_shown, ("CELLS", "voidage"))
        voidage = pv.GetColorTransferFunction("voidage")
        voidage.ApplyPreset("Grayscale", True)
        voidage.RescaleTransferFunction(0.0, 1.0)
        pv.HideScalarBarIfNotNeeded(voidage, view)

    view.CameraPosition = [0, 1, 0]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 0, 1]
    view.CameraParallelProjection = 1
    view.ResetCamera()
    view.CameraParallelScale = 0.068 if rotating or omega else view.CameraParallelScale
    pv.Render(view)
    if out:
        pv.SaveScreenshot(out, view, ImageResolution=[900, 800])
        print("bed_state.py: %s at step %d (t = %.4g s, turned %.1f deg) -> %s" % (run, step, t, angle, out))


main(sys.argv)
