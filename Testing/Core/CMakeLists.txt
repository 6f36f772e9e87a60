if (NOT BUILD_TESTING)
  return ()
endif ()
find_package(GTest REQUIRED)
add_executable(GraphVolumeExplorerCoreTests
  TestBinning.cxx
  TestCommunicator.cxx
  TestHistogram.cxx
  TestRayPick.cxx
  TestRegionStatistics.cxx
  TestLabelMapFile.cxx
  TestSegmentation.cxx
  TestHierarchy.cxx
  TestExploration.cxx
  TestExplorationController.cxx
  TestHistogramHierarchySession.cxx
  TestAtomicFile.cxx
  TestMaterialStart.cxx
  TestCarryOver.cxx
  TestOperationSteps.cxx
  TestSuggestion.cxx
  TestTransferImage.cxx
  TestVoxelRegions.cxx
  TestVolumePasses.cxx
  TestVolumeFilePlacement.cxx
  TestQuality.cxx
  EvaluationSupport.cxx
  Phantom.cxx
  TestSupport.cxx)
# What the default setting achieves on the 12 phantoms today (gve-evaluate,
# docs/exploration-quality.md; 38 of their 84 structures are reachable by
# any union of cells, the twin objects by none): structures found, and found
# within one split; what the paper's rules find; and, with components and
# refine too, what every operation finds on the four smallest phantoms.
target_compile_definitions(GraphVolumeExplorerCoreTests PRIVATE
  GVE_QUALITY_MIN_FOUND=33 GVE_QUALITY_MIN_WITHIN_ONE=31 GVE_QUALITY_PAPER_FOUND=19
  GVE_QUALITY_OPERATIONS_FOUND=23 GVE_QUALITY_OPERATIONS_WITHIN_ONE=19)
target_link_libraries(GraphVolumeExplorerCoreTests PRIVATE GraphVolumeExplorer::Core GTest::gtest GTest::gtest_main ZLIB::ZLIB)
include(GoogleTest)
gtest_discover_tests(GraphVolumeExplorerCoreTests TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)

find_package(ZLIB REQUIRED)
add_executable(gve-benchmark ../Benchmarks/BenchmarkCore.cxx TestSupport.cxx VolumeFile.cxx)
target_include_directories(gve-benchmark PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(gve-benchmark PRIVATE GraphVolumeExplorer::Core ZLIB::ZLIB)

add_executable(gve-evaluate ../Benchmarks/EvaluatePhantoms.cxx EvaluationSupport.cxx Phantom.cxx VolumeFile.cxx)
target_include_directories(gve-evaluate PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(gve-evaluate PRIVATE GraphVolumeExplorer::Core ZLIB::ZLIB)
