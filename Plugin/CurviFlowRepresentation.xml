<ServerManagerConfiguration>
  <ProxyGroup name="curviflow_internals">
    <!-- vtkCurviFlowPipeline: the library's pipeline behind the representation; its properties
         are set on it directly and exposed by the representation. -->
    <Proxy name="CurviFlowPipeline" class="vtkCurviFlowPipeline"
           processes="client|renderserver|dataserver">
      <StringVectorProperty name="AdvectionVectors" command="SetVectorsName" number_of_elements="1"
                            default_values="">
        <Documentation>The point vectors to advect along (empty: the active vectors).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TextureSamplingFactor" command="SetSamplingFactor"
                            number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="64"/>
        <Documentation>Texels per grid cell along every axis; 0 (the default): from the view, a
          texel per pixel of the cells' size on the screen within the memory and time budgets
          (at a nominal cost of a step: the same picture every run), sized again only when the view's factors move by half.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="PipelineError" command="GetLastError" information_only="1">
        <SimpleStringInformationHelper/>
        <Documentation>Why the last update drew nothing ("" when it did), as the output window
          says it.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="PipelineReport" command="GetReportText" information_only="1">
        <SimpleStringInformationHelper/>
        <Documentation>What the last update chose and found (the texture's size and why, the
          flow's scales, the step, the seeds, the slicing), as curviflow-render reports it.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="AdvectionSteps" command="SetNumberOfSteps" number_of_elements="1"
                         default_values="120">
        <IntRangeDomain name="range" min="0" max="100000"/>
        <Documentation>Advection steps before the first picture.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BodyLengthsPerStep" panel_visibility="advanced" command="SetBodyLengthsPerStep"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Body lengths (the no-slip walls along the mean flow, or the domain) the
          flow's reference speed (its volume-weighted median) carries the dye per step, when
          TimeStep is 0 (0: the Advection Steps carry it 2 body lengths), whatever the grid's
          grading (each texel traces in sub-steps of at most one texel).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TrailLength" command="SetTrailBodyLengths" number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1000"/>
        <Documentation>The streaks' length in body lengths: the texture fades to 1/e over that
          travel at the reference speed (0: no fading).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SeedRegion" command="SetSeedRegion" number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Everywhere"/>
          <Entry value="1" text="Walls and vortex cores"/>
        </EnumerationDomain>
        <Documentation>Where noise spots are placed: a layer along the no-slip walls and the
          strongest vortex cores (Q-criterion), where the flow does something; or the whole grid.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SpotDensity" panel_visibility="advanced" command="SetSpotDensity" number_of_elements="1"
                            default_values="0.02">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Sparse noise: the share of texels that are spots.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DyeRadius" panel_visibility="advanced" command="SetDyeRadius" number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1000000"/>
        <Documentation>Dye at seeds: the dye's radius around each seed, in C-Space node units.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AdvectedTexture" command="SetInitialTexture" number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="White noise"/>
          <Entry value="1" text="Sparse noise"/>
          <Entry value="5" text="Dye at seeds"/>
        </EnumerationDomain>
        <Documentation>The texture advected.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AdvectionScheme" panel_visibility="advanced" command="SetScheme" number_of_elements="1"
                         default_values="-1">
        <EnumerationDomain name="enum">
          <Entry value="-1" text="Automatic"/>
          <Entry value="0" text="Semi-Lagrangian"/>
          <Entry value="1" text="MacCormack"/>
          <Entry value="2" text="Level set"/>
        </EnumerationDomain>
        <Documentation>How each step transports the texture: automatic (MacCormack for noise
          and dye at seeds, which it keeps sharp; the level set for a dye box, whose edges it keeps).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AdvectionBackend" panel_visibility="advanced" command="SetBackend" number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="CPU"/>
          <Entry value="1" text="GPU"/>
          <Entry value="2" text="Automatic"/>
        </EnumerationDomain>
        <Documentation>Automatic (the nominally faster on this machine's kind of GPU; both
          continue an animation), GPU (CPU fall-back with a warning) or CPU.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TextureOpacity" command="SetTextureOpacity"
                            number_of_elements="1" default_values="0.9">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The opacity of the texture's brightest value.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OpacityThreshold" panel_visibility="advanced" command="SetOpacityThreshold"
                            number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0" max="0.99"/>
        <Documentation>Texture values below this are transparent.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GradientShading" command="SetShade" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Shade the texture by its gradient (streaks read as tubes).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PreIntegration" panel_visibility="advanced" command="SetPreIntegration" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Pre-integrated classification between slices (no slice banding).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimeStep" panel_visibility="advanced" command="SetTimeStep" number_of_elements="1"
                            default_values="0" label="Time Step (dt)">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The advection's step in the velocity's time units (0: from BodyLengthsPerStep).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ContinuousInjection" panel_visibility="advanced" command="SetContinuousInjection"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Re-inject the noise spots or dye every step (streaks rather than moving spots).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SliceSampleDistance" panel_visibility="advanced" command="SetSampleDistance"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Distance between slices (0: 256 over the data's diagonal, the pipeline's slices per diagonal).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SliceMode" command="SetSliceMode" number_of_elements="1"
                         default_values="4">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Per cell"/>
          <Entry value="1" text="Clustered"/>
          <Entry value="2" text="Boundary subdivision"/>
          <Entry value="4" text="Adaptive"/>
        </EnumerationDomain>
        <Documentation>How the grid is sliced: every cell, clusters of ClusterSize cells, the refined boundary, or adaptive clusters within Tau pixels of per cell.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ClusterSize" panel_visibility="advanced" command="SetClusterSize" number_of_elements="3"
                         default_values="2 2 2">
        <IntRangeDomain name="range" min="1 1 1" max="256 256 256"/>
        <Documentation>Clustered: cells per cluster along i, j, k.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ShowWalls" command="SetShowWalls" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Draw the body: the grid's no-slip walls (the faces where the flow is at
          rest), opaque and lit.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="WallColor" command="SetWallColor" number_of_elements="3"
                            default_values="0.85 0.85 0.85">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1"/>
        <Documentation>The colour of the body's walls.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state"
                                   property="ShowWalls" value="1"/>
        </Hints>
      </DoubleVectorProperty>
    </Proxy>
  </ProxyGroup>
  <ProxyGroup name="representations">
    <!-- vtkCurvilinearTextureAdvectionRepresentation: the pipeline's properties are its
         sub-proxy's (curviflow_internals/CurviFlowPipeline), set on the pipeline itself. -->
    <RepresentationProxy name="CurviFlowTextureAdvectionRepresentation"
                         class="vtkCurvilinearTextureAdvectionRepresentation"
                         processes="client|renderserver|dataserver">
      <Documentation short_help="The grid as it is, by texture advection and P-Space slicing.">
        Resamples the grid's vectors to C-Space, advects a noise or dye texture and slices the
        curvilinear grid in P-Space (no tetrahedralization, no box). Noise spots (or dye at the
        Seeds) are re-injected every step and fade, so that each leaves a streak along the flow.
        Coloured by a point array, the colour map and legend are that array's and the texture
        gives the opacity (with the colour map's opacity mapping on, the array's opacity
        function scales it: a focus on a range of the array); coloured by a solid colour, the
        texture's value is mapped by the dye's colours.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkStructuredGrid"/>
        </DataTypeDomain>
      </InputProperty>
      <InputProperty name="Seeds" command="SetInputConnection" port_index="1"
                     label="Dye Seeds">
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <ProxyListDomain name="proxy_list">
          <Proxy group="sources" name="LineSource"/>
          <Proxy group="sources" name="PointSource"/>
          <Proxy group="internal_filters" name="PipelineConnection"/>
        </ProxyListDomain>
        <Documentation>P-Space points and lines where the "Dye at seeds" texture releases dye
          (ParaView's Line, Point Cloud, or any data set of the pipeline).</Documentation>
        <Hints>
          <ProxyPropertyWidget selected_proxy_panel_visibility="default"/>
        </Hints>
      </InputProperty>
      <StringVectorProperty name="ColorArrayName" command="SetInputArrayToProcess"
                            element_types="0 0 0 0 2" number_of_elements="5"
                            no_custom_default="1">
        <Documentation>The point array coloured by (its magnitude for vectors); none: the
          texture's own value.</Documentation>
        <ArrayListDomain name="array_list" attribute_type="Scalars">
          <RequiredProperties>
            <Property function="Input" name="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
      </StringVectorProperty>
      <IntVectorProperty name="Visibility" command="SetVisibility" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <ProxyProperty name="LookupTable" command="SetColor" skip_dependency="1">
        <ProxyGroupDomain name="groups">
          <Group name="lookup_tables"/>
        </ProxyGroupDomain>
        <Documentation>Colour of the advected texture's values.</Documentation>
      </ProxyProperty>
      <ProxyProperty name="ScalarOpacityFunction" command="SetScalarOpacity" skip_dependency="1">
        <ProxyGroupDomain name="groups">
          <Group name="piecewise_functions"/>
        </ProxyGroupDomain>
        <Documentation>Opacity of the advected texture's values.</Documentation>
      </ProxyProperty>
      <DoubleVectorProperty name="ScalarOpacityUnitDistance" command="SetScalarOpacityUnitDistance"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The distance over which an opacity applies (0: the pipeline's, a
          hundredth of the data's diagonal, as in curviflow-render).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BodyView" command="GetBodyView" information_only="1"
                            number_of_elements="10" default_values="0 0 0 0 0 0 0 0 0 0">
        <SimpleDoubleInformationHelper/>
        <Documentation>The camera that sees the body (position, focal point, view up, view angle), as
          curviflow-render frames it; zero before the grid is delivered or without walls.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="AdvectedVectors" command="GetAdvectedVectors"
                            information_only="1">
        <SimpleStringInformationHelper/>
        <Documentation>The point vectors advected (the pipeline's choice where Advection
          Vectors is empty).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Tau" panel_visibility="advanced" command="SetTau" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.01" max="64"/>
        <Documentation>Adaptive: every grid node drawn within this many pixels of per cell.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="StepsPerFrame" command="SetStepsPerFrame" number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>Advection steps every render (0: a still picture).</Documentation>
      </IntVectorProperty>
      <SubProxy command="SetPipeline">
        <Proxy name="Pipeline" proxygroup="curviflow_internals" proxyname="CurviFlowPipeline"/>
        <ExposedProperties>
          <Property name="AdvectionVectors"/>
          <Property name="TextureSamplingFactor"/>
          <Property name="PipelineReport"/>
          <Property name="PipelineError"/>
          <Property name="AdvectionSteps"/>
          <Property name="BodyLengthsPerStep"/>
          <Property name="TrailLength"/>
          <Property name="SeedRegion"/>
          <Property name="SpotDensity"/>
          <Property name="DyeRadius"/>
          <Property name="AdvectedTexture"/>
          <Property name="AdvectionScheme"/>
          <Property name="AdvectionBackend"/>
          <Property name="TextureOpacity"/>
          <Property name="OpacityThreshold"/>
          <Property name="GradientShading"/>
          <Property name="PreIntegration"/>
          <Property name="TimeStep"/>
          <Property name="ContinuousInjection"/>
          <Property name="SliceSampleDistance"/>
          <Property name="SliceMode"/>
          <Property name="ClusterSize"/>
          <Property name="ShowWalls"/>
          <Property name="WallColor"/>
        </ExposedProperties>
      </SubProxy>
    </RepresentationProxy>

    <Extension name="StructuredGridRepresentation">
      <RepresentationType subproxy="CurviFlowTextureAdvectionRepresentation"
                          text="Curvilinear Texture Advection"/>
      <SubProxy>
        <Proxy name="CurviFlowTextureAdvectionRepresentation" proxygroup="representations"
               proxyname="CurviFlowTextureAdvectionRepresentation"/>
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="ScalarOpacityUnitDistance"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Texture and Seeds">
            <Property name="AdvectionVectors"/>
            <Property name="AdvectedTexture"/>
            <Property name="Seeds"/>
            <Property name="SeedRegion"/>
            <Property name="SpotDensity"/>
            <Property name="DyeRadius"/>
            <Property name="TextureSamplingFactor"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation"
                                       value="Curvilinear Texture Advection"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Advection">
            <Property name="AdvectionSteps"/>
            <Property name="BodyLengthsPerStep"/>
            <Property name="TimeStep"/>
            <Property name="TrailLength"/>
            <Property name="ContinuousInjection"/>
            <Property name="StepsPerFrame"/>
            <Property name="AdvectionScheme"/>
            <Property name="AdvectionBackend"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation"
                                       value="Curvilinear Texture Advection"/>
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Texture Rendering">
            <Property name="ShowWalls"/>
            <Property name="WallColor"/>
            <Property name="TextureOpacity"/>
            <Property name="OpacityThreshold"/>
            <Property name="GradientShading"/>
            <Property name="PreIntegration"/>
            <Property name="SliceMode"/>
            <Property name="Tau"/>
            <Property name="ClusterSize"/>
            <Property name="SliceSampleDistance"/>
            <Property name="PipelineReport"/>
            <Property name="PipelineError"/>
            <Property name="BodyView"/>
            <Property name="AdvectedVectors"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                       property="Representation"
                                       value="Curvilinear Texture Advection"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
