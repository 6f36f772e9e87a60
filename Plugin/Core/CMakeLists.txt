# The algorithm core: plain C++17, no VTK, no Qt.
add_library(GraphVolumeExplorerCore STATIC
  Analysis.cxx
  AtomicFile.cxx
  Evaluation.cxx
  Binning.cxx
  CarryOver.cxx
  ValueAlignment.cxx
  Following.cxx
  GradientBands.cxx
  CellGraph.cxx
  Communicator.cxx
  Connectivity.cxx
  Exploration.cxx
  ExplorationController.cxx
  Heights.cxx
  HistogramShading.cxx
  Hierarchy.cxx
  HistogramHierarchySession.cxx
  ImageGeometry.cxx
  LabelMapFile.cxx
  LargeBuffer.cxx
  Labeling.cxx
  Operation.cxx
  OperationSteps.cxx
  Palette.cxx
  Parallel.cxx
  PieceCentres.cxx
  PieceNeighbours.cxx
  ParallelReductions.cxx
  RayPick.cxx
  RegionStatistics.cxx
  RegionSummary.cxx
  Segmentation.cxx
  MaterialStart.cxx
  Suggestion.cxx
  TransferImage.cxx
  VolumePasses.cxx
  VoxelPieces.cxx
  VoxelRegions.cxx
  VoxelRegionStatistics.cxx
  VolumeFilePlacement.cxx
  Weights.cxx)
add_library(GraphVolumeExplorer::Core ALIAS GraphVolumeExplorerCore)
target_compile_features(GraphVolumeExplorerCore PUBLIC cxx_std_17)
target_include_directories(GraphVolumeExplorerCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
set_target_properties(GraphVolumeExplorerCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
find_package(Threads REQUIRED)
target_link_libraries(GraphVolumeExplorerCore PUBLIC Threads::Threads)
# gzip-encoded NRRD label maps (LabelMapFile.cxx), as 3D Slicer writes them.
find_package(ZLIB REQUIRED)
target_link_libraries(GraphVolumeExplorerCore PRIVATE ZLIB::ZLIB)
# The per-voxel loops of Histogram.h (instantiated by every user of the core)
# vectorise only when sqrt need not set errno; results do not change (IEEE
# square roots are correctly rounded either way, and the core never reads
# errno).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(GraphVolumeExplorerCore PUBLIC -fno-math-errno)
endif()
