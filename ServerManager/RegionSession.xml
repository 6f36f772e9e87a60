<ServerManagerConfiguration>
  <!-- Client-only helpers: the Python module reaches through them the rules the dock calls in C++
       (Plugin/RegionSession), so the two cannot diverge. Not menu entries (their own group). -->
  <ProxyGroup name="graph_volume_explorer">
    <Proxy name="RegionRendering" class="vtkSMRegionRenderingHelper" processes="client"
           label="Region Rendering">
      <Documentation short_help="Shows a Histogram Hierarchy's regions in a render view.">
        The one set-up of the region rendering (graph_volume_explorer.show_regions and the dock both
        use it): set Hierarchy and View to the proxies' global ids, then invoke Show.
      </Documentation>
      <IntVectorProperty name="Hierarchy" command="SetHierarchyID" number_of_elements="1" default_values="0"/>
      <IntVectorProperty name="View" command="SetViewID" number_of_elements="1" default_values="0"/>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Shaded"/>
          <Entry value="1" text="Flat"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <IntVectorProperty name="Shade" command="SetShade" number_of_elements="1" default_values="-1">
        <IntRangeDomain name="range" min="-1" max="1"/>
        <Documentation>-1: the mode's own (shaded on, flat off); 0 off; 1 on.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BorderSmoothing" command="SetBorderSmoothing" number_of_elements="1" default_values="-1">
        <DoubleRangeDomain name="range" max="8"/>
        <Documentation>The transfer function's smoothing across region borders in bins; below 0: left as it is.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="HideInputs" command="SetHideInputs" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <Property name="Show" command="Show"/>
      <Property name="CreateTransferFunction" command="CreateTransferFunction"/>
      <StringVectorProperty name="Error" command="GetError" number_of_elements="1" information_only="1">
        <SimpleStringInformationHelper/>
      </StringVectorProperty>
    </Proxy>
    <Proxy name="ExplorationFile" class="vtkSMExplorationFileHelper" processes="client"
           label="Exploration File">
      <Documentation short_help="Saves, loads or carries over an exploration file.">
        The one implementation of the exploration file (graph_volume_explorer.save_exploration,
        load_exploration, apply_exploration and the dock's Files menu): set Hierarchy to the filter's
        global id and FileName (on the client's machine), then invoke Save, Load or Apply.
      </Documentation>
      <IntVectorProperty name="Hierarchy" command="SetHierarchyID" number_of_elements="1" default_values="0"/>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" default_values=""/>
      <Property name="Save" command="Save"/>
      <Property name="Load" command="Load"/>
      <Property name="Apply" command="Apply"/>
      <StringVectorProperty name="Error" command="GetError" number_of_elements="1" information_only="1">
        <SimpleStringInformationHelper/>
      </StringVectorProperty>
      <IntVectorProperty name="FileSystemError" command="GetFileSystemError" number_of_elements="1"
                         default_values="0" information_only="1">
        <SimpleIntInformationHelper/>
      </IntVectorProperty>
      <StringVectorProperty name="Notes" command="GetNotes" information_only="1">
        <StringArrayHelper/>
      </StringVectorProperty>
    </Proxy>
    <Proxy name="OperationLine" class="vtkRegionOperationLine" processes="client" label="Operation Line">
      <Documentation short_help="An operation line in the filter's grammar.">
        The canonical operation line (gve::Operation::toString, as the dock writes them) of a verb and
        its arguments, or the parser's reason for refusing them.
      </Documentation>
      <StringVectorProperty name="Verb" command="SetVerb" number_of_elements="1" default_values=""/>
      <DoubleVectorProperty name="Arguments" command="AddArgument" clean_command="ClearArguments"
                            repeat_command="1" number_of_elements_per_command="1" number_of_elements="0"/>
      <StringVectorProperty name="Line" command="GetLine" number_of_elements="1" information_only="1">
        <SimpleStringInformationHelper/>
      </StringVectorProperty>
      <StringVectorProperty name="Error" command="GetError" number_of_elements="1" information_only="1">
        <SimpleStringInformationHelper/>
      </StringVectorProperty>
    </Proxy>
  </ProxyGroup>
</ServerManagerConfiguration>
