# GUI tests: ParaView's XML event playback (QtTesting) drives the real dock
# in a real ParaView client under Xvfb. Clicks in the histogram are widget
# pixels, so the test fixes the screen size (the dock's layout follows it).
find_program(GVE_PARAVIEW paraview REQUIRED)
find_program(GVE_XVFB_RUN xvfb-run REQUIRED)
set(gve_gui_dir "${CMAKE_BINARY_DIR}/Testing/Temporary/GUI")
file(MAKE_DIRECTORY "${gve_gui_dir}")
add_test(NAME gui.ExploreInDock
  COMMAND ${GVE_XVFB_RUN} -a -s "-screen 0 1280x1024x24"
    ${GVE_PARAVIEW} --dr
      --test-script=${CMAKE_CURRENT_SOURCE_DIR}/ExploreInDock.xml
      --test-directory=${gve_gui_dir}
      --exit)
set_tests_properties(gui.ExploreInDock PROPERTIES
  TIMEOUT 300
  ENVIRONMENT "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:GraphVolumeExplorer>;PARAVIEW_DATA_ROOT=${GVE_DATA_DIR}")
