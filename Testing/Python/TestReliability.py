"""What the plugin writes is written whole or not at all, and a bad
exploration file changes nothing (issue 25): exports and saves on a missing
folder, a directory, a full disk (a small tmpfs, when this process may mount
one); exploration files with refused values, too deep, naming a missing
array or holding a control character."""
import json
import os
import subprocess
import tempfile

from paraview.simple import *
import gve_testing as t

t.load_plugin(globals())
import graph_volume_explorer as gve

work = tempfile.mkdtemp(prefix="gve-reliability-")
h = HistogramHierarchy(Input=OpenDataFile(t.write_nrrd(t.phantom(32), directory=work)))
h.UpdatePipeline()
gve.apply_operations(h, "split 0")


def raises(kind, call, message):
    try:
        call()
    except kind as e:
        print("  %s: %s" % (message, e))
        return str(e)
    t.check(False, "%s: no %s raised" % (message, kind.__name__))
    return ""


def folder_entries(folder):
    return sorted(os.listdir(folder))


# What Python is handed is a snapshot: a later operation or a re-analysis
# does not change (or free) an earlier fetch.
earlier = gve.fetch(h, gve.VOLUME_PORT)
labels_before = t.array(earlier, "RegionId")
view_before = __import__("vtkmodules.util.numpy_support", fromlist=["x"]).vtk_to_numpy(
    earlier.GetPointData().GetArray("RegionId"))
gve.apply_operations(h, "join 0")
t.check(not (t.array(gve.fetch(h, gve.VOLUME_PORT), "RegionId") == labels_before).all(),
        "the join changed the filter's labels")
t.check((view_before == labels_before).all(), "an earlier fetch keeps its labels after an operation")
h.NumberOfBins = [128, 128]
h.UpdatePipeline()
t.check((view_before == labels_before).all(), "and after a re-analysis")
t.check_equal(len(view_before), 32 ** 3, "and its memory")
h.NumberOfBins = [256, 256]
h.Operations = ["split 0"]
h.UpdatePipeline()

# Unwritable places: a missing folder, a directory of the file's name.
missing = os.path.join(work, "no-such-folder")
for name, call in (("statistics", lambda p: gve.save_statistics(h, p + ".csv")),
                   ("exploration", lambda p: gve.save_exploration(h, p + ".json")),
                   ("transfer function", lambda p: gve.export_transfer_function(h, p + ".mha")),
                   ("label map", lambda p: gve.export_segmentation(h, p + ".mha"))):
    text = raises(OSError, lambda: call(os.path.join(missing, "x")), name + " into a missing folder")
    t.check(os.path.join(missing, "x") in text, "%s: the message names the file: %r" % (name, text))
for name, extension, call in (("statistics", ".csv", gve.save_statistics),
                              ("exploration", ".json", gve.save_exploration),
                              ("transfer function", ".mha", gve.export_transfer_function),
                              ("label map", ".mha", gve.export_segmentation)):
    target = os.path.join(work, "a-directory" + extension)
    os.makedirs(target, exist_ok=True)
    raises(OSError, lambda: call(h, target), name + " onto a directory")
    t.check(os.path.isdir(target), "%s: the directory is left alone" % name)

# Upper-case extensions are the same formats; unknown ones say so.
upper = os.path.join(work, "REGIONS.MHA")
gve.export_segmentation(h, upper)
t.check(os.path.getsize(upper) > 32 ** 3, "an upper-case .MHA export is written")
raises(ValueError, lambda: gve.export_segmentation(h, os.path.join(work, "regions.tiff")), "an unknown extension")

# A number JSON has no word for is refused before anything is written.
h.SmoothingSigma = float("nan")
nan_file = os.path.join(work, "nan.json")
text = raises(ValueError, lambda: gve.save_exploration(h, nan_file), "a NaN property")
t.check("SmoothingSigma" in text and not os.path.exists(nan_file), "NaN: names the property, writes nothing")
h.SmoothingSigma = 1.0
h.UpdatePipeline()

# Loading is all or nothing.
good = os.path.join(work, "good.json")
gve.save_exploration(h, good)
record = json.load(open(good))
state = (list(h.Operations), list(h.NumberOfBins), h.NumberOfRegions)


def variant(name, change):
    r = json.loads(json.dumps(record))
    change(r)
    path = os.path.join(work, name + ".json")
    with open(path, "w") as f:
        json.dump(r, f)
    return path


cases = {
    "bins not numbers": (lambda r: r["properties"].__setitem__("NumberOfBins", "abc"), "NumberOfBins"),
    "k too large": (lambda r: r["properties"].__setitem__("NumberOfRegions", 10 ** 12), "NumberOfRegions"),
    "a missing array": (lambda r: r["properties"].__setitem__("Scalars", ["POINTS", "NoSuchArray"]), "NoSuchArray"),
    "a control character": (lambda r: r.__setitem__("operations", ["split 0", "delete\x07 1"]), "operation 2"),
    # Each value against its property's domains, as the GUI's widgets allow.
    "k below its range": (lambda r: r["properties"].__setitem__("NumberOfRegions", 0), "NumberOfRegions = 0"),
    "an unknown choice": (lambda r: r["properties"].__setitem__("InitialOpacities", "Loud"), "'Loud'"),
    "one bin count of two": (lambda r: r["properties"].__setitem__("NumberOfBins", [256]), "2 values"),
    "a fractional k": (lambda r: r["properties"].__setitem__("NumberOfRegions", 2.5), "whole numbers"),
}
for name, (change, expected) in cases.items():
    path = variant(name.replace(" ", "-"), change)
    text = raises(ValueError, lambda: gve.load_exploration(h, path), "load with " + name)
    t.check(expected in text and path in text, "%s: the message names the file and %s: %r" % (name, expected, text))
    t.check_equal((list(h.Operations), list(h.NumberOfBins), h.NumberOfRegions), state,
                  "%s: the filter is left as it was" % name)
deep = os.path.join(work, "deep.json")
with open(deep, "w") as f:
    f.write("[" * 100000 + "]" * 100000)
raises(ValueError, lambda: gve.load_exploration(h, deep), "a deeply nested file")
t.check_equal(gve.load_exploration(h, good), [], "the good file still loads")
# Brackets inside a string (after an escaped quote) are text, not nesting.
quoted = variant("quoted", lambda r: r.__setitem__("operations", r["operations"] + ['# a \\"' + "[" * 40 + '"']))
t.check_equal(gve.load_exploration(h, quoted), [], "a comment full of brackets loads")
t.check_equal(list(h.Operations)[-1], '# a \\"' + "[" * 40 + '"', "and is kept as written")
gve.load_exploration(h, good)

# A full disk: a small tmpfs filled up. Every write fails with a message,
# leaves the earlier file of the same name as it was and no temporary.
full = os.path.join(work, "full")
os.makedirs(full)
mounted = subprocess.call(["mount", "-t", "tmpfs", "-o", "size=96k", "tmpfs", full],
                          stderr=subprocess.DEVNULL) == 0
if not mounted:
    print("full-disk checks not run: this process may not mount a tmpfs (run as root)")
else:
    try:
        earlier = {}
        for name, extension in (("statistics", ".csv"), ("exploration", ".json"),
                                ("transfer function", ".mha"), ("label map", ".mha")):
            path = os.path.join(full, name.replace(" ", "-") + extension)
            with open(path, "w") as f:
                f.write("earlier " + name)
            earlier[name] = path
        # Fill what is left.
        try:
            with open(os.path.join(full, "filler"), "wb", buffering=0) as f:
                while True:
                    f.write(b"\0" * 4096)
        except OSError:
            pass
        before = folder_entries(full)
        for name, call in (("statistics", gve.save_statistics), ("exploration", gve.save_exploration),
                           ("transfer function", gve.export_transfer_function),
                           ("label map", gve.export_segmentation)):
            path = earlier[name]
            raises(OSError, lambda: call(h, path), name + " on a full disk")
            t.check_equal(open(path).read(), "earlier " + name, "%s: the earlier file is intact" % name)
            t.check_equal(folder_entries(full), before, "%s: no temporary left" % name)
    finally:
        subprocess.call(["umount", full])
# refine is offset-invariant: the same phantom shifted by 2^24 and by 2e9 as
# int32 (where a float loses odd values), as float32 shifted by 1e4 and as
# float64 by 1e10, gives the same regions as the unshifted one.
def refined_labels(values, name):
    f = HistogramHierarchy(Input=OpenDataFile(t.write_nrrd(values, directory=work, name=name)))
    f.InitialOpacities = "Opaque"
    f.UpdatePipeline()
    largest = max(gve.region_table(f), key=lambda r: r["VoxelCount"])["RegionId"]
    errors = gve.apply_operations(f, "refine %d 3" % largest)
    labels = t.array(gve.fetch(f, gve.VOLUME_PORT), "RegionId")
    Delete(f)
    return errors, labels


import numpy
# One integer value per bin (a narrow range), and quarters, exact in float32
# at 1e4 too: any difference is the sampling's.
base = t.phantom(32, seed=5).astype(numpy.int32)
floats = (base / 4.0).astype(numpy.float32)
doubles = floats.astype(numpy.float64)
for name, unshifted, shifted in (("int32 + 2^24", base, base + 2 ** 24),
                                 ("int32 + 2e9", base, base + 2000000000),
                                 ("float32 + 1e4", floats, floats + numpy.float32(1e4)),
                                 ("float64 + 1e10", doubles, doubles + 1e10)):
    stem = name.replace(" ", "").replace("^", "").replace("+", "p")
    errors, plain = refined_labels(unshifted, stem + "-plain")
    t.check(errors == [], "%s: refine applies: %r" % (name, errors))
    errors, labels = refined_labels(shifted, stem)
    moved = int((labels != plain).sum())
    t.check(errors == [] and moved == 0, "%s: refine gives the unshifted regions (%d voxels moved, %r)"
            % (name, moved, errors))
t.finish()
