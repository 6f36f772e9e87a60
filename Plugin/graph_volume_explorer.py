"""Rendering and scripting helpers for the Graph Volume Explorer plugin.

Importable in pvpython and pvbatch once the plugin is loaded::

    from paraview.simple import *
    LoadDistributedPlugin('GraphVolumeExplorer', remote=False, ns=globals())
    import graph_volume_explorer as gve
"""

import math
import os

from paraview import simple, servermanager

VOLUME_PORT, HISTOGRAM_PORT, REGIONS_PORT, HIERARCHY_PORT = 0, 1, 2, 3


def fetch(hierarchy, port):
    """The whole output `port` of a Histogram Hierarchy on the client.

    Ports 1 to 3 are produced by rank 0 only, so the fetch asks rank 0. The
    volume (port 0) is in pieces under MPI (pvbatch under mpiexec, a
    pvserver of several ranks): each rank's piece is fetched and placed by
    its extent into one image of the whole extent (pieces share their
    border planes, which hold the same labels), so the result is the one
    process's in serial, under MPI and against a pvserver. It is the output
    at the time the views show (the time keeper's), as for a time series."""
    hierarchy.UpdatePipeline(simple.GetTimeKeeper().Time)
    if port != VOLUME_PORT:
        return _snapshot(servermanager.Fetch(hierarchy, 0, idx=port))
    return fetch_image(hierarchy, port)


def _snapshot(data):
    """A copy the caller owns. In a built-in session ParaView's Fetch hands
    back the pipeline's own arrays, which the filter rewrites in place at
    the next operation (an earlier fetch then silently held the new labels,
    and after a re-analysis a numpy view of it read freed memory)."""
    if data is None or servermanager.ActiveConnection.IsRemote():
        return data  # already a copy sent over the connection
    copy = data.NewInstance()
    copy.DeepCopy(data)
    return copy


def fetch_image(proxy, port=0):
    """The whole image output `port` of any pipeline proxy (a reader, the
    filter) on the client: under MPI each rank's piece placed by its extent
    (ParaView's own Fetch returns one rank's piece, or merges pieces into
    an unstructured grid)."""
    proxy.UpdatePipeline(simple.GetTimeKeeper().Time)
    ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
    if ranks < 2:
        return _snapshot(servermanager.Fetch(proxy, 0, idx=port))
    pieces = [servermanager.Fetch(proxy, rank, idx=port) for rank in range(ranks)]
    pieces = [p for p in pieces if p.GetNumberOfPoints() > 0]
    if len(pieces) < 2:
        return _snapshot(pieces[0] if pieces else servermanager.Fetch(proxy, 0, idx=port))
    return _assemble(pieces)


def _assemble(pieces):
    """One image of the pieces' union extent with their point arrays."""
    import numpy
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkImageData

    extents = [p.GetExtent() for p in pieces]
    extent = []
    for a in range(3):
        extent += [min(e[2 * a] for e in extents), max(e[2 * a + 1] for e in extents)]
    image = vtkImageData()
    image.SetExtent(extent)
    image.SetOrigin(pieces[0].GetOrigin())
    image.SetSpacing(pieces[0].GetSpacing())
    shape = (extent[5] - extent[4] + 1, extent[3] - extent[2] + 1, extent[1] - extent[0] + 1)
    first = pieces[0].GetPointData()
    for i in range(first.GetNumberOfArrays()):
        name = first.GetArrayName(i)
        if not name or any(p.GetPointData().GetArray(name) is None for p in pieces):
            continue
        sample = vtk_to_numpy(first.GetArray(name))
        components = first.GetArray(name).GetNumberOfComponents()
        values = numpy.zeros(shape + ((components,) if components > 1 else ()), sample.dtype)
        for p in pieces:
            e = p.GetExtent()
            block = vtk_to_numpy(p.GetPointData().GetArray(name)).reshape(
                (e[5] - e[4] + 1, e[3] - e[2] + 1, e[1] - e[0] + 1) + ((components,) if components > 1 else ()))
            values[e[4] - extent[4]:e[5] - extent[4] + 1, e[2] - extent[2]:e[3] - extent[2] + 1,
                   e[0] - extent[0]:e[1] - extent[0] + 1] = block
        array = numpy_to_vtk(values.reshape(-1, components) if components > 1 else values.ravel(), deep=True,
                             array_type=first.GetArray(name).GetDataType())
        array.SetName(name)
        image.GetPointData().AddArray(array)
    if first.GetScalars() is not None and first.GetScalars().GetName():
        image.GetPointData().SetActiveScalars(first.GetScalars().GetName())
    for i in range(pieces[0].GetFieldData().GetNumberOfArrays()):
        field = pieces[0].GetFieldData().GetAbstractArray(i)
        copy = field.NewInstance()
        copy.DeepCopy(field)
        image.GetFieldData().AddArray(copy)
    return image


#: The Regions table's statistics columns (filled on the rows of current
#: regions): voxels x spacing cubed; the scalar's minimum, maximum, mean,
#: standard deviation (population) and median; index and world bounds
#: (xmin, xmax, ymin, ymax, zmin, zmax) and the world centroid.
STATISTICS_COLUMNS = ("Volume", "Minimum", "Maximum", "Mean", "StandardDeviation", "Median",
                      "IndexBounds", "Bounds", "Centroid")


def region_table(hierarchy):
    """The current regions as a list of dicts (active rows of the Regions
    table), with their statistics (STATISTICS_COLUMNS)."""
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
            # "histogram" (a union of histogram cells), or "components" /
            # "refine" (a region of voxels made from region Parent).
            "Origin": columns["Origin"].GetValue(r),
            "Parent": columns["Parent"].GetValue(r),
        })
        for name in STATISTICS_COLUMNS:
            column = columns[name]
            n = column.GetNumberOfComponents()
            rows[-1][name] = column.GetValue(r) if n == 1 else tuple(column.GetTuple(r))
    return rows


def operation_errors(hierarchy):
    """Messages for the operation lines the last update could not apply."""
    return _information_lines(hierarchy, "OperationErrors")


def voxel_size(hierarchy, smallest=False):
    """The largest (or smallest) voxel spacing of the Volume output (0 if unknown)."""
    info = hierarchy.GetDataInformation(VOLUME_PORT)
    bounds, extent = info.GetBounds(), info.GetExtent()
    sizes = [(bounds[2 * a + 1] - bounds[2 * a]) / (extent[2 * a + 1] - extent[2 * a])
             for a in range(3) if extent[2 * a + 1] > extent[2 * a]]
    if not sizes:
        return 0.0
    return min(sizes) if smallest else max(sizes)


# The two ways to show the regions (see show_regions).
SHADED, FLAT = "shaded", "flat"


def scalars_name(hierarchy):
    """The point array the filter's x axis is (what the shaded view colours
    by): the filter says which it read (the active scalars when Scalars
    names none)."""
    hierarchy.UpdatePropertyInformation()
    return hierarchy.GetProperty("ScalarsUsed").GetElement(0) or ""


def _client_helper(name):
    """A client-only proxy of the plugin (ServerManager/RegionSession.xml):
    the way from Python to the rules the dock calls in C++."""
    return servermanager._getPyProxy(servermanager.CreateProxy("graph_volume_explorer", name))


def _helper_text(helper, name):
    helper.UpdatePropertyInformation()
    return helper.GetProperty(name).GetElement(0) or ""


def region_transfer_function(hierarchy):
    """The RegionTransferFunction2D proxy that shows this filter's regions.

    One per filter, registered with the proxy manager so a state file keeps
    it (the dock finds the same one); the image follows the filter after
    every update."""
    pxm = servermanager.ProxyManager()
    name = "RegionTransferFunction2D.%s" % hierarchy.GetGlobalIDAsString()
    existing = pxm.GetProxy("transfer_2d_functions", name)
    if existing is not None:
        return existing
    helper = _client_helper("RegionRendering")
    helper.Hierarchy = hierarchy.SMProxy.GetGlobalID()
    helper.InvokeCommand("CreateTransferFunction")
    error = _helper_text(helper, "Error")
    if error:
        raise ValueError(error)
    return pxm.GetProxy("transfer_2d_functions", name)


def show_regions(hierarchy, view=None, mode=SHADED, border_smoothing=1.0, shade=None):
    """Shows the Volume output in region colours and opacities, with the
    set-up the GUI uses (vtkSMRegionRenderingHelper, the one owner of it),
    and returns its representation.

    mode SHADED (the default, as in the GUI): the original scalars, sampled
    linearly and shaded, coloured through a 2D transfer function of the
    regions (x: the scalars, y: the filter's GradientMagnitude array or the
    second array). Surfaces are smooth and lit, translucent regions read as
    veils, and an exploration step only rebuilds the transfer function.

    mode FLAT ("Flat regions", for slow CPUs): the per-voxel RGBA array
    RegionColor rendered as it is (Map Scalars off, nearest sampling,
    unshaded unless shade=True): every voxel exactly its region's colour,
    about 3x faster on a software renderer, but blocky.

    border_smoothing (SHADED): smoothing of the transfer function across
    region borders, in histogram bins (0: exact regions; None: as it is).
    Unlike the GUI, the filter's input stays shown."""
    if mode not in (SHADED, FLAT):
        raise ValueError("mode must be %r or %r, not %r" % (SHADED, FLAT, mode))
    view = view or simple.GetActiveViewOrCreate("RenderView")
    helper = _client_helper("RegionRendering")
    helper.Hierarchy = hierarchy.SMProxy.GetGlobalID()
    helper.View = view.SMProxy.GetGlobalID()
    helper.Mode = "Flat" if mode == FLAT else "Shaded"
    helper.Shade = -1 if shade is None else (1 if shade else 0)
    helper.BorderSmoothing = -1.0 if border_smoothing is None or mode == FLAT else border_smoothing
    helper.InvokeCommand("Show")
    error = _helper_text(helper, "Error")
    if error:
        raise ValueError(error)
    return servermanager.GetRepresentation(hierarchy, view)


def region_picker(hierarchy, view):
    """A RegionPicker proxy (vtkRegionPicker) set to this view's camera,
    size and the opacity unit distance the filter's representation uses;
    its Pixel is what the caller sets. Not registered: it goes with its
    last reference."""
    picker = servermanager._getPyProxy(
        servermanager.CreateProxy("graph_volume_explorer", "RegionPicker"))
    picker.Input = servermanager.OutputPort(hierarchy, VOLUME_PORT)
    picker.CameraPosition = list(view.CameraPosition)
    picker.CameraFocalPoint = list(view.CameraFocalPoint)
    picker.CameraViewUp = list(view.CameraViewUp)
    picker.CameraViewAngle = view.CameraViewAngle
    picker.CameraParallelProjection = view.CameraParallelProjection
    picker.CameraParallelScale = view.CameraParallelScale
    picker.ViewSize = list(view.ViewSize)
    display = servermanager.GetRepresentation(hierarchy, view)
    if display is not None and display.Representation == "Volume":
        picker.OpacityUnitDistance = display.ScalarOpacityUnitDistance
    return picker


def pick_region(hierarchy, view, x, y):
    """The region the user sees at pixel (x, y) of a render view (None: the
    active one; display
    coordinates, as ParaView's selections: x from the left, y from the
    bottom), or -1 where the ray meets no visible region: the ray through
    the pixel is sampled in the filter's Volume output and the regions'
    opacities (as drawn, the highlight included) are composited front to
    back, as the volume rendering does; the region whose samples first bring
    the ray to half of its final opacity is the one picked. Works the same
    through a pvserver and under MPI (every rank samples its piece)."""
    view = view or simple.GetActiveView()
    if view is None or not hasattr(view, "CameraPosition"):
        raise ValueError("pick_region needs a render view (None: the active one, and none is)")
    width, height = list(view.ViewSize)
    if not all(isinstance(v, (int, float)) and math.isfinite(v) for v in (x, y)) or \
            not (0 <= x < width and 0 <= y < height):
        raise ValueError("pixel (%r, %r) is not in the view's %d x %d pixels" % (x, y, width, height))
    picker = region_picker(hierarchy, view)
    picker.Pixel = [x, y]
    picker.UpdatePipeline()
    picker.UpdatePropertyInformation()
    return int(picker.GetProperty("PickedRegion").GetElement(0))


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
    hierarchy.UpdatePropertyInformation()
    # The filter gives each message's line number (from 1 over the whole list).
    numbers = list(hierarchy.GetProperty("OperationErrorLines"))
    return [e for e, n in zip(operation_errors(hierarchy), numbers) if n >= first_new]


def operation_line(verb, *arguments):
    """The operation line of a verb and its arguments, e.g.
    operation_line("components", 4, 2) == "components 4 2", written by the
    filter's own grammar (the dock's lines come from the same code);
    ValueError with the grammar's reason for one the filter would refuse."""
    helper = _client_helper("OperationLine")
    helper.Verb = verb
    helper.Arguments = [float(a) for a in arguments]
    error = _helper_text(helper, "Error")
    if error:
        raise ValueError(error)
    return _helper_text(helper, "Line")


def components(hierarchy, region, n=1, connectivity=6):
    """Splits `region` into its 3D connected pieces: the `n` largest become
    regions of their own (ids after every histogram cell, in order of size),
    the rest stays `region`. `connectivity` is which neighbours join voxels:
    6 (faces) or 26 (also edges and corners, so that a one-voxel layer on a
    slant, an object's partial-volume boundary, is one piece). Appends
    ``components R N`` (``components R N 26``) to the operations and
    updates; returns the errors of that line (empty when it applied). A
    region of voxels can only be deleted, restored, recoloured, made
    translucent, or split again by components or refine."""
    return apply_operations(
        hierarchy, operation_line("components", region, n, connectivity))


def refine(hierarchy, region, k=2):
    """Re-segments `region` with a 2D histogram of its own voxels (finer
    bins over its own ranges, the filter's rules) cut into `k` regions; the
    largest keeps the id, the others become new regions. Returns the errors
    of the ``refine R K`` line (empty when it applied)."""
    return apply_operations(hierarchy, operation_line("refine", region, k))


def histogram_rgb(hierarchy):
    """The coloured histogram as an (ny, nx, 3) uint8 numpy array, row 0 at
    the top (highest second-axis value): the filter's Display array (each
    bin in its region's colour, stronger where log(count) is higher, deleted
    regions grey, empty bins white: the same rule as the Histogram Explorer)
    with a dark line where two regions meet, as in the paper's figures."""
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy
    image = fetch(hierarchy, HISTOGRAM_PORT)
    nx, ny, _ = image.GetDimensions()
    pd = image.GetPointData()
    region = vtk_to_numpy(pd.GetArray("RegionId")).reshape(ny, nx)
    rgb = vtk_to_numpy(pd.GetArray("Display")).reshape(ny, nx, 3).astype(float)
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


def export_segmentation(hierarchy, path, compress=True):
    """Writes the visible regions as a label map with ParaView's SaveData
    (so it runs where the data is, also on a pvserver): ``.seg.nrrd`` for 3D
    Slicer (File > Add Data), ``.nrrd`` or ``.mha`` with a ``.regions.json``
    beside it. Label n is the n-th visible region of region_table(); 0 is
    deleted or background. A NRRD's labels are gzip-compressed as 3D Slicer
    writes them; compress=False writes them raw (.mha is always raw).
    Raises ValueError when nothing is visible or the extension is not one of
    those.

    The label map is placed where ITK and 3D Slicer place the NRRD or
    MetaImage file the volume was read from (ParaView 5.11's readers drop its
    orientation). Returns how it was placed when that differs from what
    ParaView shows, else "": "placed as <file> places its voxels", or, with a
    warning, "placed as ParaView shows <file> ...: <why>" (e.g. a crop between
    the reader and the filter)."""
    lower = path.lower()
    if not (lower.endswith(".nrrd") or lower.endswith(".mha")):
        raise ValueError("export_segmentation writes .seg.nrrd, .nrrd or .mha, not %r" % path)
    hierarchy.UpdatePipeline()
    if not any(r["Visible"] for r in region_table(hierarchy)):
        raise ValueError("no region is visible: there is nothing to export")
    # ParaView picks the writer by a case-sensitive extension ("REGIONS.MHA"
    # found none): pick it by the lower-case name, then give it the real one
    # (the writer reads the extension in any case).
    writer = simple.CreateWriter(path.lower(), proxy=simple.OutputPort(hierarchy, VOLUME_PORT))
    if writer is None or writer.GetXMLName() != "RegionLabelMapWriter":
        raise RuntimeError("ParaView picked no Region Label Map writer for %r (is the plugin loaded on the server?)" % path)
    writer.FileName = path
    writer.Compression = "Gzip" if compress else "Raw"
    try:
        writer.UpdatePipeline()
        writer.UpdatePropertyInformation()
        error = writer.GetProperty("LastError").GetData()
        placement = writer.GetProperty("Placement").GetData()
    finally:
        simple.Delete(writer)
    if error:
        raise OSError("%s not written: %s" % (path, error))
    if placement.startswith("placed as ParaView shows"):
        import warnings
        warnings.warn("%s is %s" % (path, placement), stacklevel=2)
    return placement


def _replace_atomically(path, write, minimum_bytes=1):
    """Writes a file of this machine whole or not at all: write(temporary)
    writes it beside the target (same folder and extension), and only a
    complete file replaces the target. Raises OSError naming the file and
    the cause; leaves no temporary and an existing target as it was."""
    import tempfile
    folder = os.path.dirname(os.path.abspath(path)) or "."
    name = os.path.basename(path)
    if os.path.isdir(path):
        raise OSError("%s not written: it is a directory" % path)
    if not os.path.isdir(folder):
        raise OSError("%s not written: no folder %s" % (path, folder))
    # In lower case: VTK's writers choose the format by it, case-sensitively.
    extension = name[name.find(".", 1):].lower() if name.find(".", 1) > 0 else ""
    try:
        handle, temporary = tempfile.mkstemp(prefix="." + name + ".", suffix=".tmp" + extension, dir=folder)
        os.close(handle)
    except OSError as e:
        raise OSError("%s not written: %s" % (path, e.strerror or e))
    try:
        error = write(temporary)
        size = os.path.getsize(temporary)
        if error:
            raise OSError("%s not written: %s" % (path, error))
        if size < minimum_bytes:
            raise OSError("%s not written: it stopped at %d of at least %d bytes (disk full?)"
                          % (path, size, minimum_bytes))
        os.replace(temporary, path)
    except OSError as e:
        if os.path.exists(temporary):
            os.remove(temporary)
        if str(e).startswith(path):
            raise
        raise OSError("%s not written: %s" % (path, e.strerror or e))


def save_statistics(hierarchy, path):
    """The Regions table, statistics included, as CSV: the bytes of
    ParaView's CSV writer in one process, with its proxy's settings (one row
    per histogram cell; the rows with Active = 1 are the current regions).
    Written where the filter runs (the server's disk under a pvserver), the
    columns in the table's order in every session (under MPI ParaView's own
    writer sorts them by name), whole or not at all; raises OSError naming
    the file and the cause (a missing folder, a full or read-only disk)."""
    if not path.lower().endswith(".csv"):
        raise ValueError("save_statistics writes .csv, not %r" % path)
    hierarchy.UpdatePipeline(simple.GetTimeKeeper().Time)
    # Not registered (not in File > Save Data): it goes with its last reference.
    proxy = servermanager.CreateProxy("graph_volume_explorer", "RegionTableWriter")
    if proxy is None:
        raise RuntimeError("no Region Table writer (is the plugin loaded on the server?)")
    writer = servermanager._getPyProxy(proxy)
    writer.Input = simple.OutputPort(hierarchy, REGIONS_PORT)
    writer.FileName = path
    # ParaView's CSV writer proxy's settings (its defaults, or a user's
    # settings of it), so the bytes are the ones it writes in one process.
    csv = servermanager.writers.CSVWriter()
    for name in ("Precision", "UseScientificNotation", "FieldDelimiter", "AddMetaData"):
        writer.GetProperty(name).SetData(csv.GetProperty(name).GetData())
    writer.UpdatePipeline(simple.GetTimeKeeper().Time)
    writer.UpdatePropertyInformation()
    error = writer.GetProperty("LastError").GetData()
    if error:
        raise OSError("%s not written: %s" % (path, error))


def _exploration_file(hierarchy, path, command):
    """Runs Save, Load or Apply of the plugin's exploration file
    (vtkSMExplorationFileHelper, the dock's own implementation) through its
    client-only proxy; the file is on this machine. Returns the notes;
    raises OSError (the file system's refusal) or ValueError (the file's),
    naming the file, with the filter left as it was."""
    from paraview import smtrace
    helper = _client_helper("ExplorationFile")
    helper.Hierarchy = hierarchy.SMProxy.GetGlobalID()
    helper.FileName = os.fspath(path)
    # A trace records what the load changed, as for set_operations.
    item = smtrace.PropertiesModified(hierarchy) if command != "Save" and \
        smtrace.Trace.Output is not None else None
    helper.InvokeCommand(command)
    if item is not None:
        item.finalize()
    error = _helper_text(helper, "Error")
    if error:
        raise (OSError if helper.GetProperty("FileSystemError").GetElement(0) else ValueError)(error)
    notes = helper.GetProperty("Notes")
    return [notes.GetElement(i) for i in range(notes.GetNumberOfElements())]


def save_exploration(hierarchy, path):
    """Writes the exploration (the operations, k and every analysis
    property, what the volume looked like, and the regions by what they are)
    as a small JSON file that load_exploration replays on the same volume
    and apply_exploration carries to another one. Whole or not at all."""
    _exploration_file(hierarchy, path, "Save")


def _information_lines(hierarchy, name):
    """A string list the filter keeps in its Regions table's field data
    (OperationErrors, RegionMap, CarryOverReport): shipped with the table,
    never saved in state files."""
    lines = fetch(hierarchy, REGIONS_PORT).GetFieldData().GetAbstractArray(name)
    return [] if lines is None else [lines.GetValue(i) for i in range(lines.GetNumberOfValues())]


def apply_exploration(hierarchy, path):
    """Carries an exploration file to this volume (another scan of the same
    kind, or a volume whose histogram changed): the file's analysis
    properties are set (not its arrays: this filter keeps its own), its
    regions are found in this volume's value x gradient histogram by their
    region map and take their colours, opacities and deletions, and its
    components / refine are re-run on the matched regions. Unlike
    load_exploration it does not replay region ids. Returns the saved
    regions that were not found, each with the reason (none: every one was);
    raises ValueError for a file that is not an exploration or has no region
    map, leaving the filter as it was."""
    return _exploration_file(hierarchy, path, "Apply")


def load_exploration(hierarchy, path):
    """Replays an exploration file on this filter: sets its properties and
    operations and updates. Returns the messages about what no longer
    applies (a different volume, operation lines the new hierarchy refuses);
    raises ValueError for a file that is not an exploration or holds a value
    the filter refuses, leaving the filter as it was."""
    return _exploration_file(hierarchy, path, "Load")


def _write_rgba_metaimage(path, image):
    """A float RGBA image as MetaImage (.mha, data attached), the origin and
    spacing to the last digit."""
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy
    values = numpy.ascontiguousarray(vtk_to_numpy(image.GetPointData().GetScalars()), dtype="<f4")
    dims = image.GetDimensions()
    header = ("ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
              "CompressedData = False\nTransformMatrix = 1 0 0 0 1 0 0 0 1\n"
              "Offset = %s\nElementSpacing = %s\nDimSize = %d %d %d\nElementNumberOfChannels = %d\n"
              "ElementType = MET_FLOAT\nElementDataFile = LOCAL\n"
              % (" ".join(repr(float(v)) for v in image.GetOrigin()),
                 " ".join(repr(float(v)) for v in image.GetSpacing()),
                 dims[0], dims[1], dims[2], values.shape[1] if values.ndim > 1 else 1))
    with open(path, "wb") as f:
        f.write(header.encode("ascii"))
        f.write(values.tobytes())


def export_transfer_function(hierarchy, path):
    """The regions as a 2D transfer function: an RGBA float image over
    (scalar value, gradient magnitude) at the histogram's bins, in data units
    (origin and spacing are the first bin's centre and the bin widths),
    written as .vti or .mha on this machine. Colours are the regions', alpha
    the shown opacity per voxel, 0 for deleted regions; empty bins take
    their nearest cell's region, as the shaded rendering does. Any VTK
    program can map it (vtkVolumeProperty::SetTransferFunction2D after
    normalising the axes); ParaView's own representation already renders
    with it when shown through show_regions()."""
    lower = path.lower()
    if not (lower.endswith(".vti") or lower.endswith(".mha")):
        raise ValueError("export_transfer_function writes .vti or .mha, not %r" % path)
    histogram = fetch(hierarchy, HISTOGRAM_PORT)
    rgba = histogram.GetPointData().GetArray("TransferFunction")
    if rgba is None or histogram.GetNumberOfPoints() == 0:
        raise ValueError("the filter has no histogram yet (update it first, with a valid input)")
    from vtkmodules.vtkCommonDataModel import vtkImageData
    image = vtkImageData()
    image.CopyStructure(histogram)
    # The axes from the filter's HistogramAxes, exact doubles: the fetched
    # image's origin and spacing came through MPI rounded to 6 digits.
    hierarchy.UpdatePropertyInformation()
    axes = list(hierarchy.GetProperty("HistogramAxes"))
    if len(axes) >= 6 and axes[3] > 0 and axes[5] > 0:
        image.SetOrigin(axes[2] + 0.5 * axes[3], axes[4] + 0.5 * axes[5], 0.0)
        image.SetSpacing(axes[3], axes[5], 1.0)
    image.GetPointData().SetScalars(rgba)
    if lower.endswith(".vti"):
        from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
        writer = vtkXMLImageDataWriter()
        writer.SetInputData(image)

        def write(temporary):
            writer.SetFileName(temporary)
            writer.Write()
            return "the writer failed (error %d)" % writer.GetErrorCode() if writer.GetErrorCode() else ""
    else:
        # Written here rather than by VTK's MetaImage writer, which keeps the
        # spacing in single precision and reports success on a full disk.
        def write(temporary):
            _write_rgba_metaimage(temporary, image)
            return ""
    _replace_atomically(path, write, minimum_bytes=16 * image.GetNumberOfPoints() if lower.endswith(".mha") else 1)
