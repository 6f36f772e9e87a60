"""Rendering and scripting helpers for the Graph Volume Explorer plugin.

Importable in pvpython and pvbatch once the plugin is loaded::

    from paraview.simple import *
    LoadDistributedPlugin('GraphVolumeExplorer', remote=False, ns=globals())
    import graph_volume_explorer as gve
"""

from paraview import simple, servermanager

VOLUME_PORT, HISTOGRAM_PORT, REGIONS_PORT, HIERARCHY_PORT = 0, 1, 2, 3


def fetch(hierarchy, port):
    """The whole output `port` of a Histogram Hierarchy on the client.

    Ports 1 to 3 are produced by rank 0 only, so the fetch asks rank 0 and
    works in serial, under MPI and against a pvserver."""
    hierarchy.UpdatePipeline()
    return servermanager.Fetch(hierarchy, 0, idx=port)


def region_table(hierarchy):
    """The current regions as a list of dicts (active rows of the Regions table)."""
    table = fetch(hierarchy, REGIONS_PORT)
    columns = {}
    for i in range(table.GetNumberOfColumns()):
        columns[table.GetColumnName(i)] = table.GetColumn(i)
    rows = []
    for r in range(table.GetNumberOfRows()):
        if not columns["Active"].GetValue(r):
            continue
        rows.append({
            "RegionId": columns["RegionId"].GetValue(r),
            "Visible": bool(columns["Visible"].GetValue(r)),
            "Color": tuple(columns["Color"].GetTuple3(r)),
            "Opacity": columns["Opacity"].GetValue(r),
            "VoxelCount": columns["VoxelCount"].GetValue(r),
            "MaxValue": tuple(columns["MaxValue"].GetTuple2(r)),
        })
    return rows


def operation_errors(hierarchy):
    """Messages for the operation lines the last update could not apply."""
    table = fetch(hierarchy, REGIONS_PORT)
    errors = table.GetFieldData().GetAbstractArray("OperationErrors")
    if errors is None:
        return []
    return [errors.GetValue(i) for i in range(errors.GetNumberOfValues())]


def voxel_size(hierarchy):
    """The largest voxel spacing of the Volume output (0 if unknown)."""
    info = hierarchy.GetDataInformation(VOLUME_PORT)
    bounds, extent = info.GetBounds(), info.GetExtent()
    sizes = [(bounds[2 * a + 1] - bounds[2 * a]) / (extent[2 * a + 1] - extent[2 * a])
             for a in range(3) if extent[2 * a + 1] > extent[2 * a]]
    return max(sizes) if sizes else 0.0


def show_regions(hierarchy, view=None, shade=False):
    """Shows the Volume output as a volume in region colours and opacities.

    The filter writes each voxel's region colour and opacity into the RGBA
    array RegionColor; rendering it directly (Map Scalars off) needs no
    transfer function, deleted regions are transparent, and nearest
    sampling keeps one region's colour from bleeding into another's.

    Shading follows the gradient of the RGBA opacity, which is zero inside
    a region: it gives crisp surfaces where opaque regions meet deleted
    ones, but turns translucent regions dark. It is therefore off by
    default (as in ParaView); turn it on for opaque views."""
    view = view or simple.GetActiveViewOrCreate("RenderView")
    display = simple.Show(hierarchy, view)
    display.SetRepresentationType("Volume")
    simple.ColorBy(display, ("POINTS", "RegionColor"))
    # RGBA rendered as it is: colours straight from the array, and the alpha
    # through an identity opacity function (0..255 -> 0..1) that must not
    # be rescaled to the data range.
    display.MapScalars = 0
    display.MultiComponentsMapping = 1
    lut = simple.GetColorTransferFunction("RegionColor")
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RescaleTransferFunction(0.0, 255.0)
    opacity = simple.GetOpacityTransferFunction("RegionColor")
    opacity.Points = [0.0, 0.0, 0.5, 0.0, 255.0, 1.0, 0.5, 0.0]
    display.InterpolationType = "Nearest"
    display.Shade = 1 if shade else 0
    # Shading follows the opacity gradient: inside a region it is zero, so
    # some ambient light keeps uniform regions from turning black.
    display.Ambient = 0.35
    display.Diffuse = 0.75
    display.Specular = 0.2
    spacing = voxel_size(hierarchy)
    if spacing > 0:
        # Opacity is per voxel: a region at opacity 1 is opaque one voxel deep.
        display.ScalarOpacityUnitDistance = spacing
    display.SetScalarBarVisibility(view, False)
    return display


def set_operations(hierarchy, lines):
    """Sets the Operations list as one traced change (as the GUI does), so a
    Python trace of an exploration replays it."""
    from paraview import smtrace
    item = smtrace.PropertiesModified(hierarchy) if smtrace.Trace.Output is not None else None
    hierarchy.Operations = list(lines)
    if item is not None:
        item.finalize()


def apply_operations(hierarchy, *lines):
    """Appends operation lines and updates; returns the errors of the new lines."""
    first_new = len(hierarchy.Operations) + 1
    set_operations(hierarchy, list(hierarchy.Operations) + list(lines))
    hierarchy.UpdatePipeline()
    # Each message starts "line N (...)", N counting from 1 over the whole list.
    return [e for e in operation_errors(hierarchy) if int(e.split()[1]) >= first_new]


def histogram_rgb(hierarchy):
    """The coloured histogram as an (ny, nx, 3) uint8 numpy array, row 0 at
    the top (highest second-axis value): each bin in its region's colour,
    stronger where log(count) is higher, deleted regions grey, empty bins
    white and a dark line where two regions meet, as in the paper's figures."""
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy
    image = fetch(hierarchy, HISTOGRAM_PORT)
    nx, ny, _ = image.GetDimensions()
    pd = image.GetPointData()
    count = vtk_to_numpy(pd.GetArray("Count")).reshape(ny, nx).astype(float)
    region = vtk_to_numpy(pd.GetArray("RegionId")).reshape(ny, nx)
    rgba = vtk_to_numpy(pd.GetArray("RegionColor")).reshape(ny, nx, 4).astype(float)
    shade = numpy.log1p(count)
    if shade.max() > 0:
        shade /= shade.max()
    # Sparse bins fade towards white, so stray voxels do not darken the cells.
    f = (0.3 + 0.7 * shade)[..., None]
    rgb = 255.0 * (1.0 - f) + rgba[..., :3] * f
    rgb[count == 0] = 255.0
    border = numpy.zeros(region.shape, dtype=bool)
    for axis in (0, 1):
        diff = numpy.diff(region, axis=axis) != 0
        both = (numpy.take(region, range(region.shape[axis] - 1), axis=axis) >= 0) & \
               (numpy.take(region, range(1, region.shape[axis]), axis=axis) >= 0)
        edge = diff & both
        if axis == 0:
            border[:-1, :] |= edge
        else:
            border[:, :-1] |= edge
    rgb[border] = 40.0
    return numpy.ascontiguousarray(rgb[::-1].clip(0, 255).astype(numpy.uint8))


def save_histogram_png(hierarchy, path, scale=2):
    """Writes histogram_rgb() as a PNG, each bin scale x scale pixels."""
    import numpy
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter
    rgb = histogram_rgb(hierarchy)
    rgb = numpy.repeat(numpy.repeat(rgb, scale, axis=0), scale, axis=1)[::-1]
    image = vtkImageData()
    image.SetDimensions(rgb.shape[1], rgb.shape[0], 1)
    colors = numpy_to_vtk(numpy.ascontiguousarray(rgb).reshape(-1, 3), deep=1)
    colors.SetName("rgb")
    image.GetPointData().SetScalars(colors)
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()
