<?xml version="1.0" ?>
<!-- Issue 24's task on the paper's Fig. 17 as a new user does it: the
     engine's internal structure alone, from the first Apply of Histogram
     Hierarchy (default start, which already leaves out the noise), in two
     dock actions: Ctrl+click the dense metal in the 3D view (the default
     camera looks down on the engine; a third of the way down the view's
     middle the inner metal is what the ray shows most), then
     Select > Show Only Selected (the outer block and the rest go).
     CheckEngineInner.py (ParaView's Python shell) then checks that the one
     region shown is the dense inner metal. Registered only where the
     shared engine CT is (../shared/data). -->
<pqevents>
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/engine_ct.nhdr" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Alphabetical" command="activate" arguments="HistogramHierarchy" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="10 regions, 1 deleted; 0 operations; selected: none" />
  <!-- 1. Ctrl+click the inner metal. -->
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mousePress" arguments="(0.5,0.3,1,1,67108864)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseRelease" arguments="(0.5,0.3,1,0,67108864)" />
  <!-- 2. Show only it. -->
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/SelectionButton/SelectionMenu" command="activate" arguments="OnlySelectedAction" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="10 regions, 9 deleted; 8 operations; selected: 4" />
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/runScriptButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/PythonShellRunScriptDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/CheckEngineInner.py" />
</pqevents>
