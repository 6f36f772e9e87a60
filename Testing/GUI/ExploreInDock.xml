<?xml version="1.0" ?>
<!-- Drives the real Histogram Explorer dock in a real ParaView client:
     open Debian's Cranium CT, apply Histogram Hierarchy, click cells,
     restore and delete, split, undo with Edit > Undo, and check what the
     dock reports; then CheckNativeBehaviour.py (run in ParaView's Python
     shell) checks the views, the representations and a saved state file. -->
<pqevents>
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/Cranium.inv3" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Alphabetical" command="activate" arguments="HistogramHierarchy" />
  <!-- The clicks below were recorded on the Suggested start (the k = 6 cut). -->
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/runScriptButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/PythonShellRunScriptDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/UseSuggestedStart.py" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <!-- The suggested start: the air (region 0) starts deleted. -->
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 1 deleted; 0 operations; selected: none" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/SplitButton" property="enabled" arguments="false" />

  <!-- Low value, low gradient: the air around the head (region 0). -->
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/Splitter/HistogramCellsView" command="mousePress" arguments="1,1,0,62,232" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/Splitter/HistogramCellsView" command="mouseRelease" arguments="1,0,0,62,232" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 1 deleted; 0 operations; selected: 0" />
  <!-- A deleted region can be restored, not deleted again: no error popup. -->
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/DeleteButton" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/RestoreButton" property="enabled" arguments="true" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/RestoreButton" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 0 deleted; 1 operation; selected: 0" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/RestoreButton" property="enabled" arguments="false" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/DeleteButton" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 1 deleted; 2 operations; selected: 0" />

  <!-- Ctrl+click adds region 1 (soft tissue, about 0 HU) to the selection; split both: what splits off the deleted air is shown (8 regions, 1 deleted). -->
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/Splitter/HistogramCellsView" command="mousePress" arguments="1,1,67108864,131,232" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/Splitter/HistogramCellsView" command="mouseRelease" arguments="1,0,67108864,131,232" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 1 deleted; 2 operations; selected: 0 1" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/SplitButton" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="8 regions, 1 deleted; 4 operations; selected: 2 87" />
  <!-- The dock's Undo takes back the whole click (both splits), Redo redoes both. -->
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/UndoButton" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 1 deleted; 2 operations; selected: 0 1" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/RedoButton" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="8 regions, 1 deleted; 4 operations; selected: 2 87" />

  <!-- ParaView's own Edit > Undo takes the split back. -->
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_Edit" />
  <pqevent object="pqClientMainWindow/menubar/menu_Edit" command="activate" arguments="actionEditUndo" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 1 deleted; 2 operations; selected: 0 1" />

  <!-- The dock's own Undo / Redo walk the operation list; Reset clears it. -->
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/UndoButton" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 0 deleted; 1 operation; selected: 0 1" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/RedoButton" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 1 deleted; 2 operations; selected: 0 1" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/ResetButton" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 1 deleted; 0 operations; selected: 0 1" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/ResetButton" property="enabled" arguments="false" />

  <!-- Only Selected (air and soft tissue) in one step, Invert Selection, and one Undo back. -->
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/SelectionButton/SelectionMenu" command="activate" arguments="OnlySelectedAction" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 4 deleted; 5 operations; selected: 0 1" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/SelectionButton/SelectionMenu" command="activate" arguments="InvertSelectionAction" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 4 deleted; 5 operations; selected: 4 6 7 97" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/UndoButton" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 1 deleted; 0 operations; selected: 4 6 7 97" />

  <!-- Beyond the histogram: the bone (region 6, about 550 HU) into its 3D
       pieces; the largest becomes region 1919 (the skull without the
       scanner's headrest). Edit > Undo takes it back like any operation. -->
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/Splitter/HistogramCellsView" command="mousePress" arguments="1,1,0,219,232" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/Splitter/HistogramCellsView" command="mouseRelease" arguments="1,0,0,219,232" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 1 deleted; 0 operations; selected: 6" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/ComponentsButton" property="enabled" arguments="true" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/ComponentsButton" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="7 regions, 1 deleted; 1 operation; selected: 1919" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_Edit" />
  <pqevent object="pqClientMainWindow/menubar/menu_Edit" command="activate" arguments="actionEditUndo" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 1 deleted; 0 operations; selected: 6" />

  <!-- A new k re-cuts the hierarchy without recomputing it. -->
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/RegionCountSpinBox" command="set_int" arguments="8" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="8 regions, 1 deleted; 0 operations; selected: 6" />

  <!-- Flat regions and back: the check below finds the shaded rendering again, in one representation. -->
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/FlatRegionsCheckBox" command="set_boolean" arguments="true" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/FlatRegionsCheckBox" command="set_boolean" arguments="false" />

  <!-- A colleague's exploration file (written as Python writes them): k 7, the air restored. -->
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/ExplorationFilesButton/ExplorationFilesMenu" command="activate" arguments="LoadExplorationAction" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/LoadExplorationDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/colleague.json" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/RegionCountSpinBox" property="value" arguments="7" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="7 regions, 0 deleted; 1 operation; selected: 6" />
  <!-- Loaded means applied and drawn: nothing left for Apply (the view was stale until dragged). -->
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock" property="fileMessage" arguments="Loaded the exploration (1 operation) from @GUI_DIR@/colleague.json" />
  <!-- Save it again and export the regions for 3D Slicer; the Python check reads both. -->
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/ExplorationFilesButton/ExplorationFilesMenu" command="activate" arguments="SaveExplorationAction" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/SaveExplorationDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/exploration.json" />
  <!-- Each file action says what it wrote, in ParaView's status bar. -->
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock" property="fileMessage" arguments="Saved the exploration (1 operation) to @GUI_DIR@/exploration.json" />
  <!-- Carried back onto the same volume (Apply Exploration): the same regions, no operations. -->
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/ExplorationFilesButton/ExplorationFilesMenu" command="activate" arguments="ApplyExplorationAction" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/ApplyExplorationDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/exploration.json" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock" property="fileMessage" arguments="Applied the exploration from @GUI_DIR@/exploration.json to this volume" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/ExplorationFilesButton/ExplorationFilesMenu" command="activate" arguments="ExportAction" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/ExportRegionsDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/regions.seg.nrrd" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock" property="fileMessage" arguments="Exported 7 visible regions to @GUI_DIR@/regions.seg.nrrd" />

  <!-- Views, representations and the state file, checked in Python. -->
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/runScriptButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/PythonShellRunScriptDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/CheckNativeBehaviour.py" />
</pqevents>
