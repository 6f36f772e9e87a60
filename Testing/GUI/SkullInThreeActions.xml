<?xml version="1.0" ?>
<!-- Issue 24's task as a new user does it: the Cranium's skull alone, from
     the first Apply of Histogram Hierarchy (default start), in three dock
     actions: Ctrl+click the skull in the 3D view (it selects the bone
     region), Pieces (its largest 3D connected piece becomes a region of its
     own, and is selected), Select > Show Only Selected. CheckSkullAlone.py
     (ParaView's Python shell) then checks that the one region shown is the
     skull and saves a state with a camera of its own; after Edit > Reset
     Session and File > Load State, CheckRestoredSkull.py checks the
     restored picture. -->
<pqevents>
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/Cranium.inv3" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Alphabetical" command="activate" arguments="HistogramHierarchy" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="9 regions, 1 deleted; 0 operations; selected: none" />
  <!-- 1. Ctrl+click the top of the skull, in the middle of the view (the
       default camera looks down on the head). -->
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mousePress" arguments="(0.5,0.5,1,1,67108864)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseRelease" arguments="(0.5,0.5,1,0,67108864)" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="9 regions, 1 deleted; 0 operations; selected: 6; picked 6 (84 % of the pixel)" />
  <!-- 2. Pieces (N = 1): the skull apart from the headrest and the rest. -->
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/ComponentsButton" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="10 regions, 1 deleted; 1 operation; selected: 1919" />
  <!-- 3. Show only it. -->
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/SelectionButton/SelectionMenu" command="activate" arguments="OnlySelectedAction" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="10 regions, 9 deleted; 9 operations; selected: 1919" />
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/runScriptButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/PythonShellRunScriptDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/CheckSkullAlone.py" />
  <!-- The dock follows the session: after Edit > Reset Session (ParaView
       5.11's actionDelete_All, Ctrl+R; it used to read "Delete All") it
       shows no filter and offers no action; after a state file is loaded
       it shows the filter the file made, with its exploration. -->
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_Edit" />
  <pqevent object="pqClientMainWindow/menubar/menu_Edit" command="activate" arguments="actionDelete_All" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/TitleLabel" property="text" arguments="No Histogram Hierarchy filter" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="Open a volume and Apply it, then Filters &gt; Graph Volume Explorer &gt; Histogram Hierarchy" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/ComponentsButton" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/UndoButton" property="enabled" arguments="false" />
  <!-- File > Load State, as a user does (its options dialog: the data files
       as the state names them). -->
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_File" />
  <pqevent object="pqClientMainWindow/menubar/menu_File" command="activate" arguments="actionFileLoadServerState" />
  <pqevent object="pqClientMainWindow/FileLoadServerStateDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/skull.pvsm" />
  <pqevent object="LoadStateOptionsDialog/widget/OKButton" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/TitleLabel" property="text" arguments="&lt;b&gt;HistogramHierarchy1&lt;/b&gt;" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="10 regions, 9 deleted; 9 operations; selected: none" />
  <!-- Once the GUI has gone on: the state's picture as it was saved (its
       camera), with the transparent-sample skipping. -->
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/runScriptButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/PythonShellRunScriptDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/CheckRestoredSkull.py" />
</pqevents>
