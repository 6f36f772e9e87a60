# What reads vtkHistogramHierarchy's label image: the label-map and
# region-table writers (File > Save Data) and the picker of a region at a
# pixel of the 3D view.
vtk_module_add_module(GraphVolumeExplorer::RegionOutputs
  FORCE_STATIC # built into the plugin library, as ParaView's examples do
  CLASSES vtkRegionLabelMapWriter vtkRegionPicker vtkRegionTableWriter)
vtk_module_link(GraphVolumeExplorer::RegionOutputs
  PRIVATE GraphVolumeExplorer::Core GraphVolumeExplorer::VTKAdapters)
