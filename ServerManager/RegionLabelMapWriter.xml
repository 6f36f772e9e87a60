<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <WriterProxy name="RegionLabelMapWriter"
                 class="vtkRegionLabelMapWriter"
                 label="Region Label Map"
                 supports_parallel="1">
      <Documentation
        short_help="Write Histogram Hierarchy's visible regions as a label map (.seg.nrrd, .nrrd, .mha).">
        One label per visible region (1, 2, ... in the Regions table's order), 0 for deleted
        regions and background. A name ending in .seg.nrrd writes a 3D Slicer segmentation
        (File > Add Data in Slicer; the segments keep the regions' colours); .nrrd and .mha write
        a plain label map with a .regions.json file beside it naming the labels and colours.
        Under MPI the pieces are gathered on the first rank.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" panel_visibility="never">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            panel_visibility="never">
        <Documentation>The file to write (.seg.nrrd, .nrrd or .mha).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Compression"
                         command="SetCompression"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Raw"/>
          <Entry value="1" text="Gzip"/>
        </EnumerationDomain>
        <Documentation>How a .seg.nrrd or .nrrd stores its labels: Gzip (as 3D Slicer writes segmentations) or Raw (larger, faster to write). A .mha is always raw.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="LastError"
                            command="GetLastError"
                            information_only="1">
        <SimpleStringInformationHelper/>
        <Documentation>Why the last write failed ("" when it succeeded); the first rank's.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="Placement"
                            command="GetPlacement"
                            information_only="1">
        <SimpleStringInformationHelper/>
        <Documentation>How the last label map was placed in space when that differs from what ParaView shows ("" otherwise): in the orientation of the NRRD or MetaImage file the volume was read from (ParaView's readers drop it), or why it could not be.</Documentation>
      </StringVectorProperty>
      <Hints>
        <WriterFactory extensions="seg.nrrd nrrd mha" file_description="Region Label Map"/>
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
