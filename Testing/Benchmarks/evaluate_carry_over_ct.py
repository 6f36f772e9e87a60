"""Carry-over between two CTs of another calibration (issue 28): an
exploration made on one (bone and soft tissue kept, by the rule a user
follows with value thresholds in mind, everything else deleted) applied to
the other with apply_exploration; F1 of the carried bone and soft tissue
against value thresholds, beside the same rule applied on the target itself.

  pvpython evaluate_carry_over_ct.py CRANIUM.inv3 HEADSQ.nhdr

The Cranium is in Hounsfield units; headsq in raw units (HU + 1024 by its
histogram: air near 0, soft tissue near 1024), so the thresholds differ by
1024: soft tissue -200..150 HU, bone >= 300 HU."""

import os
import sys
import tempfile

import numpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
import gve_testing as t  # noqa: E402
from paraview import simple  # noqa: E402

t.load_plugin(globals())
import graph_volume_explorer as gve  # noqa: E402

BONE, SOFT = (0.95, 0.9, 0.8), (0.8, 0.3, 0.3)


def masks(values, offset):
    return {"bone": values >= 300 + offset, "soft tissue": (values >= -200 + offset) & (values <= 150 + offset)}


def labels(h):
    image = gve.fetch(h, 0)
    return t.array(image, "RegionId"), t.array(image, gve.scalars_name(h))


def explore(h, offset):
    """Bone and soft tissue kept: a region whose voxels are mostly one of
    them gets its colour, every other region is deleted."""
    ids, values = labels(h)
    truth = masks(values, offset)
    lines = []
    for r in gve.region_table(h):
        inside = ids == r["RegionId"]
        n = inside.sum()
        kind = next((name for name, m in truth.items() if n and (m & inside).sum() > 0.5 * n), None)
        if kind is None:
            if r["Visible"]:
                lines.append("delete %d" % r["RegionId"])
            continue
        c = BONE if kind == "bone" else SOFT
        lines += ["color %d %g %g %g" % ((r["RegionId"],) + c), "opacity %d 1" % r["RegionId"]]
        if not r["Visible"]:
            lines.append("restore %d" % r["RegionId"])
    gve.set_operations(h, lines)
    h.UpdatePipeline()


def scores(h, offset):
    ids, values = labels(h)
    truth = masks(values, offset)
    out = {}
    for name, colour in (("bone", BONE), ("soft tissue", SOFT)):
        mine = [r["RegionId"] for r in gve.region_table(h)
                if r["Visible"] and numpy.allclose(r["Color"], colour, atol=1e-6)]
        shown = numpy.isin(ids, mine)
        m = truth[name]
        out[name] = 2.0 * (shown & m).sum() / float(shown.sum() + m.sum())
    return out


def pieces(h):
    """The regions made of voxels (components, refine)."""
    return sum(1 for r in gve.region_table(h) if r["Origin"] != "histogram")


def carry_both_ways(cranium_path, headsq_path):
    """Per direction (source, target): the carried scores, the target's own,
    the regions not found, and the pieces the source and the carried target
    hold."""
    cranium = simple.OpenDataFile(cranium_path)
    headsq = simple.OpenDataFile(headsq_path)
    folder = tempfile.mkdtemp(prefix="gve-ct-")
    volumes = {"Cranium": (cranium, 0), "headsq": (headsq, 1024)}
    # Named: a second filter created after the first one ran took the first
    # one's array as its default (seen with ParaView 5.11's pvpython).
    arrays = {"Cranium": "HU", "headsq": "ImageFile"}
    for reader in (cranium, headsq):
        reader.UpdatePipeline()
    results = {}
    for source, target in (("Cranium", "headsq"), ("headsq", "Cranium")):
        hs = HistogramHierarchy(Input=volumes[source][0], Scalars=["POINTS", arrays[source]])
        explore(hs, volumes[source][1])
        path = os.path.join(folder, source + ".gve.json")
        gve.save_exploration(hs, path)
        ht = HistogramHierarchy(Input=volumes[target][0], Scalars=["POINTS", arrays[target]])
        explore(ht, volumes[target][1])
        own = scores(ht, volumes[target][1])
        report = gve.apply_exploration(ht, path)
        results[(source, target)] = {"carried": scores(ht, volumes[target][1]), "own": own,
                                     "not found": report, "source pieces": pieces(hs),
                                     "carried pieces": pieces(ht)}
        simple.Delete(ht)
        simple.Delete(hs)
        os.remove(path)
    os.rmdir(folder)
    return results


if __name__ == "__main__":
    for (source, target), r in carry_both_ways(sys.argv[1], sys.argv[2]).items():
        print("%s -> %s: %s" % (source, target, ", ".join(
            "%s F1 %.3f (its own %.3f)" % (name, r["carried"][name], r["own"][name])
            for name in r["carried"])))
        for line in r["not found"]:
            print("    not found:", line)
