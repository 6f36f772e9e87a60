# The algorithm core: plain C++17, no VTK, no Qt.
add_library(GraphVolumeExplorerCore STATIC
  Analysis.cxx
  Evaluation.cxx
  Binning.cxx
  CellGraph.cxx
  Connectivity.cxx
  Exploration.cxx
  Heights.cxx
  HistogramShading.cxx
  Hierarchy.cxx
  LabelMapFile.cxx
  LargeBuffer.cxx
  Labeling.cxx
  Operation.cxx
  Palette.cxx
  Parallel.cxx
  RegionStatistics.cxx
  Segmentation.cxx
  Suggestion.cxx
  TransferImage.cxx
  VoxelRegions.cxx
  Weights.cxx)
add_library(GraphVolumeExplorer::Core ALIAS GraphVolumeExplorerCore)
target_compile_features(GraphVolumeExplorerCore PUBLIC cxx_std_17)
target_include_directories(GraphVolumeExplorerCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
set_target_properties(GraphVolumeExplorerCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
find_package(Threads REQUIRED)
target_link_libraries(GraphVolumeExplorerCore PUBLIC Threads::Threads)
