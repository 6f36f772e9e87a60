<?xml version="1.0" ?>
<!-- Drives the real Histogram Explorer dock in a real ParaView client:
     open a CT, apply Histogram Hierarchy, click cells, delete, split,
     undo with Edit > Undo, and check what the dock reports and shows. -->
<pqevents>
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/headsq_ct.mha" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Alphabetical" command="activate" arguments="HistogramHierarchy" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 0 deleted; 0 operations; selected: none" />

  <!-- Low value, low gradient: the air around the head (region 0). -->
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/Splitter/HistogramCellsView" command="mousePress" arguments="1,1,0,62,258" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/Splitter/HistogramCellsView" command="mouseRelease" arguments="1,0,0,62,258" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 0 deleted; 0 operations; selected: 0" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/DeleteButton" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 1 deleted; 1 operations; selected: 0" />

  <!-- Ctrl+click adds region 1 (soft tissue) to the selection; split both. -->
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/Splitter/HistogramCellsView" command="mousePress" arguments="1,1,67108864,160,258" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/Splitter/HistogramCellsView" command="mouseRelease" arguments="1,0,67108864,160,258" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 1 deleted; 1 operations; selected: 0 1" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/SplitButton" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="8 regions, 1 deleted; 3 operations; selected: 0 1" />

  <!-- ParaView's own Edit > Undo takes the split back. -->
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_Edit" />
  <pqevent object="pqClientMainWindow/menubar/menu_Edit" command="activate" arguments="actionEditUndo" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 1 deleted; 1 operations; selected: 0 1" />

  <!-- The dock's own Undo / Redo walk the operation list; Reset clears it. -->
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/UndoButton" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 0 deleted; 0 operations; selected: 0 1" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/RedoButton" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 1 deleted; 1 operations; selected: 0 1" />
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/ResetButton" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="6 regions, 0 deleted; 0 operations; selected: 0 1" />

  <!-- A new k re-cuts the hierarchy without recomputing it. -->
  <pqevent object="pqClientMainWindow/pqHistogramExplorerDock/Body/RegionCountSpinBox" command="set_int" arguments="8" />
  <pqcheck object="pqClientMainWindow/pqHistogramExplorerDock/Body/StatusLabel" property="text" arguments="8 regions, 0 deleted; 0 operations; selected: 0 1" />
</pqevents>
