"""Helpers shared by the pvpython and pvbatch tests."""

import os
import sys
import tempfile

from paraview import servermanager
from paraview import simple

PLUGIN = os.environ.get("GVE_PLUGIN", "")
# Optional real volumes (../shared/data beside a CI checkout); only the extra
# tests registered when that folder exists read them.
DATA = os.environ.get("GVE_DATA_DIR", "")
# The real CT every test may use: Debian's invesalius-examples package.
CRANIUM = os.environ.get("GVE_CRANIUM", "/usr/share/doc/invesalius-examples/examples/Cranium.inv3")
CRANIUM_DIMS = (256, 256, 108)
CRANIUM_VOXELS = 256 * 256 * 108

failures = []


def connect_from_environment():
    """Connects to the pvserver GVE_SERVER_URL names (run_client_server.sh
    sets it), if any; returns the URL or None for a built-in session."""
    url = os.environ.get("GVE_SERVER_URL")
    if url:
        host, port = url[len("cs://"):].split(":")
        simple.Connect(host, int(port))
        check(servermanager.ActiveConnection.IsRemote(), "connected to a remote server")
    return url


def load_plugin(namespace):
    """Loads the plugin into the client and, when there is one, the server."""
    if not PLUGIN or not os.path.exists(PLUGIN):
        sys.exit("GVE_PLUGIN must name the built plugin, got %r" % PLUGIN)
    simple.LoadPlugin(PLUGIN, remote=False, ns=namespace)
    connection = servermanager.ActiveConnection
    if connection.IsRemote() or connection.GetNumberOfDataPartitions() > 1:
        simple.LoadPlugin(PLUGIN, remote=True, ns=namespace)


def data_file(name):
    """A volume of the optional shared data folder; fails at once if absent."""
    path = os.path.join(DATA, name)
    if not DATA or not os.path.exists(path):
        sys.exit("missing test data %s: this test is registered only when GVE_DATA_DIR "
                 "holds the shared volumes" % path)
    return path


def cranium():
    """The Debian-packaged Cranium CT (.inv3); fails at once if absent."""
    if not os.path.exists(CRANIUM):
        sys.exit("missing %s: install the Debian package invesalius-examples "
                 "(scripts/setup.sh does)" % CRANIUM)
    return CRANIUM


def cranium_values():
    """The Cranium's Hounsfield values as a numpy int16 array (z, y, x)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import graph_volume_explorer as gve  # after load_plugin, which puts it on the path
    reader = simple.OpenDataFile(cranium())
    data = gve.fetch_image(reader)  # whole, also when the reader splits it over MPI ranks
    nx, ny, nz = data.GetDimensions()
    values = vtk_to_numpy(data.GetPointData().GetScalars()).reshape(nz, ny, nx).copy()
    simple.Delete(reader)
    return values, data.GetSpacing()


def check(condition, message):
    """Records a failed assertion and goes on, so one run reports them all."""
    if not condition:
        failures.append(message)
        print("FAIL:", message, flush=True)
    return condition


def check_equal(actual, expected, message):
    return check(actual == expected, "%s: expected %r, got %r" % (message, expected, actual))


def finish():
    if failures:
        print("%d check(s) failed" % len(failures))
        sys.exit(1)
    print("all checks passed")


def array(data, name, association="point"):
    """A numpy copy of a point (or row) array of a fetched data object."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    if association == "row":
        a = data.GetRowData().GetArray(name)
    else:
        a = data.GetPointData().GetArray(name)
    return None if a is None else vtk_to_numpy(a).copy()


def write_nrrd(values, spacing=(1.0, 1.0, 1.0), directory=None, name="volume"):
    """Writes a numpy volume (z, y, x) as .nhdr + .raw; returns the header path.

    NRRD with a detached raw file is what ParaView 5.11 on Debian reads in
    pieces under MPI (its .vti reader is broken there)."""
    import numpy
    directory = directory or tempfile.mkdtemp(prefix="gve-")
    values = numpy.ascontiguousarray(values)
    types = {"uint8": "uint8", "int16": "int16", "uint16": "uint16", "int32": "int", "float32": "float",
             "float64": "double"}
    raw = name + ".raw"
    values.tofile(os.path.join(directory, raw))
    header = os.path.join(directory, name + ".nhdr")
    with open(header, "w") as f:
        f.write("NRRD0004\n")
        f.write("type: %s\n" % types[str(values.dtype)])
        f.write("dimension: 3\n")
        f.write("sizes: %d %d %d\n" % (values.shape[2], values.shape[1], values.shape[0]))
        f.write("spacings: %g %g %g\n" % tuple(spacing))
        f.write("endian: little\n")
        f.write("encoding: raw\n")
        f.write("data file: %s\n" % raw)
    return header


def write_mha(values, spacing=(1.0, 1.0, 1.0), directory=None, name="volume"):
    """Writes a uint8 numpy volume (z, y, x) as MetaImage .mha + .raw: what
    ParaView reads in one process only (rank 0 gets it all under MPI)."""
    import numpy
    directory = directory or tempfile.mkdtemp(prefix="gve-")
    values = numpy.ascontiguousarray(values, dtype=numpy.uint8)
    raw = name + ".raw"
    values.tofile(os.path.join(directory, raw))
    header = os.path.join(directory, name + ".mha")
    with open(header, "w") as f:
        f.write("ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n")
        f.write("DimSize = %d %d %d\n" % (values.shape[2], values.shape[1], values.shape[0]))
        f.write("ElementSpacing = %g %g %g\n" % tuple(spacing))
        f.write("ElementType = MET_UCHAR\nElementDataFile = %s\n" % raw)
    return header


def phantom(n=48, seed=3):
    """A small CT-like phantom: noisy air, a soft shell, a dense core."""
    import numpy
    rng = numpy.random.default_rng(seed)
    z, y, x = numpy.mgrid[0:n, 0:n, 0:n]
    c = (n - 1) / 2.0
    r = numpy.sqrt((x - c) ** 2 + (y - c) ** 2 + (z - c) ** 2) / n
    v = numpy.full((n, n, n), 20.0)
    v[r < 0.42] = 90.0
    v[r < 0.30] = 60.0
    v[r < 0.12] = 200.0
    v += rng.normal(0.0, 6.0, v.shape)
    return numpy.clip(v, 0, 255).astype(numpy.uint8)


def image_source(expression, name="Scalars", extra="", spacing=(1.0, 1.0, 1.0)):
    """A ProgrammableSource producing vtkImageData from a numpy expression.

    expression evaluates (with numpy as np) to an array of shape (z, y, x)
    or (z, y, x, components), or to None for an image without point arrays.
    extra is more code run with `image` and `np` in scope."""
    script = """
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
v = %s
image = self.GetOutput()
shape = v.shape if v is not None else (4, 4, 4)
image.SetDimensions(shape[2], shape[1], shape[0])
image.SetSpacing(%r, %r, %r)
if v is not None:
    comps = 1 if v.ndim == 3 else v.shape[3]
    a = numpy_to_vtk(np.ascontiguousarray(v).reshape(-1, comps), deep=1)
    a.SetName(%r)
    image.GetPointData().SetScalars(a)
%s
""" % (expression, spacing[0], spacing[1], spacing[2], name, extra)
    info = """
import numpy as np
v = %s
shape = v.shape if v is not None else (4, 4, 4)
executive = self.GetExecutive()
out = executive.GetOutputInformation(0)
out.Set(executive.WHOLE_EXTENT(), 0, shape[2] - 1, 0, shape[1] - 1, 0, shape[0] - 1)
""" % expression
    return simple.ProgrammableSource(OutputDataSetType="vtkImageData", Script=script,
                                     ScriptRequestInformation=info)


def compare_image(image_path, baseline_name, threshold=0.03):
    """Compares a rendered PNG with Testing/Data/Baseline/<baseline_name>.

    The measure is vtkImageDifference's mean colour error per pixel (0..1
    scale after dividing by 255, with its one-pixel shift tolerance), so
    small llvmpipe differences pass and a wrong colour or shape fails."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.vtkImagingCore import vtkImageDifference
    baseline = os.path.join(os.environ.get("GVE_BASELINES", ""), baseline_name)
    if not check(os.path.exists(baseline), "baseline %s exists (new image: %s)" % (baseline, image_path)):
        return False
    readers = []
    for path in (image_path, baseline):
        r = vtkPNGReader()
        r.SetFileName(path)
        r.Update()
        readers.append(r)
    diff = vtkImageDifference()
    diff.SetInputConnection(readers[0].GetOutputPort())
    diff.SetImageConnection(readers[1].GetOutputPort())
    diff.Update()
    error = diff.GetThresholdedError() / 255.0
    print("image %s vs %s: error %.4f (threshold %.4f)" % (image_path, baseline_name, error, threshold))
    return check(error <= threshold, "image %s differs from %s: %.4f > %.4f" % (image_path, baseline_name, error, threshold))


def render_view(size=(300, 300), background=(0.0, 0.0, 0.0)):
    """A render view of this size on a plain background, without the
    orientation axes: what the pictures of the tests and benchmarks use."""
    view = simple.CreateView("RenderView")
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 0
    view.Background = list(background)
    view.UseColorPaletteForBackground = 0
    return view
