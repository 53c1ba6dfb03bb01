<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <!-- vtkCToCSpaceResample -->
    <SourceProxy name="CurviFlowCurvilinearToCSpace" class="vtkCToCSpaceResample"
                 label="Curvilinear To C-Space">
      <Documentation short_help="Velocity of a curvilinear grid in its computational space."
                     long_help="Transforms the point vectors of a structured grid (or a multi-block of them) into C-Space by the inverse Jacobian and resamples them to an image (a 3D texture).">
        Curvilinear To C-Space maps the grid's point vectors v to C-Space, u = J^-1 v, with
        central differences (one-sided at the faces, across block interfaces for multi-blocks),
        and resamples u onto an image of SamplingFactor times the grid's cells per axis. The
        output carries "CSpaceVelocity" in normalised texture units, the "ValidMask" of
        singular and blanked nodes, "QualityFlags", and the detected periodic axes.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkStructuredGrid"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="3"/>
        <Documentation>A vtkStructuredGrid, or a multi-block of them, with point vectors.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputVectors" label="Vectors"
                            command="SetInputArrayToProcess" number_of_elements="5"
                            element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Vectors" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point vectors to transform (the velocity).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="SamplingFactor" command="SetSamplingFactor"
                            number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0.001" max="1000"/>
        <Documentation>Texels per grid cell along every axis (1: one texel per node).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AxisSamplingFactors" command="SetAxisSamplingFactors"
                            number_of_elements="3" default_values="1 1 1">
        <Documentation>Per-axis factors multiplying SamplingFactor.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="OutputDimensions" command="SetOutputDimensions"
                         number_of_elements="3" default_values="0 0 0">
        <Documentation>Texels per axis; an entry of 0 or less is derived from the sampling factors.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PowerOfTwo" command="SetPowerOfTwo" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Round the texture's dimensions up to powers of two.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AutoDetectPeriodicity" command="SetAutoDetectPeriodicity"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Detect O-grid seams (coincident first and last planes) and wrap them.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PeriodicAxes" command="SetPeriodicAxes" number_of_elements="3"
                         default_values="0 0 0">
        <Documentation>Axes forced periodic (1) regardless of detection.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseBlanking" command="SetUseBlanking" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Honour the grid's blanking (IBlank, ghost arrays): blanked nodes become holes.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SanitizeNonFiniteVectors" command="SetSanitizeNonFiniteVectors"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Replace non-finite vectors by zero (and flag them) instead of failing.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumOutputMemory" command="SetMaximumOutputMemory"
                            number_of_elements="1" default_values="4096">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Largest output in MiB; a larger texture is an error.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="CurviFlow"/>
      </Hints>
    </SourceProxy>

    <!-- vtkTextureSeeding -->
    <SourceProxy name="CurviFlowTextureSeeding" class="vtkTextureSeeding"
                 label="Texture Seeding">
      <Documentation short_help="The initial texture of a Texture Advection (noise or dye)."
                     long_help="Puts a noise or dye texture on the C-Space images of Curvilinear To C-Space.">
        Texture Seeding puts the texture a Texture Advection starts from on the C-Space images
        of Curvilinear To C-Space, as the point array InitialTexture: white noise, sparse noise
        spots (within SeedRegionArrayName's region where given), a dye box or sphere in C-Space,
        or dye at P-Space seeds (Seeds, located in Grid). Connect it to a Texture Advection's
        Initial Texture input with Initial Texture "Input texture".
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>The C-Space image of Curvilinear To C-Space.</Documentation>
      </InputProperty>
      <InputProperty name="Grid" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkStructuredGrid"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>For dye seeds: the P-Space grid the C-Space image was made from.</Documentation>
      </InputProperty>
      <InputProperty name="Seeds" command="SetInputConnection" port_index="2">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>For dye seeds: P-Space points and lines (a Line or Point Cloud source).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Texture" command="SetTexture" number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="White noise"/>
          <Entry value="1" text="Sparse noise"/>
          <Entry value="2" text="Dye box"/>
          <Entry value="3" text="Dye sphere"/>
          <Entry value="5" text="Dye seeds"/>
        </EnumerationDomain>
        <Documentation>The texture (Dye seeds: at the Seeds, located in Grid).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RandomSeed" command="SetSeed" number_of_elements="1"
                         default_values="0">
        <Documentation>The noise's random seed.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SpotDensity" command="SetSpotDensity" number_of_elements="1"
                            default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Sparse noise: the share of the region's texels a spot starts at.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SpotRadius" command="SetSpotRadius" number_of_elements="1"
                            default_values="1.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Sparse noise: the spots' radius in texels.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DyeRadius" command="SetDyeRadius" number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Dye sphere and dye seeds: the radius in C-Space node units.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DyeCenter" command="SetDyeCenter" number_of_elements="3"
                            default_values="0 0 0">
        <Documentation>Dye sphere: its centre in C-Space.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DyeBox" command="SetDyeBox" number_of_elements="6"
                            default_values="0 1 0 1 0 1">
        <Documentation>Dye box: i, j and k ranges in C-Space.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="SeedRegionArrayName" command="SetSeedRegionArrayName"
                            number_of_elements="1" default_values="">
        <Documentation>A one-component point array of the C-Space image where seeds may go (empty: everywhere).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="CurviFlow"/>
      </Hints>
    </SourceProxy>

    <!-- vtkOpenGLTextureAdvection -->
    <SourceProxy name="CurviFlowTextureAdvection" class="vtkOpenGLTextureAdvection"
                 label="Texture Advection">
      <Documentation short_help="Dense texture advection in C-Space (GPU, CPU fall-back)."
                     long_help="Advects a noise or dye texture through the C-Space velocity of Curvilinear To C-Space.">
        Texture Advection runs NumberOfSteps semi-Lagrangian (or MacCormack, or level-set)
        steps of a noise or dye texture through the C-Space velocity image of Curvilinear To
        C-Space, on the GPU (falling back to the CPU with a warning when no usable OpenGL
        context is there) or on the CPU. Dye seeds may come from P-Space points or lines
        (Seeds, with the grid the image was made from as Grid).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>The C-Space image of Curvilinear To C-Space.</Documentation>
      </InputProperty>
      <InputProperty name="InitialTextureInput" command="SetInputConnection" port_index="1"
                     label="Initial Texture Input">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>With Initial Texture "Input texture": the texture to advect (Texture Seeding's output).</Documentation>
      </InputProperty>
      <InputProperty name="Grid" command="SetInputConnection" port_index="2">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkStructuredGrid"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>For dye seeds: the P-Space grid the C-Space image was made from.</Documentation>
      </InputProperty>
      <InputProperty name="Seeds" command="SetInputConnection" port_index="3">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>For dye seeds: P-Space points and lines (a Line or Point Cloud source).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Backend" command="SetBackend" number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="CPU"/>
          <Entry value="1" text="GPU"/>
        </EnumerationDomain>
        <Documentation>GPU (falls back to the CPU with a warning) or CPU.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSteps" command="SetNumberOfSteps" number_of_elements="1"
                         default_values="10">
        <IntRangeDomain name="range" min="0" max="1000000"/>
        <Documentation>Advection steps.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimeStep" command="SetTimeStep" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Time step in the data's time units; 0 chooses it from TexelsPerStep.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TexelsPerStep" command="SetTexelsPerStep"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.000001" max="1000000"/>
        <Documentation>With TimeStep 0: texels the 95th-percentile speed moves per step.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Integrator" command="SetIntegrator" number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Euler"/>
          <Entry value="1" text="RK2"/>
          <Entry value="2" text="RK4"/>
        </EnumerationDomain>
        <Documentation>The back-trace's integrator.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Scheme" command="SetScheme" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Semi-Lagrangian"/>
          <Entry value="1" text="MacCormack"/>
          <Entry value="2" text="Level set"/>
        </EnumerationDomain>
        <Documentation>How each step transports the values (MacCormack and the level set keep dye sharp).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Property"/>
          <Entry value="1" text="Coordinates"/>
        </EnumerationDomain>
        <Documentation>Advect the values, or the texture coordinates (no accumulated diffusion).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="InitialTexture" command="SetInitialTexture" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="White noise"/>
          <Entry value="1" text="Sparse noise"/>
          <Entry value="2" text="Dye box"/>
          <Entry value="3" text="Dye sphere"/>
          <Entry value="4" text="Input texture"/>
          <Entry value="5" text="Dye seeds"/>
        </EnumerationDomain>
        <Documentation>The texture advected (Dye seeds: at the Seeds, located in Grid; Input texture: the Initial Texture Input's, e.g. Texture Seeding).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RandomSeed" command="SetSeed" number_of_elements="1"
                         default_values="0">
        <Documentation>Random seed of the noise.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SpotRadius" command="SetSpotRadius" number_of_elements="1"
                            default_values="1.5">
        <DoubleRangeDomain name="range" min="0" max="1000000"/>
        <Documentation>Sparse noise: the spots' radius in texels.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SpotDensity" command="SetSpotDensity" number_of_elements="1"
                            default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Sparse noise: about this share of the texels is covered.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DyeRadius" command="SetDyeRadius" number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Dye sphere and dye seeds: the radius in C-Space node units.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Attenuation" command="SetAttenuation" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Per-step fading of the values (a trail behind injected dye).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ContinuousInjection" command="SetContinuousInjection"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Re-inject the initial dye every step (streaklines).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TexturePrecision" command="SetTexturePrecision"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="float32"/>
          <Entry value="1" text="float16"/>
          <Entry value="2" text="uint8"/>
        </EnumerationDomain>
        <Documentation>Storage precision of the texture between steps.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="CurviFlow"/>
      </Hints>
    </SourceProxy>

    <!-- vtkCSpacePathAccuracy -->
    <SourceProxy name="CurviFlowCSpacePathAccuracy" class="vtkCSpacePathAccuracy"
                 label="C-Space Path Accuracy">
      <Documentation short_help="How far C-Space paths drift from P-Space streamlines."
                     long_help="Integrates paths in C-Space and in P-Space (RK45) from the same seeds and maps their deviation per cell.">
        C-Space Path Accuracy integrates paths from NumberOfSeeds seeds (or the points of
        Seeds) in C-Space (RK4) and in P-Space (vtkStreamTracer, RK45 to MaximumError) for the
        same times over PathLength cells and records the largest deviation in each cell (cell
        array "CSpacePathDeviation", in cells) and the median, 90th percentile and maximum in
        the field data.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkStructuredGrid"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="3"/>
        <Documentation>A vtkStructuredGrid with point vectors.</Documentation>
      </InputProperty>
      <InputProperty name="Seeds" command="SetInputConnection" port_index="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional seed points in P-Space.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputVectors" label="Vectors"
                            command="SetInputArrayToProcess" number_of_elements="5"
                            element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Vectors" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point vectors to trace.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfSeeds" command="SetNumberOfSeeds" number_of_elements="1"
                         default_values="64">
        <IntRangeDomain name="range" min="1" max="100000"/>
        <Documentation>Built-in seeds at interior nodes (without Seeds).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RandomSeed" command="SetSeed" number_of_elements="1"
                         default_values="0">
        <Documentation>Random seed of the built-in seeds.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PathLength" command="SetPathLength" number_of_elements="1"
                            default_values="10">
        <DoubleRangeDomain name="range" min="0.001" max="1000000"/>
        <Documentation>Path length in cells (the seeds' median cell size).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumError" command="SetMaximumError"
                            number_of_elements="1" default_values="1e-7">
        <DoubleRangeDomain name="range" min="1e-14" max="1"/>
        <Documentation>Relative error bound of the P-Space RK45 reference.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="CurviFlow"/>
      </Hints>
    </SourceProxy>

    <!-- vtkCurvilinearWallFilter -->
    <SourceProxy name="CurviFlowCurvilinearWalls" class="vtkCurvilinearWallFilter"
                 label="Curvilinear Walls">
      <Documentation short_help="The body of a curvilinear CFD grid: its no-slip wall faces."
                     long_help="Extracts the boundary faces of a structured grid where the flow is at rest (no-slip walls) as a surface.">
        Curvilinear Walls finds the walls of a body-fitted grid from its flow: a quad of a
        boundary face belongs to a wall when the speed of the chosen vectors at its four nodes
        is at most RelativeSpeedTolerance times the largest speed. Faces can be forced whole or
        left out of the detection (bits: 1 i-min, 2 i-max, 4 j-min, 8 j-max, 16 k-min,
        32 k-max). The output carries the cell arrays "WallFace" and "BlockIndex".
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkStructuredGrid"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="3"/>
        <Documentation>A vtkStructuredGrid, or a multi-block of them, with point vectors.</Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputVectors" label="Vectors"
                            command="SetInputArrayToProcess" number_of_elements="5"
                            element_types="0 0 0 0 2" animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Vectors" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point vectors whose rest marks a wall (the velocity).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="RelativeSpeedTolerance" command="SetRelativeSpeedTolerance"
                            number_of_elements="1" default_values="0.001">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Speed at rest, relative to the largest speed.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="DetectedFaces" command="SetDetectedFaces" number_of_elements="1"
                         default_values="63">
        <IntRangeDomain name="range" min="0" max="63"/>
        <Documentation>Faces searched for walls at rest (bits as above).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ForcedFaces" command="SetForcedFaces" number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" max="63"/>
        <Documentation>Faces taken whole as walls, whatever the flow (bits as above).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="CurviFlow"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="sources">
    <!-- vtkCurvilinearFlowSource: the analytic grids the project is tested on -->
    <SourceProxy name="CurviFlowCurvilinearFlowSource" class="vtkCurvilinearFlowSource"
                 label="Curvilinear Flow Source">
      <Documentation short_help="Analytic flows on curvilinear grids, built to be hard."
                     long_help="A structured grid with an analytic point velocity: O-grids about a cylinder (rigid rotation or potential flow), a graded boundary layer, a folded grid, a delta wing at incidence on a conical grid graded towards the wing with a singular apex line and a pair of leading-edge vortices, and unsteady time series: the double gyre, a rotating grid, a vortex street.">
        The analytic cases the project is tested on, for trying the method on grids that are
        hard by construction: grading of 10^4 : 1 and more, singular lines, thin bodies,
        vortices. The point vectors are "Velocity".
      </Documentation>
      <IntVectorProperty name="Case" command="SetCase" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Affine"/>
          <Entry value="1" text="Sheared"/>
          <Entry value="2" text="Cylinder (rigid rotation)"/>
          <Entry value="3" text="Cylinder (the paper's)"/>
          <Entry value="4" text="Potential flow about a cylinder"/>
          <Entry value="5" text="Boundary layer"/>
          <Entry value="6" text="Folded grid"/>
          <Entry value="7" text="Delta wing with leading-edge vortices"/>
          <Entry value="8" text="Double gyre (unsteady)"/>
          <Entry value="9" text="Rotating grid (unsteady, moving grid)"/>
          <Entry value="10" text="Vortex street past a cylinder (unsteady)"/>
        </EnumerationDomain>
        <Documentation>The analytic case. The unsteady ones (double gyre, rotating grid, vortex
          street) are time series of NumberOfTimeSteps steps, TimeStepSpacing apart.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Dimensions" command="SetDimensions" number_of_elements="3"
                         default_values="16 16 16">
        <IntRangeDomain name="range" min="2 2 1"/>
        <Documentation>Nodes along i, j, k.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="WallGradingRatio" command="SetWallGradingRatio"
                            number_of_elements="1" default_values="10000">
        <DoubleRangeDomain name="range" min="1" max="1e12"/>
        <Documentation>Delta wing: the largest over the smallest wall-normal spacing.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LeadingEdgeSweep" command="SetLeadingEdgeSweep"
                            number_of_elements="1" default_values="65">
        <DoubleRangeDomain name="range" min="1" max="89"/>
        <Documentation>Delta wing: the leading edges' sweep, degrees.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AspectRatio" command="SetAspectRatio" number_of_elements="1"
                            default_values="1000">
        <DoubleRangeDomain name="range" min="1"/>
        <Documentation>Boundary layer: the streamwise over the first wall-normal spacing.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="IncludeAxis" command="SetIncludeAxis" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Cylinder: radial lines from the axis (a singular line).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfTimeSteps" command="SetNumberOfTimeSteps"
                         number_of_elements="1" default_values="21">
        <IntRangeDomain name="range" min="1" max="1000000"/>
        <Documentation>Unsteady cases: the number of time steps.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimeStepSpacing" command="SetTimeStepSpacing"
                            number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="1e-12" max="1e12"/>
        <Documentation>Unsteady cases: the time between steps (the double gyre and the rotating
          grid have a period of 10, the vortex street of 5).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
        <Documentation>The times of the unsteady cases' steps, for the animation.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="CurviFlow"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
