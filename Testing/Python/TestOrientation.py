"""Label maps land where their source is, as ITK reads both (issue 25):
ParaView 5.11's NRRD and MetaImage readers drop a file's orientation
(negative, permuted, oblique directions, a RAS or LAS space, a
TransformMatrix, a one-voxel axis), so the writer puts the label map back into the file's
frame. The judge is ITK (gve-itk-alignment, the NRRD code 3D Slicer uses):
the labels of the bright box must overlap the source's bright voxels where
ITK places both.

    pvpython TestOrientation.py GVE_ITK_ALIGNMENT
    run_client_server.sh 2 TestOrientation.py GVE_ITK_ALIGNMENT

(the pvserver's first rank writes, on this machine, from the reader its
pipeline holds: then the parallel NRRD reader)."""
import os
import subprocess
import sys
import tempfile

from paraview.simple import *

import gve_oriented_volumes as oriented
import gve_testing as t

t.connect_from_environment()
t.load_plugin(globals())
import graph_volume_explorer as gve

judge = sys.argv[1]
out = tempfile.mkdtemp(prefix="gve-orientation-")
cases = oriented.write_cases(os.path.join(out, "sources"))


def dice(source, labelmaps):
    """ITK's overlap of each label map with the source's bright box."""
    result = subprocess.run([judge, source, "100"] + labelmaps, capture_output=True, text=True)
    t.check(result.returncode == 0, "gve-itk-alignment failed: " + result.stderr)
    lines = [l for l in result.stdout.splitlines() if l.startswith("dice ")]
    return [float(l.split()[1]) for l in lines], result.stdout


def export(hierarchy, name):
    paths = [os.path.join(out, name + ".seg.nrrd"), os.path.join(out, name + ".mha")]
    notes = []
    for path in paths:
        notes.append(gve.export_segmentation(hierarchy, path))
    return paths, notes


for name, source in sorted(cases.items()):
    reader = OpenDataFile(source)
    h = HistogramHierarchy(Input=reader)
    h.UpdatePipeline()
    paths, notes = export(h, name)
    scores, report = dice(source, paths)
    for path, score, note in zip(paths, scores, notes):
        print("%-10s %-9s dice %.3f  %s" % (name, path[-8:], score, note or "-"))
        t.check(score >= 0.9, "%s: the label map is not where ITK places its source (dice %.3f)\n%s"
                % (path, score, report))
        if name == "identity":
            t.check(note == "", "%s: a file ParaView shows as it is needs no note, got %r" % (name, note))
        else:
            t.check(note.startswith("placed as %s places its voxels" % source),
                    "%s: the export does not say it carried the file's orientation: %r" % (name, note))
    # ParaView reads the label map back as it shows the source (its
    # header comment and placement do not disturb VTK's readers). Serial
    # only: a pvserver's ranks read a gzip NRRD in pieces, which VTK's
    # parallel NRRD reader refuses, and share their border planes.
    for path in ([] if os.environ.get("GVE_SERVER_URL") else paths):
        back = OpenDataFile(path)
        back.UpdatePipeline()
        t.check_equal(back.GetDataInformation().GetNumberOfPoints(),
                      reader.GetDataInformation().GetNumberOfPoints(), path + " read back in ParaView: voxels")
        Delete(back)
    with open(paths[0], "rb") as f:
        header = f.read(4096).split(b"\n\n")[0].decode()
    if name != "identity":
        t.check("# placed as %s places" % source in header,
                "%s: the .seg.nrrd's header does not say where its placement comes from" % name)
    Delete(h)
    Delete(reader)

# Between the reader and the filter a crop changes the grid: the file's
# orientation cannot be carried; the export says so (returned, warned,
# in the header), never silently identity.
reader = OpenDataFile(cases["oblique"])
crop = ExtractSubset(Input=reader, VOI=[2, 21, 0, 19, 0, 15])
h = HistogramHierarchy(Input=crop)
h.UpdatePipeline()
path = os.path.join(out, "cropped.seg.nrrd")
import warnings
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    note = gve.export_segmentation(h, path)
t.check(note.startswith("placed as ParaView shows %s" % cases["oblique"]) and "cropped" in note,
        "a cropped oblique volume's export does not say that its orientation was not carried: %r" % note)
t.check(any("placed as ParaView shows" in str(w.message) for w in caught),
        "export_segmentation did not warn about the orientation it could not carry")
with open(path, "rb") as f:
    t.check(b"# placed as ParaView shows" in f.read(4096), "the cropped export's header says nothing")

t.finish()
