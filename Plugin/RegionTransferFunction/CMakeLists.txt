vtk_module_add_module(GraphVolumeExplorer::RegionTransferFunction
  FORCE_STATIC # built into the plugin library, as ParaView's examples do
  CLASSES vtkRegionTransferFunction2D vtkTransparentSampleSkipping)
vtk_module_link(GraphVolumeExplorer::RegionTransferFunction
  PRIVATE GraphVolumeExplorer::Core)
