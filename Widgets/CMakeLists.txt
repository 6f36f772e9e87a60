# Client-side Qt parts, built only when ParaView has Qt (see the top level).
paraview_plugin_add_dock_window(
  CLASS_NAME pqHistogramExplorerDock
  DOCK_AREA Right
  INTERFACES dock_interfaces
  SOURCES dock_sources)

set(widget_sources
  "${CMAKE_CURRENT_SOURCE_DIR}/pqExplorationFiles.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/pqExplorationFiles.h"
  "${CMAKE_CURRENT_SOURCE_DIR}/pqHierarchyTracker.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/pqHierarchyTracker.h"
  "${CMAKE_CURRENT_SOURCE_DIR}/pqHistogramCellsView.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/pqHistogramCellsView.h"
  "${CMAKE_CURRENT_SOURCE_DIR}/pqHistogramExplorerDock.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/pqHistogramExplorerDock.h"
  "${CMAKE_CURRENT_SOURCE_DIR}/pqHistogramExplorerDockFiles.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/pqHistogramHierarchySnapshot.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/pqHistogramHierarchySnapshot.h"
  "${CMAKE_CURRENT_SOURCE_DIR}/pqRegionPicking.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/pqRegionPicking.h"
  "${CMAKE_CURRENT_SOURCE_DIR}/pqRegionRendering.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/pqRegionRendering.h"
  "${CMAKE_CURRENT_SOURCE_DIR}/pqRegionTable.cxx"
  "${CMAKE_CURRENT_SOURCE_DIR}/pqRegionTable.h"
  "${CMAKE_CURRENT_SOURCE_DIR}/pqStatusLine.h")
set(ui_files ${ui_files} "${CMAKE_CURRENT_SOURCE_DIR}/pqHistogramExplorerDock.ui" PARENT_SCOPE)

set(interfaces ${interfaces} ${dock_interfaces} PARENT_SCOPE)
set(sources ${sources} ${dock_sources} ${widget_sources} PARENT_SCOPE)
