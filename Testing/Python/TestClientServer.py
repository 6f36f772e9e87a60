"""A pvpython client against a real pvserver: histogram, tables, operations
and errors reach the client through ParaView's own mechanisms."""
import os
import tempfile

import numpy
from paraview import servermanager
from paraview.simple import *

import gve_testing as t

url = os.environ["GVE_SERVER_URL"]
ranks = int(os.environ.get("GVE_SERVER_RANKS", "1"))
host, port = url[len("cs://"):].split(":")
Connect(host, int(port))
t.check(servermanager.ActiveConnection.IsRemote(), "connected to a remote server")
t.check_equal(servermanager.ActiveConnection.GetNumberOfDataPartitions(), ranks, "server ranks")
t.load_plugin(globals())
import graph_volume_explorer as gve

# The server runs on this machine, so it reads the volume the client writes:
# a generated phantom as NRRD + raw, which the NRRD reader splits over ranks.
n = 48
header = t.write_nrrd(t.phantom(n))
h = HistogramHierarchy(Input=OpenDataFile(header))
h.UpdatePipeline()
rows = gve.region_table(h)
t.check_equal(len(rows), 6, "six regions reach the client")
t.check_equal(sum(r["VoxelCount"] for r in rows), n ** 3, "voxel counts")
histogram = gve.fetch(h, gve.HISTOGRAM_PORT)
t.check_equal(histogram.GetDimensions(), (256, 256, 1), "histogram reaches the client")
t.check_equal(int(t.array(histogram, "Count").sum()), n ** 3, "histogram counts")
joins = gve.fetch(h, gve.HIERARCHY_PORT)
t.check(joins.GetNumberOfRows() > 0, "hierarchy reaches the client")

# Operations through the proxy property, errors through the information property.
h.Operations = ["split 0", "delete 1", "split 424242"]
h.UpdatePipeline()
t.check_equal(len(gve.region_table(h)), 7, "split applied on the server")
t.check(not [r for r in gve.region_table(h) if r["RegionId"] == 1][0]["Visible"], "delete applied")
h.UpdatePropertyInformation()
errors = list(h.GetProperty("OperationErrors"))
t.check_equal(len(errors), 1, "one bad line")
t.check(errors and errors[0].startswith("line 3"), "error names line 3: %r" % errors)

# Split + join restores the labels, seen from the client.
h.Operations = []
h.UpdatePipeline()
before = t.array(gve.fetch(h, 0), "RegionId")
h.Operations = ["split 0", "join 0"]
h.UpdatePipeline()
t.check(numpy.array_equal(before, t.array(gve.fetch(h, 0), "RegionId")), "split + join round trip")

# The statistics CSV is written by the server (where the filter runs), in
# the table's column order, whole or not at all. Through ParaView's own CSV
# writer a server of several ranks wrote the columns sorted by name and
# truncated an earlier file before failing.
out = tempfile.mkdtemp(prefix="gve-cs-statistics-")
served = os.path.join(out, "served.csv")
gve.save_statistics(h, served)
with open(served) as f:
    served_text = f.read()
t.check(served_text.startswith('"CellId","RegionId","Active","Visible"'),
        "the CSV's columns in the table's order (not sorted by name): %r" % served_text[:60])
for bad, cause in ((os.path.join(out, "no-folder", "x.csv"), "no-folder"), (out + "/dir.csv", "directory")):
    if cause == "directory":
        os.mkdir(bad)
    try:
        gve.save_statistics(h, bad)
        t.check(False, "save_statistics to %s raised nothing" % bad)
    except OSError as e:
        t.check(bad in str(e) and cause in str(e), "the error names the file and the cause: %s" % e)
t.check_equal(sorted(os.listdir(out)), ["dir.csv", "served.csv"], "files after the failed writes")
operations = list(h.Operations)
Disconnect()

# The same table in one process (a built-in session) gives the same bytes.
Connect()
t.load_plugin(globals())
h = HistogramHierarchy(Input=OpenDataFile(header))
h.Operations = operations
local = os.path.join(out, "local.csv")
gve.save_statistics(h, local)
with open(local) as f:
    t.check(f.read() == served_text, "the server's CSV (%d ranks) is the one process's" % ranks)
t.finish()
