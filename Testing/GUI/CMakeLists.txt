# GUI tests: ParaView's XML event playback (QtTesting) drives the real dock
# in a real ParaView client under Xvfb. Clicks in the histogram are widget
# pixels, so the test fixes the screen size (the dock's layout follows it).
find_program(GVE_PARAVIEW paraview REQUIRED)
find_program(GVE_XVFB_RUN xvfb-run REQUIRED)
set(gve_gui_dir "${CMAKE_BINARY_DIR}/Testing/Temporary/GUI")
add_test(NAME gui.ExploreInDock
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.sh ${gve_gui_dir})
set_tests_properties(gui.ExploreInDock PROPERTIES
  TIMEOUT 300
  ENVIRONMENT "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:GraphVolumeExplorer>;GVE_CRANIUM=${GVE_CRANIUM}")
# Issue 24's task: the Cranium's skull alone in three dock actions from the
# first Apply (Ctrl+click it in the 3D view, Pieces, Show Only Selected).
add_test(NAME gui.SkullInThreeActions
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.sh ${gve_gui_dir}/Skull SkullInThreeActions.xml)
set_tests_properties(gui.SkullInThreeActions PROPERTIES
  TIMEOUT 300
  ENVIRONMENT "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:GraphVolumeExplorer>;GVE_CRANIUM=${GVE_CRANIUM}")
# The same task on the paper's Fig. 17 (the engine's internal structure
# alone, in two dock actions), where the shared engine CT is.
if (GVE_DATA_DIR AND EXISTS "${GVE_DATA_DIR}/engine_ct.nhdr")
  add_test(NAME gui.Shared.EngineInnerStructure
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.sh ${gve_gui_dir}/Engine EngineInnerStructure.xml)
  set_tests_properties(gui.Shared.EngineInnerStructure PROPERTIES
    TIMEOUT 300
    ENVIRONMENT "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:GraphVolumeExplorer>;GVE_CRANIUM=${GVE_CRANIUM};GVE_GUI_DATA_ROOT=${GVE_DATA_DIR}")
endif ()
