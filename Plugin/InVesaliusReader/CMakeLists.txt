vtk_module_add_module(GraphVolumeExplorer::InVesaliusReader
  FORCE_STATIC
  CLASSES vtkInVesaliusReader
  SOURCES InVesaliusProject.cxx
  PRIVATE_HEADERS InVesaliusProject.h)
