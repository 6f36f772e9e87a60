<ServerManagerConfiguration>
  <ProxyGroup name="transfer_2d_functions">
    <!-- The regions of a Histogram Hierarchy as a 2D transfer function for
         the volume representation (TransferFunction2D with UseTransfer2D).
         It lives where ParaView's own 2D transfer function lives, so the
         representation accepts it; its image comes from the filter in the
         same process (on a remote client the Hierarchy is null). -->
    <TransferFunction2DProxy class="vtkRegionTransferFunction2D"
                             name="RegionTransferFunction2D"
                             label="Region Transfer Function 2D"
                             post_push="Build"
                             processes="client|renderserver|dataserver">
      <Documentation short_help="The regions of a Histogram Hierarchy as a 2D transfer function.">
        Every (value, gradient magnitude) pair gets the colour and opacity of the region its
        histogram bin belongs to; deleted regions are transparent. The image follows the
        filter's regions after every update.
      </Documentation>
      <ProxyProperty name="Hierarchy" command="SetHierarchy" skip_valid_check="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <Documentation>The Histogram Hierarchy filter whose regions are shown.</Documentation>
      </ProxyProperty>
      <DoubleVectorProperty name="OpacityUnitVoxels" command="SetOpacityUnitVoxels"
                            number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0.01" max="1000"/>
        <Documentation>The depth in voxels over which a region absorbs its opacity: each ray sample (one voxel apart) gets 1 - (1 - opacity)^(1 / N). Larger values make every region more transparent.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BorderSmoothing" command="SetBorderSmoothing"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="8"/>
        <Documentation>Gaussian smoothing of the image across region borders, in histogram bins (0: exact regions). Turns the speckle of voxels that noise moves across a border into a blend.</Documentation>
      </DoubleVectorProperty>

      <!-- What ParaView's own 2D transfer function has, so its editor and
           the representation find the properties they look for. -->
      <IntVectorProperty name="AutomaticRescaleRangeMode" number_of_elements="1" default_values="-1"
                         panel_visibility="never">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="Never"/>
          <Entry value="0" text="Grow and update on 'Apply'"/>
          <Entry value="1" text="Grow and update every timestep"/>
          <Entry value="2" text="Update on 'Apply'"/>
          <Entry value="3" text="Clamp and update every timestep"/>
        </EnumerationDomain>
        <Documentation>The range follows the filter's data; ParaView never rescales it.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Boxes" command="AddControlBox" clean_command="RemoveAllBoxes"
                            number_of_elements_per_command="8" repeat_command="1"
                            panel_visibility="never">
        <Documentation>Unused: the image comes from the regions.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ScalarRangeInitialized" number_of_elements="1" default_values="1"
                         panel_visibility="never">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="Range" command="SetRange" number_of_elements="4"
                            default_values="0.0 1.0 0.0 1.0" panel_visibility="never">
        <Documentation>Set from the filter's data ranges when the image is built.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="OutputDimensions" command="SetOutputDimensions"
                         number_of_elements="2" default_values="1024 1024" panel_visibility="never">
        <Documentation>The image size; 1024 x 1024 is what the GPU mapper uses without resampling.</Documentation>
      </IntVectorProperty>
      <Property name="Build" command="Build" panel_visibility="never"/>
      <Hints>
        <!-- How the volume representation is set up to show the regions,
             read by the Histogram Explorer (pqRegionRendering) and the
             Python module alike: mostly diffuse light with a soft highlight,
             as ParaView's CT presets look, linear sampling of the scalars. -->
        <RegionRendering Ambient="0.15" Diffuse="0.85" Specular="0.25" SpecularPower="30"
                         FlatAmbient="0.35" FlatDiffuse="0.75" FlatSpecular="0.2"/>
      </Hints>
    </TransferFunction2DProxy>
  </ProxyGroup>
  <ProxyGroup name="graph_volume_explorer">
    <!-- Made and dropped by the region rendering's set-up (the RegionRendering
         helper) where the representation lives: it leaves shader
         replacements on the volume the representation renders. -->
    <Proxy name="TransparentSampleSkipping" class="vtkTransparentSampleSkipping"
           processes="client|renderserver" label="Transparent Sample Skipping">
      <Documentation short_help="Rays cross transparent samples with only their scalar and opacity reads on software renderers.">
        VTK's ray caster shades a sample only when it is visible, but Mesa's llvmpipe (OSMesa,
        Xvfb) runs that block for every sample anyway. This rewrites the test as a loop that
        advances over transparent samples with only the scalar and opacity reads: the same
        picture, and empty space costs about a quarter of what it did.
      </Documentation>
      <IntVectorProperty name="Install" command="SetInstall" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Add the rewrite (1) or only count the volumes that have it (0).</Documentation>
      </IntVectorProperty>
      <ProxyProperty name="Representation" command="SetRepresentation" skip_valid_check="1">
        <Documentation>A representation shown as Volume.</Documentation>
      </ProxyProperty>
      <IntVectorProperty name="RewrittenVolumes" command="GetRewrittenVolumes"
                         number_of_elements="1" default_values="0" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>How many volumes the representation renders have the rewrite.</Documentation>
      </IntVectorProperty>
    </Proxy>
  </ProxyGroup>
</ServerManagerConfiguration>
