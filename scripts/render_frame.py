"""One frame of a `rubsim animate` series as a PNG, rendered by ParaView without a display
(docs/animation.md). Run with ParaView's pvpython (Debian paraview, python3-paraview), under
xvfb-run where there is no display:

    xvfb-run -a -s "-screen 0 1024x768x24" pvpython scripts/render_frame.py OUT.xdmf --time T -o FRAME.png
        [--size W,H] [--view iso|axial] [--title TEXT]

The shaft, disks, ring and linkage as lines coloured by the rotor deflection (|u| per node, not
scaled), the contact force as an arrow at each contact point (its length [m] = force [N] x
--force-scale, default: the largest force drawn 0.1 of the shaft length), the time in a corner.
"""
import argparse

from paraview.simple import (Glyph, ColorBy, GetActiveViewOrCreate, GetColorTransferFunction,
                             GetScalarBar, Render, ResetCamera, SaveScreenshot, Show,
                             Text, XDMFReader)

p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
p.add_argument("xdmf")
p.add_argument("--time", type=float, required=True, help="time [s]; the nearest step is drawn")
p.add_argument("-o", "--output", required=True)
p.add_argument("--size", default="1000,700")
p.add_argument("--view", choices=("iso", "axial"), default="iso",
               help="iso: oblique from the side; axial: along the shaft axis")
p.add_argument("--force-scale", type=float, default=0.0, help="arrow length per newton [m/N]")
p.add_argument("--title", default="")
a = p.parse_args()
w, h = (int(v) for v in a.size.split(","))

reader = XDMFReader(FileNames=[a.xdmf])
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues)
t = min(times, key=lambda x: abs(x - a.time))
view = GetActiveViewOrCreate("RenderView")
view.ViewTime = t
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 1
view.ViewSize = [w, h]
shown = Show(reader, view)
shown.LineWidth = 2.5
shown.PointSize = 6
shown.AmbientColor = shown.DiffuseColor = [0.15, 0.15, 0.15]  # the blocks without deflection
ColorBy(shown, ("POINTS", "deflection [m]"))
lut = GetColorTransferFunction("deflection [m]")
lut.ApplyPreset("Viridis (matplotlib)", True)
shown.SetScalarBarVisibility(view, True)
bar = GetScalarBar(lut, view)
bar.TitleColor = bar.LabelColor = [0, 0, 0]

# The contact force: arrows on the blocks that carry "force [N]".
from paraview import servermanager as sm  # noqa: E402
reader.UpdatePipeline(t)
data = sm.Fetch(reader)
it = data.NewIterator()
it.InitTraversal()
span, fmax = 0.0, 0.0
while not it.IsDoneWithTraversal():
    b = it.GetCurrentDataObject()
    bounds = b.GetBounds()
    if b.GetNumberOfPoints():
        span = max(span, bounds[5] - bounds[4], bounds[1] - bounds[0])
    arr = b.GetPointData().GetArray("force [N]")
    if arr is not None:
        fmax = max(fmax, max(arr.GetMaxNorm(), 0.0))
    it.GoToNextItem()
scale = a.force_scale if a.force_scale > 0 else (0.1 * span / fmax if fmax > 0 else 0.0)
if scale > 0:
    arrows = Glyph(Input=reader, GlyphType="Arrow")
    arrows.OrientationArray = ["POINTS", "force [N]"]
    arrows.ScaleArray = ["POINTS", "force [N]"]
    arrows.ScaleFactor = scale
    arrows.GlyphMode = "All Points"
    g = Show(arrows, view)
    ColorBy(g, None)
    g.AmbientColor = g.DiffuseColor = [0.85, 0.1, 0.1]
label = Text(Text="%st = %.4f s" % ((a.title + ", ") if a.title else "", t))
lt = Show(label, view)
lt.Color = [0, 0, 0]
lt.FontSize = 14
lt.WindowLocation = "Upper Left Corner"
if a.view == "axial":
    view.CameraPosition = [0, 0, 2.0]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 1, 0]
else:
    view.CameraPosition = [0.9, -1.2, 0.9]
    view.CameraFocalPoint = [0, 0, 0.3]
    view.CameraViewUp = [0, 0, 1]
ResetCamera(view)
Render(view)
SaveScreenshot(a.output, view, ImageResolution=[w, h])
print("render_frame.py: t = %.6g s (of %d steps) -> %s" % (t, len(times), a.output))
