# LD_PRELOAD shim that lets ParaView 5.11 read .vti files where its VTK
# parses with a system expat that defers reparsing (see gve_expat_shim.c);
# scripts/gve-launch preloads it when it was built. Only such a ParaView
# needs it: a VTK with its own expat (e.g. scripts/build-paraview.sh's)
# never sees the deferral, and later VTKs turn it off themselves (VTK
# issue 19258). Debian's ParaView gets it even while the installed expat
# has no deferral yet (deb12u1): an `apt upgrade` to a backport that has it
# (deb12u5) must not break the next start. Where the function is missing,
# the shim does nothing.
get_target_property(_gve_vtk_expat VTK::expat INTERFACE_LINK_LIBRARIES)
if (VTK_VERSION VERSION_LESS "9.4" AND _gve_vtk_expat MATCHES "EXPAT::EXPAT")
  add_library(gve_expat_shim MODULE gve_expat_shim.c)
  target_link_libraries(gve_expat_shim PRIVATE ${CMAKE_DL_LIBS})
  set_target_properties(gve_expat_shim PROPERTIES
    PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
  message(STATUS "Graph Volume Explorer: the expat shim for VTK ${VTK_VERSION} with the system's expat")
endif ()
