vtk_module_add_module(GraphVolumeExplorer::HistogramHierarchy
  FORCE_STATIC # built into the plugin library, as ParaView's examples do
  CLASSES vtkHistogramHierarchy
  SOURCES vtkHistogramHierarchyAnalyze.cxx vtkHistogramHierarchyExplore.cxx vtkHistogramHierarchyVolume.cxx HistogramHierarchyTables.cxx HistogramHierarchyVoxelRegions.cxx
  PRIVATE_HEADERS HistogramHierarchyInternals.h HistogramHierarchyTables.h HistogramHierarchyVoxelRegions.h)
vtk_module_link(GraphVolumeExplorer::HistogramHierarchy
  PRIVATE GraphVolumeExplorer::Core GraphVolumeExplorer::VTKAdapters)
