"""pvbatch, offscreen: the volume in region colours and the coloured histogram
match their baselines; deleted regions vanish from the picture."""
import os

import numpy
from paraview.simple import *

import gve_testing as t

t.load_plugin(globals())
import graph_volume_explorer as gve

out = os.environ.get("GVE_TEST_OUTPUT", ".")
os.makedirs(out, exist_ok=True)

h = HistogramHierarchy(Input=OpenDataFile(t.data_file("engine_ct.mha")))
h.Operations = ["delete 0", "delete 7"]
h.UpdatePipeline()
view = CreateView("RenderView")
view.ViewSize = [400, 400]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
view.UseColorPaletteForBackground = 0
gve.show_regions(h, view, shade=True)
view.CameraPosition = [1, -1, 0.6]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 0, 1]
view.ResetCamera()
Render(view)
volume_png = os.path.join(out, "EngineRegions.png")
SaveScreenshot(volume_png, view)
t.compare_image(volume_png, "EngineRegions.png")

# The picture follows the state: with the metal deleted too, the orange
# body is gone (few orange pixels remain).
def orange_pixels(path):
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    rgb = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())[:, :3].astype(int)
    return int(numpy.count_nonzero((rgb[:, 0] > 120) & (rgb[:, 1] > 40) & (rgb[:, 1] < 140) & (rgb[:, 2] < 60)))


before = orange_pixels(volume_png)
h.Operations = ["delete 0", "delete 7", "delete 1"]
gve.show_regions(h, view, shade=True)
Render(view)
deleted_png = os.path.join(out, "EngineMetalDeleted.png")
SaveScreenshot(deleted_png, view)
after = orange_pixels(deleted_png)
t.check(before > 5000 and after < before / 10, "orange metal pixels: %d before, %d after delete" % (before, after))

histogram_png = os.path.join(out, "EngineHistogram.png")
h.Operations = ["delete 0", "delete 7"]
gve.save_histogram_png(h, histogram_png)
t.compare_image(histogram_png, "EngineHistogram.png", threshold=0.01)

t.finish()
