"""The first regions on a volume nobody tuned the defaults on: the default
(Materials) start hides no material as background. The container phantom
(gve_phantoms.container: a thin wall close to the air's value, an object
inside, a support) is the case where the landed start (Suggested, the k = 6
cut) hid 98 % of the wall and 99.6 % of the object with the air."""
import os
import sys

import numpy
from paraview.simple import *
import gve_testing as t

t.load_plugin(globals())
import graph_volume_explorer as gve
import gve_phantoms

values, truth = gve_phantoms.container()
out = os.environ.get("GVE_TEST_OUTPUT") or None
if out:
    os.makedirs(out, exist_ok=True)
reader = OpenDataFile(t.write_mha(values, directory=out, name="container"))
otsu = gve_phantoms.otsu_threshold(values)
foreground = values > otsu


def hidden_voxels(h):
    labels = t.array(gve.fetch(h, gve.VOLUME_PORT), "RegionId").reshape(values.shape)
    shown = [r["RegionId"] for r in gve.region_table(h) if r["Visible"]]
    return ~numpy.isin(labels, shown)


def object_core():
    # The object's voxels away from its border (every 6-neighbour object too).
    inside = truth == 2
    for axis in range(3):
        for shift in (-1, 1):
            inside &= numpy.roll(truth, shift, axis) == 2
    return inside


core = object_core()
h = HistogramHierarchy(Input=reader)
h.UpdatePipeline()
rows = gve.region_table(h)
hidden = hidden_voxels(h)
share = hidden[foreground].mean()
print("Materials: %d regions, %.1f %% of the voxels above Otsu (%.0f) hidden, object core %.1f %% hidden"
      % (len(rows), 100 * share, otsu, 100 * hidden[core].mean()))
t.check(share <= 0.05, "at most 5 %% of the foreground hidden: %.3f" % share)
# (Its voxels whose noise takes them below Otsu's threshold stay with the
# air: no value classification can tell them apart; 8 % measured.)
t.check(hidden[core].mean() <= 0.15, "the object is not background: %.3f hidden" % hidden[core].mean())
t.check(hidden[truth == 0].mean() >= 0.95, "the air is: %.3f hidden" % hidden[truth == 0].mean())
t.check(6 <= len(rows) <= 6 + 8, "the k regions and at most 8 more: %d" % len(rows))
# Hidden: the background and the regions of more air (pockets of it the
# k-cut gave regions of their own), nothing else.
t.check(len([r for r in rows if not r["Visible"]]) >= 1, "the background hidden")
air_or_wall = numpy.isin(truth, [0, 1])
t.check(air_or_wall[hidden].mean() >= 0.97,
        "what is hidden is air (or the wall inside its noise): %.3f" % air_or_wall[hidden].mean())

# The landed rule, one option away, still hides the object with the air.
h.InitialOpacities = "Suggested"
h.UpdatePipeline()
old = hidden_voxels(h)
print("Suggested: %.1f %% of the foreground hidden, object core %.1f %%"
      % (100 * old[foreground].mean(), 100 * old[core].mean()))
t.check_equal(len(gve.region_table(h)), 6, "Suggested: the k-cut")
t.check(old[core].mean() > 0.5, "Suggested hides the object (the case this test is for): %.3f"
        % old[core].mean())
t.finish()
