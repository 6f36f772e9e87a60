"""A pvpython client against a real pvserver: histogram, tables, operations
and errors reach the client through ParaView's own mechanisms."""
import os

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

Disconnect()
t.finish()
