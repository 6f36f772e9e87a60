<?xml version="1.0" ?>
<!-- Testing/Benchmarks/benchmark_clicks.sh plays this: the Cranium, the
     first Apply (Mark.py logs the time just before it), a Ctrl+click that selects the bone region, then Delete and
     Undo six times each; the dock logs each click's times to its first and
     its full-quality image (GVE_CLICK_TIMING_LOG). -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/runScriptButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/PythonShellRunScriptDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/Wait.py" />
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/Cranium.inv3" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Alphabetical" command="activate" arguments="HistogramHierarchy" />
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/runScriptButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/PythonShellRunScriptDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/Mark.py" />
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mousePress" arguments="(0.5,0.5,1,1,67108864)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseRelease" arguments="(0.5,0.5,1,0,67108864)" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/DeleteButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/UndoButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/DeleteButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/UndoButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/DeleteButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/UndoButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/DeleteButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/UndoButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/DeleteButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/UndoButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/DeleteButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/UndoButton" command="activate" arguments="" />
</pqevents>
