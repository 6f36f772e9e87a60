set(classes
  vtkHistogramHierarchy
  vtkRegionLabelMapWriter
  vtkRegionPicker
  vtkRegionTableWriter)

vtk_module_add_module(GraphVolumeExplorer::HistogramHierarchy
  FORCE_STATIC # built into the plugin library, as ParaView's examples do
  CLASSES ${classes}
  SOURCES vtkHistogramHierarchyAnalyze.cxx vtkHistogramHierarchyExplore.cxx vtkHistogramHierarchyVolume.cxx HistogramHierarchyCommunicator.cxx HistogramHierarchyHalo.cxx HistogramHierarchyPieces.cxx HistogramHierarchyTables.cxx HistogramHierarchyVoxelRegions.cxx
  PRIVATE_HEADERS HistogramHierarchyArrays.h HistogramHierarchyCommunicator.h HistogramHierarchyInternals.h HistogramHierarchyHalo.h HistogramHierarchyPieces.h HistogramHierarchyTables.h
    HistogramHierarchyVoxelRegions.h)
vtk_module_link(GraphVolumeExplorer::HistogramHierarchy
  PRIVATE GraphVolumeExplorer::Core)
