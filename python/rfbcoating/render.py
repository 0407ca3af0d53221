"""Headless pictures of a coupled run from its VTK outputs, with Debian's VTK:
the particles of a LIGGGHTS dump (VTK-particles/particles_<step>.vtk, `dump custom/vtk`) as
spheres of their own radius coloured by C_m (f_spray[1]), over the gas voidage of the nearest
written time (VTK/<case>_<index>.vtm of foamToVTK, its internal mesh) in grey, so that the
bubbles (eps > 0.8, the paper's Ergun / Wen-Yu switch) show as light cells.

VTK is taken as `vtkmodules`, which both Debian packages that carry VTK for Python ship:
python3-paraview (ParaView 5.11's VTK, what `RFB_VALIDATION=1 scripts/setup.sh` installs) and
python3-vtk9. The two conflict (each owns vtkmodules), and only the first runs pvbatch with
`paraview.simple`, which the state file's test needs, so the pictures must not need the second.

VTK needs an X display for its OpenGL context; on a machine without one run the caller under
`xvfb-run -a` (Debian's xvfb). `in_virtual_display(argv)` re-runs the current script that way.

The RFB is solved in the rotating frame: `frame_angle` turns the frame's coordinates back to
the lab (fix rotating/frame turns at omega about +y from the DEM clock's zero), so the spray cone
stays at the top as in the paper's figures."""
import json
import math
import os
import shutil
import sys


class RenderError(Exception):
    """A picture that cannot be made; the message names the file or the package."""


class RendererMissing(RenderError):
    """This machine lacks a package the pictures need (VTK, xvfb): the message names it. Callers
    may skip rather than fail (ctest's skip code 77); `RFB_VALIDATION=1 scripts/setup.sh` installs
    the packages."""


def in_virtual_display(argv):
    """Re-run this script under xvfb-run when there is no X display (returns only when there is one)."""
    if os.environ.get("DISPLAY") or os.environ.get("RFB_IN_XVFB"):
        return
    xvfb = shutil.which("xvfb-run")
    if not xvfb:
        raise RendererMissing("no X display and no xvfb-run: apt-get install xvfb (VTK renders through X), "
                              "or RFB_VALIDATION=1 scripts/setup.sh")
    env = dict(os.environ, RFB_IN_XVFB="1")
    os.execve(xvfb, [xvfb, "-a", "-s", "-screen 0 1600x1200x24", sys.executable] + argv, env)


def require_vtk():
    """Raises RendererMissing when VTK for Python is not installed."""
    _vtk()


def _vtk():
    try:
        import vtkmodules.all as vtk
        return vtk
    except ImportError:
        raise RendererMissing("VTK for Python is missing: apt-get install python3-paraview (or python3-vtk9), "
                              "or RFB_VALIDATION=1 scripts/setup.sh") from None


def read_particles(path):
    """The polydata of a LIGGGHTS custom/vtk dump (legacy format)."""
    vtk = _vtk()
    if not os.path.isfile(path):
        raise RenderError("%s: no such particle dump" % path)
    reader = vtk.vtkPolyDataReader()
    reader.SetFileName(path)
    reader.ReadAllFieldsOn()
    reader.Update()
    data = reader.GetOutput()
    if data.GetNumberOfPoints() == 0:
        raise RenderError("%s: no particles read" % path)
    for name in ("radius", "f_spray[1]"):
        if not data.GetPointData().GetArray(name):
            raise RenderError("%s: no point array %r (the dump must hold radius and f_spray[1])" % (path, name))
    return data


def gas_times(vtk_dir):
    """[(time, .vtm file)] of foamToVTK's series in vtk_dir."""
    series = [f for f in os.listdir(vtk_dir) if f.endswith(".vtm.series")] if os.path.isdir(vtk_dir) else []
    if not series:
        raise RenderError("%s: no foamToVTK series (*.vtm.series): run foamToVTK on the case" % vtk_dir)
    with open(os.path.join(vtk_dir, series[0])) as f:
        files = json.load(f)["files"]
    return [(float(e["time"]), os.path.join(vtk_dir, e["name"])) for e in files]


def read_gas(vtm):
    """The internal mesh of a foamToVTK multiblock (cell field voidage)."""
    vtk = _vtk()
    reader = vtk.vtkXMLMultiBlockDataReader()
    reader.SetFileName(vtm)
    reader.Update()
    blocks = reader.GetOutput()
    it = blocks.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        block = it.GetCurrentDataObject()
        name = it.GetCurrentMetaData().Get(vtk.vtkCompositeDataSet.NAME()) if it.HasCurrentMetaData() else ""
        if name == "internal" or (block.GetNumberOfCells() > 0 and block.GetCellData().GetArray("voidage")
                                  and block.IsA("vtkUnstructuredGrid")):
            if not block.GetCellData().GetArray("voidage"):
                raise RenderError("%s: the internal mesh holds no voidage field" % vtm)
            return block
        it.GoToNextItem()
    raise RenderError("%s: no internal mesh block" % vtm)


def _lut(vtk, vmax, grey=False):
    lut = vtk.vtkLookupTable()
    lut.SetNumberOfTableValues(256)
    lut.SetTableRange(0.0, vmax)
    for k in range(256):
        s = k / 255.0
        if grey:  # voidage: dense bed dark, bubbles and freeboard light
            g = 0.15 + 0.8 * s * s
            lut.SetTableValue(k, g, g, min(1.0, g + 0.05), 1.0)
        else:  # viridis, 5 anchors interpolated
            anchors = [(0.267, 0.005, 0.329), (0.229, 0.322, 0.546), (0.128, 0.567, 0.551),
                       (0.369, 0.789, 0.383), (0.993, 0.906, 0.144)]
            x = s * (len(anchors) - 1)
            i = min(int(x), len(anchors) - 2)
            f = x - i
            lut.SetTableValue(k, *[anchors[i][c] + f * (anchors[i + 1][c] - anchors[i][c]) for c in range(3)], 1.0)
    lut.Build()
    return lut


def _turned(vtk, source, angle_deg):
    transform = vtk.vtkTransform()
    transform.RotateY(angle_deg)
    f = vtk.vtkTransformFilter()
    f.SetTransform(transform)
    f.SetInputData(source)
    f.Update()
    return f.GetOutput()


def render(out_png, particles, cm_max, gas=None, angle_deg=0.0, view="front", title="", size=(900, 800),
           cone=None, circles=(), focus=(0.0, 0.0, 0.0), half_height=0.068):
    """Write out_png: particles (polydata) as spheres coloured by f_spray[1] in [0, cm_max], over the
    gas voidage (unstructured grid, optional) cut at the mid-plane y = 0, both turned by angle_deg
    about +y; view 'front' looks along -y (the vessel's axis, z up), 'oblique' from above the side.
    cone: (height, half-angle in rad), apex at the origin pointing +z, drawn as two red lines;
    circles: radii of outlines about the y axis (vessel wall, filter); the front view shows
    half_height m above and below `focus`."""
    vtk = _vtk()
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(1, 1, 1)
    parts = _turned(vtk, particles, angle_deg)
    parts.GetPointData().SetActiveScalars("radius")
    sphere = vtk.vtkSphereSource()
    sphere.SetRadius(1.0)
    sphere.SetThetaResolution(10)
    sphere.SetPhiResolution(8)
    glyph = vtk.vtkGlyph3D()
    glyph.SetInputData(parts)
    glyph.SetSourceConnection(sphere.GetOutputPort())
    glyph.SetScaleModeToScaleByScalar()
    glyph.SetScaleFactor(1.0)
    glyph.SetColorModeToColorByScalar()
    glyph.SetInputArrayToProcess(0, 0, 0, 0, "radius")  # scale
    glyph.SetInputArrayToProcess(3, 0, 0, 0, "f_spray[1]")  # colour
    glyph.Update()
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(glyph.GetOutputPort())
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray("f_spray[1]")
    mapper.SetLookupTable(_lut(vtk, cm_max))
    mapper.SetScalarRange(0.0, cm_max)
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    renderer.AddActor(actor)
    if gas is not None:
        turned = _turned(vtk, gas, angle_deg)
        plane = vtk.vtkPlane()
        plane.SetOrigin(0, 0, 0)
        plane.SetNormal(0, 1, 0)
        cut = vtk.vtkCutter()
        cut.SetInputData(turned)
        cut.SetCutFunction(plane)
        cut.Update()
        gmapper = vtk.vtkPolyDataMapper()
        gmapper.SetInputConnection(cut.GetOutputPort())
        gmapper.SetScalarModeToUseCellFieldData()
        gmapper.SelectColorArray("voidage")
        gmapper.SetLookupTable(_lut(vtk, 1.0, grey=True))
        gmapper.SetScalarRange(0.0, 1.0)
        gactor = vtk.vtkActor()
        gactor.SetMapper(gmapper)
        gactor.SetPosition(0, -0.01, 0)  # behind the particles as seen along -y
        renderer.AddActor(gactor)
    lines = vtk.vtkAppendPolyData()
    for r in circles:
        c = vtk.vtkRegularPolygonSource()
        c.SetNumberOfSides(120)
        c.SetRadius(r)
        c.SetNormal(0, 1, 0)
        c.GeneratePolygonOff()
        c.SetCenter(0, 0.02, 0)
        lines.AddInputConnection(c.GetOutputPort())
    if cone:
        h, half = cone
        for sign in (-1, 1):
            seg = vtk.vtkLineSource()
            seg.SetPoint1(0, 0.02, 0)
            seg.SetPoint2(sign * h * math.tan(half), 0.02, h)
            lines.AddInputConnection(seg.GetOutputPort())
    if circles or cone:
        lmapper = vtk.vtkPolyDataMapper()
        lmapper.SetInputConnection(lines.GetOutputPort())
        lactor = vtk.vtkActor()
        lactor.SetMapper(lmapper)
        lactor.GetProperty().SetColor(0.8, 0.1, 0.1)
        lactor.GetProperty().SetLineWidth(2)
        renderer.AddActor(lactor)
    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(mapper.GetLookupTable())
    bar.SetTitle("C_m")
    bar.SetNumberOfLabels(3)
    bar.GetTitleTextProperty().SetColor(0, 0, 0)
    bar.GetLabelTextProperty().SetColor(0, 0, 0)
    bar.SetWidth(0.08)
    bar.SetHeight(0.4)
    bar.UnconstrainedFontSizeOn()
    bar.GetTitleTextProperty().SetFontSize(16)
    bar.GetLabelTextProperty().SetFontSize(12)
    renderer.AddActor2D(bar)
    if title:
        text = vtk.vtkTextActor()
        text.SetInput(title)
        text.GetTextProperty().SetColor(0, 0, 0)
        text.GetTextProperty().SetFontSize(18)
        text.SetPosition(10, size[1] - 30)
        renderer.AddActor2D(text)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(*focus)
    if view == "front":
        camera.SetPosition(focus[0], focus[1] + 1, focus[2])
        camera.SetViewUp(0, 0, 1)
        camera.ParallelProjectionOn()
    else:
        camera.SetPosition(focus[0] + 0.6, focus[1] + 0.9, focus[2] + 0.45)
        camera.SetViewUp(0, 0, 1)
    renderer.ResetCamera()  # the distance and clipping range for all actors; it moves the focal point
    if view == "front":
        camera.SetFocalPoint(*focus)
        camera.SetPosition(focus[0], focus[1] + 1, focus[2])
        renderer.ResetCameraClippingRange()
        camera.SetParallelScale(half_height)
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    window.SetSize(*size)
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(out_png + ".tmp.png")
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    os.replace(out_png + ".tmp.png", out_png)
