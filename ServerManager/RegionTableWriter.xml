<ServerManagerConfiguration>
  <!-- Not in File > Save Data (no WriterFactory hint: ParaView's CSV writer
       stays the one listed there); graph_volume_explorer.save_statistics
       creates it, so the table is written the same way in every session. -->
  <ProxyGroup name="graph_volume_explorer">
    <WriterProxy name="RegionTableWriter"
                 class="vtkRegionTableWriter"
                 label="Region Table"
                 supports_parallel="1">
      <Documentation
        short_help="Write Histogram Hierarchy's Regions table as CSV, whole or not at all.">
        The bytes of ParaView's CSV writer in one process (the columns in the table's order, also
        under MPI and in a pvserver of several ranks, where ParaView's writer sorts them by name),
        written to a temporary file beside the target and renamed over it when complete, on the
        machine where the filter runs.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable"/>
        </DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            panel_visibility="never">
        <Documentation>The .csv file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Precision" command="SetPrecision" number_of_elements="1"
                         default_values="6">
        <IntRangeDomain name="range" min="0" max="17"/>
      </IntVectorProperty>
      <IntVectorProperty name="UseScientificNotation" command="SetUseScientificNotation"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <StringVectorProperty name="FieldDelimiter" command="SetFieldDelimiter"
                            number_of_elements="1" default_values=","/>
      <IntVectorProperty name="AddMetaData" command="SetAddMetaData" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <StringVectorProperty name="LastError" command="GetLastError" information_only="1">
        <SimpleStringInformationHelper/>
        <Documentation>Why the last write failed ("" when it succeeded); the first rank's.</Documentation>
      </StringVectorProperty>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
