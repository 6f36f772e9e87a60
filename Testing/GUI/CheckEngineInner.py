"""Run inside the GUI by EngineInnerStructure.xml: the one region shown is
the engine's dense inner metal (the paper's Fig. 17: its internal structure
without the outer block and the noise), judged against a value threshold
(>= 200 of 255) by F1 over the voxels away from the structure's border, as
docs/reproducing-the-paper.md measures it (the partial-volume voxels of the
border belong to the boundary regions), and the picture shows it. Writes GVE_GUI_CHECKS: "ok", or the problems."""
import os

import numpy
from paraview.simple import *
from vtkmodules.util.numpy_support import vtk_to_numpy

import graph_volume_explorer as gve

problems = []
h = FindSource("HistogramHierarchy1")
rows = gve.region_table(h)
shown = [r for r in rows if r["Visible"]]
if len(shown) != 1:
    problems.append("regions shown: %r (expected the inner metal alone)" % [r["RegionId"] for r in shown])
else:
    image = gve.fetch(h, gve.VOLUME_PORT)
    labels = vtk_to_numpy(image.GetPointData().GetArray("RegionId"))
    values = vtk_to_numpy(image.GetPointData().GetArray(gve.scalars_name(h)))
    nx, ny, nz = image.GetDimensions()
    mine = (labels == shown[0]["RegionId"]).reshape(nz, ny, nx)
    truth = (values >= 200).reshape(nz, ny, nx)
    # Away from the border: the voxel and its 6 neighbours agree on the truth.
    inside = numpy.zeros_like(truth)
    t = truth[1:-1, 1:-1, 1:-1]
    inside[1:-1, 1:-1, 1:-1] = (
        (truth[:-2, 1:-1, 1:-1] == t) & (truth[2:, 1:-1, 1:-1] == t) & (truth[1:-1, :-2, 1:-1] == t)
        & (truth[1:-1, 2:, 1:-1] == t) & (truth[1:-1, 1:-1, :-2] == t) & (truth[1:-1, 1:-1, 2:] == t))
    mine, truth = mine[inside], truth[inside]
    both = numpy.count_nonzero(mine & truth)
    f1 = 2.0 * both / max(1, numpy.count_nonzero(mine) + numpy.count_nonzero(truth))
    if f1 < 0.9:
        problems.append("the region shown (%d, mean %.0f) against values >= 200: F1 %.3f"
                        % (shown[0]["RegionId"], shown[0]["Mean"], f1))
views = GetViews()
SaveScreenshot(os.path.join(os.environ.get("GVE_GUI_DIR", "."), "engine-inner.png"), views[0])
with open(os.environ["GVE_GUI_CHECKS"], "w") as f:
    f.write("ok\n" if not problems else "\n".join(problems) + "\n")
