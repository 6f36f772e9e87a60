# The VTK-to-core layer the plugin's modules share (before the modules that
# link it are built by paraview_add_plugin).
add_subdirectory(VTKAdapters)

set(interfaces)
set(sources)
set(ui_files)
if (GVE_WITH_WIDGETS)
  add_subdirectory("${PROJECT_SOURCE_DIR}/Widgets" "${CMAKE_CURRENT_BINARY_DIR}/Widgets")
endif ()

set(required_on_client)
if (GVE_WITH_WIDGETS)
  set(required_on_client REQUIRED_ON_CLIENT)
endif ()

paraview_add_plugin(GraphVolumeExplorer
  REQUIRED_ON_SERVER
  ${required_on_client}
  VERSION "${PROJECT_VERSION}"
  MODULES
    GraphVolumeExplorer::HistogramHierarchy
    GraphVolumeExplorer::RegionOutputs
    GraphVolumeExplorer::RegionTransferFunction
    GraphVolumeExplorer::InVesaliusReader
    GraphVolumeExplorer::RegionSession
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/HistogramHierarchy/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/RegionOutputs/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/RegionTransferFunction/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/InVesaliusReader/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/RegionSession/vtk.module"
  SERVER_MANAGER_XML
    "${PROJECT_SOURCE_DIR}/ServerManager/HistogramHierarchy.xml"
    "${PROJECT_SOURCE_DIR}/ServerManager/RegionTransferFunction2D.xml"
    "${PROJECT_SOURCE_DIR}/ServerManager/InVesaliusReader.xml"
    "${PROJECT_SOURCE_DIR}/ServerManager/RegionLabelMapWriter.xml"
    "${PROJECT_SOURCE_DIR}/ServerManager/RegionPicker.xml"
    "${PROJECT_SOURCE_DIR}/ServerManager/RegionTableWriter.xml"
    "${PROJECT_SOURCE_DIR}/ServerManager/RegionSession.xml"
  PYTHON_MODULES graph_volume_explorer.py
  UI_INTERFACES ${interfaces}
  UI_FILES ${ui_files}
  SOURCES ${sources})

if (GVE_WITH_WIDGETS)
  target_link_libraries(GraphVolumeExplorer
    PRIVATE
      ParaView::pqApplicationComponents
      ParaView::pqComponents
      ParaView::pqCore
      ParaView::RemotingServerManager
      ParaView::RemotingViews
      VTK::CommonCore
      GraphVolumeExplorer::Core
      GraphVolumeExplorer::RegionSession)
  target_include_directories(GraphVolumeExplorer PRIVATE
    "${PROJECT_SOURCE_DIR}/Widgets" "${CMAKE_CURRENT_BINARY_DIR}/Widgets")
endif ()
