<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="InVesaliusReader"
                 class="vtkInVesaliusReader"
                 label="InVesalius Project Reader">
      <Documentation
        short_help="Read the CT volume of an InVesalius 3 project (.inv3)."
        long_help="Reads the volume of an InVesalius 3 project (.inv3).">
        An .inv3 file is a tar archive (gzip-compressed, or plain when InVesalius saves without compression) holding main.plist (type, shape and
        spacing of the volume) and the raw int16 volume. The reader keeps the stored values
        (Hounsfield units for CT) in a point array named HU, and the voxel spacing.
      </Documentation>
      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            animateable="0"
                            panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The .inv3 project file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="inv3" file_description="InVesalius 3 Project"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
