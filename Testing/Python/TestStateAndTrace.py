"""Operations survive a .pvsm state file, and a Python trace records them."""
import os
import tempfile

import numpy
from paraview import smtrace
from paraview.simple import *

import gve_testing as t

t.load_plugin(globals())
import graph_volume_explorer as gve

reader = OpenDataFile(t.cranium())
h = HistogramHierarchy(Input=reader)
h.NumberOfRegions = 7
h.InitialOpacities = "Opaque"
h.Operations = ["split 0", "delete 1", "color 3 1 0 0.5", "opacity 3 0.25"]
h.UpdatePipeline()
expected_labels = t.array(gve.fetch(h, 0), "RegionId")
expected_rows = gve.region_table(h)

state = os.path.join(tempfile.mkdtemp(prefix="gve-state-"), "exploration.pvsm")
SaveState(state)
text = open(state).read()
t.check("delete 1" in text and "opacity 3 0.25" in text, "state file holds the operations")
# The histogram summaries are information, not state: a .pvsm of one
# exploration stays small (it was 5.9 MB when they were saved).
t.check(os.path.getsize(state) < 200 * 1024, "state file is %d bytes (< 200 kB)" % os.path.getsize(state))
t.check("HistogramCounts" not in text and "HistogramRegions" not in text,
        "information-only summaries are not saved in the state")

ResetSession()
t.load_plugin(globals())
LoadState(state)
restored = FindSource("HistogramHierarchy1")
t.check(restored is not None, "filter restored from the state file")
if restored is not None:
    restored.UpdatePipeline()
    t.check_equal(list(restored.Operations), ["split 0", "delete 1", "color 3 1 0 0.5", "opacity 3 0.25"],
                  "operations restored")
    t.check_equal(restored.NumberOfRegions, 7, "k restored")
    t.check(numpy.array_equal(t.array(gve.fetch(restored, 0), "RegionId"), expected_labels), "same labels")
    t.check_equal(gve.region_table(restored), expected_rows, "same regions, colours and opacities")

# A trace of an exploration records the operations as a property.
h2 = HistogramHierarchy(Input=GetActiveSource())
smtrace.start_trace()
gve.apply_operations(h2, "split 0")
trace = smtrace.stop_trace()
t.check("Operations = ['split 0']" in trace, "trace records the operations:\n" + trace)

t.finish()
