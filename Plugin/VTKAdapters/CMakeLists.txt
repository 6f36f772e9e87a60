# The layer between VTK and the core that every VTK class of the plugin
# shares (TTK's ttkAlgorithm/ttkUtils in the same role): the one adapter over
# vtkMultiProcessController, the piece borders exchanged between ranks, the
# core's views of VTK arrays and images, and the output arrays. A plain
# static library, not a VTK module: it has no VTK classes to wrap.
add_library(GraphVolumeExplorerVTKAdapters STATIC
  ArrayAdapters.h
  ControllerCommunicator.cxx ControllerCommunicator.h
  ImageAdapters.cxx ImageAdapters.h
  PieceBorders.cxx PieceBorders.h
  PieceMasks.cxx PieceMasks.h)
add_library(GraphVolumeExplorer::VTKAdapters ALIAS GraphVolumeExplorerVTKAdapters)
set_target_properties(GraphVolumeExplorerVTKAdapters PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(GraphVolumeExplorerVTKAdapters PUBLIC
  "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(GraphVolumeExplorerVTKAdapters
  PUBLIC
    GraphVolumeExplorer::Core
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::ParallelCore)
