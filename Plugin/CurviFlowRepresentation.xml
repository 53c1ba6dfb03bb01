<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <!-- vtkCurvilinearTextureAdvectionRepresentation -->
    <RepresentationProxy name="CurviFlowTextureAdvectionRepresentation"
                         class="vtkCurvilinearTextureAdvectionRepresentation"
                         processes="client|renderserver|dataserver">
      <Documentation short_help="The grid as it is, by texture advection and P-Space slicing.">
        Resamples the grid's vectors to C-Space, advects a noise or dye texture and slices the
        curvilinear grid in P-Space (no tetrahedralization, no box). The colour and opacity
        transfer functions apply to the advected texture (values in [0, 1]).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkStructuredGrid"/>
        </DataTypeDomain>
      </InputProperty>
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
                            number_of_elements="1" default_values="1">
        <BoundsDomain name="bounds" mode="approximate_cell_length" scale_factor="1.0">
          <RequiredProperties>
            <Property function="Input" name="Input"/>
          </RequiredProperties>
        </BoundsDomain>
        <Documentation>The distance over which an opacity applies.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="AdvectionVectors" command="SetVectorsName" number_of_elements="1"
                            default_values="">
        <Documentation>The point vectors to advect along (empty: the active vectors).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TextureSamplingFactor" command="SetSamplingFactor"
                            number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0.25" max="8"/>
        <Documentation>Texels per grid cell along every axis.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AdvectionSteps" command="SetNumberOfSteps" number_of_elements="1"
                         default_values="20">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>Advection steps before the first picture.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TexelsPerStep" command="SetTexelsPerStep"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.01" max="100"/>
        <Documentation>Texels the 95th-percentile speed moves per step.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AdvectedTexture" command="SetInitialTexture" number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="White noise"/>
          <Entry value="1" text="Sparse noise"/>
        </EnumerationDomain>
        <Documentation>The texture advected.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AdvectionScheme" command="SetScheme" number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Semi-Lagrangian"/>
          <Entry value="1" text="MacCormack"/>
        </EnumerationDomain>
        <Documentation>How each step transports the texture (MacCormack keeps it sharp).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AdvectionBackend" command="SetBackend" number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="CPU"/>
          <Entry value="1" text="GPU"/>
        </EnumerationDomain>
        <Documentation>GPU (CPU fall-back with a warning) or CPU.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SliceMode" command="SetMode" number_of_elements="1"
                         default_values="4">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Per cell"/>
          <Entry value="1" text="Clustered"/>
          <Entry value="2" text="Boundary subdivision"/>
          <Entry value="4" text="Adaptive"/>
        </EnumerationDomain>
        <Documentation>How the grid is sliced: every cell, clusters of ClusterSize cells, the refined boundary, or adaptive clusters within Tau pixels of per cell.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tau" command="SetTau" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.01" max="64"/>
        <Documentation>Adaptive: every grid node drawn within this many pixels of per cell.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ClusterSize" command="SetClusterSize" number_of_elements="3"
                         default_values="2 2 2">
        <IntRangeDomain name="range" min="1 1 1"/>
        <Documentation>Clustered: cells per cluster along i, j, k.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SliceSampleDistance" command="SetSampleDistance"
                            number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Distance between slices (0: 256 over the depth).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="StepsPerFrame" command="SetStepsPerFrame" number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>Advection steps every render (0: a still picture).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Shade" command="SetShade" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Gradient shading of the texture.</Documentation>
      </IntVectorProperty>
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
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Curvilinear Texture Advection">
            <Property name="AdvectionVectors"/>
            <Property name="TextureSamplingFactor"/>
            <Property name="AdvectionSteps"/>
            <Property name="TexelsPerStep"/>
            <Property name="AdvectedTexture"/>
            <Property name="AdvectionScheme"/>
            <Property name="AdvectionBackend"/>
            <Property name="SliceMode"/>
            <Property name="Tau"/>
            <Property name="ClusterSize"/>
            <Property name="SliceSampleDistance"/>
            <Property name="StepsPerFrame"/>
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
