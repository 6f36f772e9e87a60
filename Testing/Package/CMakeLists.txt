# The Debian package of scripts/package.sh, installed and removed in a
# scratch root (TestDebianPackage.sh). Only against Debian's own ParaView, the
# one the package is for: a ParaView built from source has no .deb to match.
find_program(GVE_DPKG_DEB dpkg-deb)
find_program(GVE_DPKG_QUERY dpkg-query)
set(gve_debian_paraview OFF)
if (GVE_DPKG_DEB AND GVE_DPKG_QUERY AND EXISTS /usr/bin/paraview AND EXISTS /usr/bin/pvserver)
  execute_process(COMMAND dpkg -S "${ParaView_DIR}"
    RESULT_VARIABLE gve_dpkg_owner OUTPUT_QUIET ERROR_QUIET)
  if (gve_dpkg_owner EQUAL 0)
    set(gve_debian_paraview ON)
  endif ()
endif ()
if (gve_debian_paraview)
  add_test(NAME package.Debian
    COMMAND ${PROJECT_SOURCE_DIR}/Testing/run_with_xvfb.sh
      ${CMAKE_CURRENT_SOURCE_DIR}/TestDebianPackage.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(package.Debian PROPERTIES TIMEOUT 600)
else ()
  message(STATUS "package.Debian not registered: ParaView (${ParaView_DIR}) is not Debian's")
endif ()
