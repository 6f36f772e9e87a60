cmake_minimum_required(VERSION 3.16)
project(GraphVolumeExplorer VERSION 0.1.0 LANGUAGES C CXX)

if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # Debian's ParaView is an -O0 Debug build; ours must not be.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(BUILD_TESTING "Build the tests" ON)
option(GVE_BUILD_PLUGIN "Build the ParaView plugin (needs ParaView); OFF builds only the core" ON)
option(GVE_BUILD_WIDGETS "Build the Qt dock widgets when ParaView has Qt; OFF proves the server part stands alone" ON)
option(BUILD_SHARED_LIBS "Build shared libraries (ParaView plugins must)" ON)

include(GNUInstallDirs)
if (BUILD_TESTING)
  include(CTest)
  enable_testing()
endif ()

add_subdirectory(Plugin/Core)
add_subdirectory(Testing/Core)

if (GVE_BUILD_PLUGIN)
  find_package(ParaView REQUIRED)
  add_subdirectory(Tools/ExpatShim)
  set(GVE_WITH_WIDGETS OFF)
  if (GVE_BUILD_WIDGETS AND PARAVIEW_USE_QT)
    set(GVE_WITH_WIDGETS ON)
  endif ()

  # Where ParaViewTesting's helpers put their outputs (as ParaView's
  # Examples/Plugins/ElevationFilter sets them).
  set(_vtk_build_TEST_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")
  set(_vtk_build_TEST_FILE_DIRECTORY "${CMAKE_BINARY_DIR}/Testing")

  # The manifest is the top-level paraview.plugin (the product's card);
  # Plugin/paraview.plugin links to it, so that paraview_plugin_build adds
  # Plugin/ (the directory of the scanned file) as the plugin's directory.
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS plugins
    ENABLE_BY_DEFAULT ON
    HIDE_PLUGINS_FROM_CACHE ON)
  paraview_plugin_build(
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
    PLUGINS ${plugins}
    # ParaView 5.11 writes the AUTOLOAD flags only into this XML (beside the
    # plugin directories): list it in PV_PLUGIN_CONFIG_FILE, or open it in
    # the Plugin Manager, and the plugin loads at start-up.
    PLUGINS_FILE_NAME "GraphVolumeExplorer.plugins.xml"
    AUTOLOAD ${plugins})

  if (BUILD_TESTING)
    add_subdirectory(Testing/ITK)
    add_subdirectory(Testing/Python)
    if (GVE_WITH_WIDGETS)
      add_subdirectory(Testing/Package)
    endif ()
    if (GVE_WITH_WIDGETS)
      add_subdirectory(Testing/GUI)
    endif ()
  endif ()
endif ()
