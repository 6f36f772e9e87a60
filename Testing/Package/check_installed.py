"""What a user of the installed .deb relies on, run by a ParaView program
started with no environment variables (TestDebianPackage.sh):

  check_installed.py builtin DIR            pvpython / pvbatch
  check_installed.py client DIR HOST:PORT  pvpython connected to a pvserver
  check_installed.py gui DIR RESULT_FILE   paraview --script (writes RESULT_FILE;
                                        a wrapper sets sys.argv, which the
                                        GUI's --script does not pass)

DIR: the package's plugin folder, where the plugin must be loaded from.
Checks: the plugin is listed and loaded where the filter runs (and on the
client), marked auto-load, loadable by name with LoadDistributedPlugin, its
Python module imports, and the filter computes regions on a small volume.
"""
import os
import sys
import traceback

from paraview import servermanager as sm
from paraview import simple

NAME = "GraphVolumeExplorer"
mode = sys.argv[1] if len(sys.argv) > 1 else "builtin"


def plugin_entry(info):
    for i in range(info.GetNumberOfPlugins()):
        if info.GetPluginName(i) == NAME:
            return info.GetPluginFileName(i), bool(info.GetPluginLoaded(i)), bool(info.GetAutoLoad(i))
    return None


def check():
    if mode == "client":
        host, port = sys.argv[3].rsplit(":", 1)
        if simple.Connect(host, int(port)) is None:
            raise RuntimeError("cannot connect to the pvserver at " + sys.argv[3])
    plm = sm.vtkSMProxyManager.GetProxyManager().GetPluginManager()
    places = {"client": plm.GetLocalInformation()}
    if sm.ActiveConnection.IsRemote():
        places["server"] = plm.GetRemoteInformation(sm.ActiveConnection.Session)
    expected = sys.argv[2]
    for place, info in places.items():
        entry = plugin_entry(info)
        assert entry is not None, "%s: %s is not listed" % (place, NAME)
        filename, loaded, auto_load = entry
        assert loaded, "%s: %s is listed (%s) but not loaded" % (place, NAME, filename)
        # The GUI's plugin manager shows its own per-user Auto Load flag
        # (off until the user ticks it); the package's list loads the plugin
        # at every start all the same, which "loaded" checked.
        assert auto_load or mode == "gui", "%s: %s is not marked auto-load" % (place, NAME)
        assert os.path.realpath(filename).startswith(os.path.realpath(expected)), \
            "%s: loaded from %s, not from the package's %s" % (place, filename, expected)
    # By name, as a script written for a ParaView with the plugin installed
    # does. Only on the client: ParaView 5.11 reports a remote load of a
    # plugin the server has already loaded as a failure (vtkPVPluginLoader
    # returns early without setting its Loaded flag, which the remote loader
    # proxy reads), for any auto-loaded plugin; the listing above checked
    # the server.
    simple.LoadDistributedPlugin(NAME, remote=False, ns=globals())
    import graph_volume_explorer as gve  # the module inside the plugin

    source = simple.Wavelet(WholeExtent=[0, 31, 0, 31, 0, 31])
    h = simple.HistogramHierarchy(Input=source)
    h.Scalars = ["POINTS", "RTData"]
    h.UpdatePipeline()
    regions = len(gve.region_table(h))
    assert regions > 0, "the filter gave no regions"
    return "ok %s regions=%d places=%s" % (mode, regions, ",".join(sorted(places)))


if mode == "gui":
    # The GUI's Python shell: an exception must not stop the test from
    # learning the outcome, so it goes to the result file.
    try:
        result = check()
    except Exception:
        result = "failed\n" + traceback.format_exc()
    with open(sys.argv[3] + ".tmp", "w") as f:
        f.write(result + "\n")
    os.replace(sys.argv[3] + ".tmp", sys.argv[3])
else:
    print(check())
