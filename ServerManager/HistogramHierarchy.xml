<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="HistogramHierarchy"
                 class="vtkHistogramHierarchy"
                 label="Histogram Hierarchy">
      <Documentation
        long_help="Classify a volume through a hierarchy of 2D-histogram cells and explore it by splitting, joining and deleting regions."
        short_help="Graph-based interactive volume exploration.">
        Builds the 2D histogram of a scalar field against its gradient magnitude (or any
        second point array), segments it into one cell per maximum on a 6-connected mesh,
        joins adjacent cells with a weighted Kruskal (persistence times height, area and
        distance factors) down to Number Of Regions regions, and applies the exploration
        Operations. Outputs: Volume (the input with RegionId, CellId and GradientMagnitude
        point arrays, and RegionColor when asked for; the Histogram Explorer renders it as a
        volume of the original scalars through a 2D transfer function of the regions),
        Histogram (a 2D image of the bins with Count, Height, CellId, RegionId, Visible,
        RegionColor), Regions (a table, one row per histogram cell) and Hierarchy (a table
        of the joins in order). After Ponciano, Seefelder and Marroquim, Graph-based
        interactive volume exploration, Computers and Graphics 60 (2016).
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>An image (vtkImageData) with point scalars: CT, MRI, micro-CT, simulation.</Documentation>
      </InputProperty>

      <StringVectorProperty name="Scalars"
                            label="Scalars"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array on the histogram's x axis (any numeric type; for a multi-component array, Scalars Component picks a component or the magnitude).</Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="ScalarsComponent"
                         label="Scalars Component"
                         command="SetScalarsComponent"
                         number_of_elements="1"
                         default_values="-1"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="-1" max="8"/>
        <Documentation>For a multi-component Scalars array: the component to use, or -1 for the magnitude.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SecondAxis"
                         label="Second Axis"
                         command="SetSecondAxis"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Gradient Magnitude"/>
          <Entry value="1" text="Point Array"/>
        </EnumerationDomain>
        <Documentation>The histogram's y axis: the gradient magnitude of Scalars (central differences in physical units), or another point array chosen in Second Array.</Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="SecondArray"
                            label="Second Array"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2"
                            default_values="1">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SecondAxis" value="1"/>
        </Hints>
        <Documentation>The point array on the y axis when Second Axis is Point Array (its first component).</Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="NumberOfBins"
                         label="Number Of Bins"
                         command="SetNumberOfBins"
                         number_of_elements="2"
                         default_values="256 256">
        <IntRangeDomain name="range" min="1 1" max="1024 1024"/>
        <Documentation>Bins along x and y (at most 1024 each; larger values are clamped with a warning). Integer data whose range is narrower than the bins gets one bin per value, and wider integer ranges get the same whole number of values in every bin, so no empty stripes cut the histogram apart.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="HeightScale"
                         label="Height Scale"
                         command="SetHeightScale"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Linear"/>
          <Entry value="1" text="Log"/>
        </EnumerationDomain>
        <Documentation>What the segmentation climbs: raw bin counts, or log(1 + count), which keeps thin materials from being swamped by air.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="SmoothingSigma"
                            label="Smoothing Sigma"
                            command="SetSmoothingSigma"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>Gaussian smoothing of the heights, in bins (0: none; values below 0.05 have no effect and count as 0; above 10 are clamped to 10, with a warning). Empty bins stay empty.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="NumberOfRegions"
                         label="Number Of Regions"
                         command="SetNumberOfRegions"
                         number_of_elements="1"
                         default_values="6">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>k: the regions the hierarchy starts from (all cells when there are fewer). Changing it does not recompute the histogram or the hierarchy.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="InitialOpacities"
                         label="Initial Opacities"
                         command="SetInitialOpacities"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Opaque"/>
          <Entry value="1" text="Suggested"/>
          <Entry value="2" text="Materials"/>
        </EnumerationDomain>
        <Documentation>How the regions look before any operation. Materials (the default): the background (the region with the lowest peak value among those holding at least 10 % of the voxels, e.g. the air of a CT) is hidden only when it is one material: parts of it above the air's value range (a thin wall, an object's rim joined to the air across the partial-volume arc) become regions of their own first, and a visible region with more than 5 % of its voxels outside its main material's value range (a CT's bone, which has no histogram peak of its own, inside the soft tissue's region) is split the same way; every visible region gets the opacity at which a ray crossing its mean chord (voxels along the axes) takes an equal share of the picture, the lowest-value region outermost and the densest opaque. Suggested: the earlier rule, the k-cut with the background hidden and depths taken as the cube root of the voxels (50 % up to 99.5 % absorbed). Opaque: the paper's start, the k-cut with every region visible at opacity 1. Changing it does not recompute the hierarchy.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="OutputRegionColors"
                         label="Output Region Colors"
                         command="SetOutputRegionColors"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Also write RegionColor, the RGBA colour of every voxel's region (4 bytes a voxel), for the Flat regions rendering. The default rendering, a 2D transfer function on the original scalars and GradientMagnitude, does not need it.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="HierarchyRules"
                         label="Hierarchy Rules"
                         command="SetHierarchyRules"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Measured"/>
          <Entry value="1" text="Paper"/>
        </EnumerationDomain>
        <Documentation>Measured: the join rules below, whose defaults (highest saddle, a noise tier of 0.05 % of the voxels, the distance factor only) isolate 38 of the 42 reachable structures of 12 test phantoms (36 within one split) against 19 (16) for the paper's rules, and keep the hierarchies of real CTs 23-32 splits deep instead of 126-842. Paper: exactly Ponciano et al. 2016 (lowest saddle, all three factors, no noise tier), whatever the properties below say.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="RepresentativeSaddle"
                         label="Representative Saddle"
                         command="SetRepresentativeSaddle"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Lowest"/>
          <Entry value="1" text="Highest"/>
        </EnumerationDomain>
        <Documentation>Which of the saddles two cells share represents their edge: Highest (topological persistence, where the two cells meet first, as Wang et al. and TTK use) keeps the halves of one material together; Lowest (the paper) picks a point on the sparse fringe, so halves of one material stay apart high in the tree.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="NoiseFraction"
                            label="Noise Fraction"
                            command="SetNoiseFraction"
                            number_of_elements="1"
                            default_values="0.0005"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.5"/>
        <Documentation>Noise tier: cells holding fewer than this fraction of the voxels are joined to their nearest neighbour (closest peak) before any other join, so the hundreds of sparse fringe cells of a real histogram do not form chains at the top of the tree. 0 turns it off.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="NoisePeakCount"
                         label="Noise Peak Count"
                         command="SetNoisePeakCount"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>Also put in the noise tier every cell whose peak bin holds fewer voxels than this (0: off; measured no better than the voxel fraction alone).</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="UseHeightFactor"
                         label="Use Height Factor"
                         command="SetUseHeightFactor"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Multiply the persistence by w1 = 1 + h_low / h_high, so low cells join high ones first.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="UseAreaFactor"
                         label="Use Area Factor"
                         command="SetUseAreaFactor"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Multiply the persistence by w2 = 1 + A_small / A_large, so small cells join large ones first.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="UseDistanceFactor"
                         label="Use Distance Factor"
                         command="SetUseDistanceFactor"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Multiply the persistence by w3 = 1 + distance between the maxima / histogram diagonal, so close cells join first. All three off gives Wang et al.'s persistence-only hierarchy.</Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="Operations"
                            label="Operations"
                            command="AddOperation"
                            clean_command="ClearOperations"
                            repeat_command="1"
                            number_of_elements_per_command="1"
                            number_of_elements="0">
        <Documentation>The exploration, one operation a line, applied in order from the initial k regions: "split R", "join R", "delete R", "restore R", "color R r g b", "opacity R a" (R a region id, colour and opacity in [0, 1]), and beyond the histogram "components R [N]" (the N largest 3D connected pieces of R become regions of their own, default 1) and "refine R [K]" (R's own histogram cut into K regions, default 2; the largest keeps R). A line that cannot be applied is reported with its number and skipped; the others still apply.</Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="CarriedRegions"
                            command="AddCarriedRegionsLine"
                            clean_command="ClearCarriedRegions"
                            repeat_command="1"
                            number_of_elements_per_command="1"
                            number_of_elements="0"
                            panel_visibility="never">
        <Documentation>A saved exploration's region map (graph_volume_explorer.apply_exploration sets it from an exploration file): its regions are found in this volume's value x gradient histogram and take their colours, opacities and deletions before Operations apply. Regions it cannot find are listed in CarryOverReport. Empty: none.</Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="FollowRegions"
                         label="Follow Regions"
                         command="SetFollowRegions"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>For inputs with time steps: the operations apply as written at the step they were made on, and at every other step the regions they made are found again in that step's histogram, so the same structures keep their colours while time changes (one analysis per step). Off: the operations apply as written at every step (region ids follow each step's own histogram).</Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="OperationErrors"
                            command="GetOperationErrors"
                            information_only="1">
        <StringArrayHelper/>
        <Documentation>The lines of Operations the last update could not apply, with the reason.</Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="OperationErrorLines"
                         command="GetOperationErrorLines"
                         information_only="1">
        <IntArrayInformationHelper/>
        <Documentation>The line number (1-based, over the whole Operations list) of each of OperationErrors, in the same order.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="HighlightRegions"
                         label="Highlight Regions"
                         command="AddHighlightRegion"
                         clean_command="ClearHighlightRegions"
                         repeat_command="1"
                         number_of_elements_per_command="1"
                         number_of_elements="0"
                         panel_visibility="never">
        <Documentation>Regions to emphasise for a moment (the Histogram Explorer's Highlight): opaque while the other visible regions turn faint. Not part of the exploration.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="HistogramAxes" command="GetHistogramAxes" information_only="1">
        <DoubleArrayInformationHelper/>
        <Documentation>nx, ny, x origin, x bin width, y origin, y bin width, counted voxels.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RegionSummary" command="GetRegionSummary" information_only="1">
        <DoubleArrayInformationHelper/>
        <Documentation>Per current region: id, visible, r, g, b, opacity, voxel count, can split, can join, volume, minimum, maximum, mean, standard deviation, median, index box (6), world bounds (6), world centroid (3).</Documentation>
      </DoubleVectorProperty>

      <StringVectorProperty name="ScalarsUsed"
                            command="GetScalarsUsed"
                            information_only="1">
        <SimpleStringInformationHelper/>
        <Documentation>The scalars array the latest update read (the active scalars when Scalars names none).</Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="AnalysisCount"
                         command="GetAnalysisCount"
                         information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>How often the histogram, cells and hierarchy have been computed (exploration changes do not recompute them).</Documentation>
      </IntVectorProperty>

      <OutputPort name="Volume" index="0"/>
      <OutputPort name="Histogram" index="1"/>
      <OutputPort name="Regions" index="2"/>
      <OutputPort name="Hierarchy" index="3"/>

      <Hints>
        <ShowInMenu category="Graph Volume Explorer"/>
        <!-- What an exploration file (docs/exploration-file.md) records
             besides the operations: the dock's Save / Load Exploration and
             the Python module's save_exploration / load_exploration both
             read this list. -->
        <ExplorationFile format="graph-volume-explorer-exploration" version="1" properties="Scalars ScalarsComponent SecondAxis SecondArray NumberOfBins HeightScale SmoothingSigma NumberOfRegions InitialOpacities HierarchyRules RepresentativeSaddle NoiseFraction NoisePeakCount UseHeightFactor UseAreaFactor UseDistanceFactor"/>
        <!-- Apply shows the labelled volume as an outline, drawn at once:
             the Histogram Explorer dock then switches it to the region
             rendering (pqRegionRendering), and the Python module's
             show_regions does the same. As a Volume, ParaView first drew it
             coloured by CellId with a legend, 4-5 s on a software renderer,
             before the regions replaced it. The histogram image and the two
             tables are read by the dock and the Python module, so they open
             no view of their own (a user can still show them with the eye
             icon). -->
        <RepresentationType view="RenderView" type="Outline" port="0"/>
        <View type="None" port="1"/>
        <View type="None" port="2"/>
        <View type="None" port="3"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
