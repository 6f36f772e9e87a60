# LD_PRELOAD shim that lets ParaView 5.11 read .vti files on Debian 12
# (see gve_expat_shim.c); scripts/gve-launch preloads it.
add_library(gve_expat_shim MODULE gve_expat_shim.c)
target_link_libraries(gve_expat_shim PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(gve_expat_shim PROPERTIES
  PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
