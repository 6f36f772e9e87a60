<ServerManagerConfiguration>
  <!-- Not a menu entry: graph_volume_explorer.pick_region and the dock's
       Ctrl+click in the render view create it (a group of its own keeps it
       out of the Filters menu). -->
  <ProxyGroup name="graph_volume_explorer">
    <SourceProxy name="RegionPicker" class="vtkRegionPicker" label="Region Picker">
      <Documentation short_help="The region seen at a pixel of the 3D view.">
        Casts the ray through a pixel of a render view into Histogram Hierarchy's Volume output and
        composites the regions' opacities along it front to back, as the volume rendering does: the
        region that brings the ray to half of its final opacity is the one picked (-1: none).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
        <Documentation>Histogram Hierarchy's Volume output (port 0).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="CameraPosition" command="SetCameraPosition" number_of_elements="3" default_values="0 0 1"/>
      <DoubleVectorProperty name="CameraFocalPoint" command="SetCameraFocalPoint" number_of_elements="3" default_values="0 0 0"/>
      <DoubleVectorProperty name="CameraViewUp" command="SetCameraViewUp" number_of_elements="3" default_values="0 1 0"/>
      <DoubleVectorProperty name="CameraViewAngle" command="SetCameraViewAngle" number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="0.01" max="179.99"/>
      </DoubleVectorProperty>
      <IntVectorProperty name="CameraParallelProjection" command="SetCameraParallelProjection" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="CameraParallelScale" command="SetCameraParallelScale" number_of_elements="1" default_values="1"/>
      <IntVectorProperty name="ViewSize" command="SetViewSize" number_of_elements="2" default_values="300 300">
        <IntRangeDomain name="range" min="1 1"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="Pixel" command="SetPixel" number_of_elements="2" default_values="150 150">
        <Documentation>The pixel in display coordinates: x from the left, y from the bottom (as ParaView's selections).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OpacityUnitDistance" command="SetOpacityUnitDistance" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The representation's Scalar Opacity Unit Distance; 0: the input's smallest spacing, as the region rendering sets it.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PickedRegion" command="GetPickedRegion" number_of_elements="1" default_values="-1" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>The region picked by the latest update (-1: none).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PickedPoint" command="GetPickedPoint" number_of_elements="3" default_values="0 0 0" information_only="1">
        <SimpleDoubleInformationHelper/>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PickedShare" command="GetPickedShare" number_of_elements="1" default_values="0" information_only="1">
        <SimpleDoubleInformationHelper/>
      </DoubleVectorProperty>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
