"""Serial and MPI runs of the filter give the same labels, voxel for voxel.

    pvpython TestParallel.py reference DIR [VOLUME.nhdr ...]   # serial: DIR/<name>.npz
    mpiexec -n 2 pvbatch TestParallel.py compare DIR [VOLUME.nhdr ...]

Without volumes, the reference run writes the Debian Cranium CT and a
generated phantom into DIR as NRRD + raw (what ParaView reads in pieces)
and both runs use those. The NRRD reader hands each rank its own piece
(without ghost layers: the ranks exchange the planes at their borders, and
the reader, which ran first, does not run again); the reference comes from
a separate serial process. After the hierarchy's operations, components and
refine: the same regions, labels and statistics as in one process."""
import os
import sys

import numpy
from paraview import servermanager
from paraview.simple import *

import gve_testing as t

t.load_plugin(globals())
import graph_volume_explorer as gve

mode, directory = sys.argv[1], sys.argv[2]
OPERATIONS = ["split 0", "delete 1"]
partitions = servermanager.ActiveConnection.GetNumberOfDataPartitions()

volumes = sys.argv[3:]
if not volumes:
    # The phantom also as MetaImage, which ParaView reads in one process:
    # rank 0 holds the whole volume and the others nothing.
    volumes = [os.path.join(directory, n) for n in ("cranium.nhdr", "phantom.nhdr", "serial.mha")]
    if mode == "reference":
        values, spacing = t.cranium_values()
        t.write_nrrd(values, spacing, directory, "cranium")
        t.write_nrrd(t.phantom(57, seed=5), (1.0, 1.0, 1.0), directory, "phantom")
        t.write_mha(t.phantom(57, seed=5), (1.0, 1.0, 1.0), directory, "serial")

def statistics_of(rows):
    """Region statistics, reduced over ranks: one row per region."""
    return numpy.array([[r["RegionId"], r["VoxelCount"], r["Minimum"], r["Maximum"], r["Mean"],
                         r["StandardDeviation"], r["Median"], r["Volume"]] + list(r["IndexBounds"])
                        + list(r["Bounds"]) + list(r["Centroid"]) for r in rows])


def same_statistics(statistics, serial, what):
    t.check_equal(statistics.shape, serial.shape, "%s: statistics of as many regions" % what)
    if statistics.shape == serial.shape:
        t.check(numpy.allclose(statistics, serial, rtol=1e-9, atol=1e-9, equal_nan=True),
                "%s: region statistics equal the serial ones (largest difference %g)"
                % (what, numpy.nanmax(numpy.abs(statistics - serial))))


for volume in volumes:
    if not os.path.exists(volume):
        sys.exit("missing volume %s (the reference run writes it)" % volume)
    name = os.path.splitext(os.path.basename(volume))[0]
    reader = OpenDataFile(volume)
    # As in the GUI: the reader has run (for its data information) before
    # the filter is applied.
    reader.UpdatePipeline()

    def scalars_on_rank_0():
        a = reader.GetClientSideObject().GetOutputDataObject(0).GetPointData().GetArray(0)
        return (a.GetAddressAsString("vtkDataArray"), a.GetMTime())

    read = scalars_on_rank_0()
    h = HistogramHierarchy(Input=reader)
    h.Operations = OPERATIONS
    h.UpdatePipeline()
    if mode == "compare":
        # The ranks exchange the planes at their piece borders themselves:
        # asking the reader for a ghost layer made it read its piece again.
        t.check(scalars_on_rank_0() == read, "%s: the reader did not execute again for the filter" % name)
    counts = t.array(gve.fetch(h, gve.HISTOGRAM_PORT), "Count")
    absorbed = t.array(gve.fetch(h, gve.HIERARCHY_PORT), "Absorbed", "row")
    table = gve.region_table(h)
    voxel_total = sum(r["VoxelCount"] for r in table)
    statistics = statistics_of(table)
    path = os.path.join(directory, name + ".npz")

    # Voxel operations: under MPI with the volume in pieces (NRRD) the
    # ranks merge their pieces' components and refine's histogram; with a
    # serial reader (MetaImage) rank 0 computes and the others follow.
    # Either way the same regions, labels and statistics as in one process.
    serial_reader = volume.endswith(".mha")
    by_size = sorted((r for r in table if r["Visible"]), key=lambda r: -r["VoxelCount"])
    voxel_lines = ["components %d 1" % by_size[1]["RegionId"], "refine %d 2" % by_size[0]["RegionId"]]
    voxel_errors = gve.apply_operations(h, *voxel_lines)
    voxel_rows = gve.region_table(h)
    voxel_table = numpy.array([(r["RegionId"], r["VoxelCount"]) for r in voxel_rows])
    voxel_statistics = statistics_of(voxel_rows)
    # Carried over (apply_exploration onto a second filter on the same
    # volume): the ranks agree on the region map, and the carried regions,
    # components and refine re-run included, equal the serial ones.
    import json
    carry_file = os.path.join(directory, "%s-%s-carry.json" % (name, mode))
    gve.save_exploration(h, carry_file)
    region_map = json.load(open(carry_file))["region_map"]
    carried = HistogramHierarchy(Input=reader)
    carry_report = gve.apply_exploration(carried, carry_file)
    carried_labels = t.array(gve.fetch(carried, gve.VOLUME_PORT), "RegionId")
    Delete(carried)
    # The statistics CSV: the same columns, in the same order, and bytes.
    csv = os.path.join(directory, "%s-%s.csv" % (name, mode))
    gve.save_statistics(h, csv)
    if mode == "compare":
        t.check(open(csv).read() == open(os.path.join(directory, name + "-reference.csv")).read(),
                "%s: the statistics CSV under MPI is the serial one (header %s)"
                % (name, open(csv).readline()[:60]))
    if mode == "reference":
        with open(os.path.join(directory, name + "-carry.json"), "w") as f:
            json.dump({"region_map": region_map, "report": carry_report}, f)
    else:
        serial_carry = json.load(open(os.path.join(directory, name + "-carry.json")))
        t.check(region_map == serial_carry["region_map"], "%s: the region map under MPI is the serial one" % name)
        t.check_equal(carry_report, serial_carry["report"], "%s: the carry-over reports the same under MPI" % name)
    if mode == "reference":
        whole = gve.fetch(h, gve.VOLUME_PORT)
        labels = t.array(whole, "RegionId").reshape(whole.GetDimensions()[::-1])
        gradient = t.array(whole, "GradientMagnitude").reshape(labels.shape)
        t.check(voxel_errors == [], "%s: components and refine apply in one process: %r" % (name, voxel_errors))
        numpy.savez(path, labels=labels, gradient=gradient, counts=counts, absorbed=absorbed, statistics=statistics,
                    voxel_table=voxel_table, voxel_statistics=voxel_statistics, carried_labels=carried_labels)
        t.check_equal(voxel_total, labels.size, "%s: serial voxel counts" % name)
        continue

    t.check(partitions >= 2, "runs on %d ranks (expected at least 2)" % partitions)
    reference = numpy.load(path)
    expected = reference["labels"]
    t.check(voxel_errors == [], "%s: %s apply under MPI: %r" % (name, "; ".join(voxel_lines), voxel_errors))
    t.check(numpy.array_equal(voxel_table, reference["voxel_table"]),
            "%s: the same regions and voxel counts after components and refine as in one process" % name)
    same_statistics(voxel_statistics, reference["voxel_statistics"], "%s after components and refine" % name)
    t.check(numpy.array_equal(carried_labels, reference["carried_labels"]),
            "%s: carried regions under MPI equal the serial ones (%d voxels differ)"
            % (name, int(numpy.count_nonzero(carried_labels != reference["carried_labels"]))))
    t.check(numpy.array_equal(counts, reference["counts"]), "%s: reduced histogram equals the serial one" % name)
    t.check(numpy.array_equal(absorbed, reference["absorbed"]), "%s: same hierarchy" % name)
    t.check_equal(voxel_total, expected.size, "%s: voxel counts sum to the voxels, once each" % name)
    same_statistics(statistics, reference["statistics"], name)
    # The exploration file records the volume's voxels once each too (the
    # data information adds up the pieces' shared border planes).
    saved = os.path.join(directory, name + "-exploration.json")
    gve.save_exploration(h, saved)
    import json
    t.check_equal(json.load(open(saved))["volume"]["voxels"], expected.size,
                  "%s: the exploration's voxels under MPI" % name)

    # Each rank's piece, placed by its extent: pieces share their border
    # planes, and every copy must agree with the serial run.
    # The gradient too, with the rendering bands of the regions components
    # and refine made (they reach one voxel around each region, across the
    # piece borders).
    covered = numpy.zeros(expected.shape, dtype=bool)
    mismatches = gradient_mismatches = 0
    for rank in range(partitions):
        piece = servermanager.Fetch(h, rank, idx=0)
        if piece.GetNumberOfPoints() == 0:
            continue
        if not serial_reader:
            t.check(piece.GetNumberOfPoints() < expected.size, "%s: rank %d holds a piece, not the volume" % (name, rank))
        e = piece.GetExtent()
        labels = t.array(piece, "RegionId").reshape(piece.GetDimensions()[::-1])
        window = (slice(e[4], e[5] + 1), slice(e[2], e[3] + 1), slice(e[0], e[1] + 1))
        mismatches += int(numpy.count_nonzero(expected[window] != labels))
        gradient = t.array(piece, "GradientMagnitude").reshape(labels.shape)
        gradient_mismatches += int(numpy.count_nonzero(reference["gradient"][window] != gradient))
        covered[window] = True
    t.check(bool(covered.all()), "%s: pieces cover the volume" % name)
    t.check_equal(mismatches, 0, "%s: voxels whose RegionId differs from serial (after %s)"
                  % (name, "; ".join(voxel_lines)))
    t.check_equal(gradient_mismatches, 0, "%s: voxels whose GradientMagnitude (with the bands) differs from serial"
                  % name)

t.finish()
