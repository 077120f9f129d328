"""Run by ParaView's pvpython (Debian paraview, python3-paraview) for test_animate_paraview.py:
opens an XDMF file of `rubsim animate` with ParaView's XDMF Reader, writes for the time steps
asked the points and point arrays of every block (numpy .npz, keys "<step>/<block>/points" and
"<step>/<block>/<array>", plus "times"), and renders the last step asked offscreen to a PNG.

    pvpython --force-offscreen-rendering pv_dump.py FILE.xdmf OUT.npz OUT.png STEP[,STEP...]
"""
import sys

import numpy as np
from paraview import servermanager as sm
from paraview.simple import (GetActiveViewOrCreate, Render, ResetCamera, SaveScreenshot, Show,
                             XDMFReader)
from vtkmodules.numpy_interface import dataset_adapter as dsa

xdmf, out_npz, out_png, steps = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
reader = XDMFReader(FileNames=[xdmf])
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues)
arrays = {"times": np.array(times)}
for step in (int(s) for s in steps.split(",")):
    reader.UpdatePipeline(times[step])
    data = sm.Fetch(reader)
    it = data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        block = dsa.WrapDataObject(it.GetCurrentDataObject())
        name = it.GetCurrentMetaData().Get(data.NAME())
        key = "%d/%s/" % (step, name)
        arrays[key + "points"] = np.asarray(block.Points)
        for a in block.PointData.keys():
            arrays[key + a] = np.asarray(block.PointData[a])
        it.GoToNextItem()
np.savez(out_npz, **arrays)
view = GetActiveViewOrCreate("RenderView")
view.ViewTime = times[step]
Show(reader, view)
view.CameraPosition = [0.3, -0.6, 0.4]
view.CameraViewUp = [0, 0, 1]
ResetCamera(view)
Render(view)
SaveScreenshot(out_png, view, ImageResolution=[400, 300])
print("pv_dump.py: %d time steps, wrote %s and %s" % (len(times), out_npz, out_png))
