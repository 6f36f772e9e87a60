# Client-side rules on server-manager proxies that the dock and the Python
# module share: the dock calls them in C++, Python through the client-only
# proxies of ServerManager/RegionSession.xml (Debian's ParaView has no
# Python wrapper generator for plugins, so the proxy is the way in).
vtk_module_add_module(GraphVolumeExplorer::RegionSession
  FORCE_STATIC # built into the plugin library, as ParaView's examples do
  CLASSES vtkSMExplorationFileHelper vtkSMRegionRenderingHelper vtkRegionOperationLine
  SOURCES ExplorationRecord.cxx
  PRIVATE_HEADERS ExplorationRecord.h RegionSessionProxies.h)
vtk_module_link(GraphVolumeExplorer::RegionSession
  PRIVATE GraphVolumeExplorer::Core)
