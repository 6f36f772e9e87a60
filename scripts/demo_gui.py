"""Started by scripts/demo.sh inside the ParaView GUI: opens the volume,
applies Histogram Hierarchy; the Histogram Explorer dock then shows the
cells and sets up the region rendering."""
import os

from paraview.simple import *

path = os.environ["GVE_DEMO_VOLUME"]
reader = DICOMReaderdirectory(FileName=path) if os.path.isdir(path) else OpenDataFile(path)
# Read first, so the filter's Scalars list offers the volume's arrays.
reader.UpdatePipeline()
hierarchy = HistogramHierarchy(Input=reader)
SetActiveSource(hierarchy)
Show(hierarchy)
view = GetActiveViewOrCreate("RenderView")
# A three-quarter front view. InVesalius projects store the head with y
# running down it and z from the back to the face; other volumes get the
# usual medical convention, z up.
if path.lower().endswith(".inv3"):
    view.CameraPosition, view.CameraViewUp = [0.6, -0.3, -1.0], [0.0, -1.0, 0.0]
else:
    view.CameraPosition, view.CameraViewUp = [0.6, -1.0, 0.35], [0.0, 0.0, 1.0]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.ResetCamera()
Render()
