<ServerManagerConfiguration>
  <!-- Global Cube Radiosity: vtkGlobalCubeRadiosity -->
  <ProxyGroup name="filters">
    <SourceProxy name="GlobalCubeRadiosity" class="vtkGlobalCubeRadiosity" label="Global Cube Radiosity">
      <Documentation
        long_help="Volume radiosity: the equilibrium of light in a scattering, absorbing, emitting volume, with the global cube."
        short_help="Volume radiosity with the global cube.">
        Around every voxel the whole volume is projected onto the six faces of a small cube
        (FrameBufferSize x FrameBufferSize pixels each), corrected by precomputed tables, and the
        per-face radiances are relaxed until the energy balances. Input: image data with a Source
        (emitted radiance) and an Opacity array, optionally Albedo and Anisotropy (Henyey-Greenstein
        g), point or cell data, 1 or 3 components. Outputs: the image with Radiosity,
        RadiosityFaces, IncidentRadiation (G averaged over each voxel) and AbsorbedPower (and the run summary in its field
        data), the element hierarchy, and the convergence log.
      </Documentation>
      <OutputPort name="Radiosity" index="0" />
      <OutputPort name="Hierarchy" index="1" />
      <OutputPort name="Convergence" index="2" />

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="any" />
        <Documentation>Image data with the Source and Opacity arrays.</Documentation>
      </InputProperty>

      <StringVectorProperty name="SourceArray" label="Source Array" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" default_values_delimiter=";"
        default_values="0;0;0;0;Source" animateable="0">
        <GlobalCubeArrayListDomain name="array_list" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </GlobalCubeArrayListDomain>
        <Documentation>Emitted radiance per voxel (>= 0; 1 or 3 components).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="OpacityArray" label="Opacity Array" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" default_values_delimiter=";"
        default_values="1;0;0;0;Opacity" animateable="0">
        <GlobalCubeArrayListDomain name="array_list" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </GlobalCubeArrayListDomain>
        <Documentation>Fraction of light removed over OpacityUnitDistance, in [0, 1].</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="AlbedoArray" label="Albedo Array" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" default_values_delimiter=";"
        default_values="2;0;0;0;Albedo" animateable="0">
        <GlobalCubeArrayListDomain name="array_list" input_domain_name="input_array" none_string="(none)">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </GlobalCubeArrayListDomain>
        <Documentation>Single-scattering albedo per voxel in [0, 1]; (none): the Albedo value below.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="AnisotropyArray" label="Anisotropy Array" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" default_values_delimiter=";"
        default_values="3;0;0;0;Anisotropy" animateable="0">
        <GlobalCubeArrayListDomain name="array_list" input_domain_name="input_array" none_string="(none)">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </GlobalCubeArrayListDomain>
        <Documentation>Henyey-Greenstein asymmetry g per voxel in (-1, 1); (none): isotropic.</Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="Accuracy" command="SetAccuracy" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Custom" />
          <Entry value="1" text="Draft" />
          <Entry value="2" text="Balanced" />
          <Entry value="3" text="Precise" />
          <Entry value="4" text="Reference" />
        </EnumerationDomain>
        <Documentation>Settings that trade accuracy for time, chosen from the measured Pareto front (docs/accuracy.md gives each preset's error and cost): Draft (R 4, tolerance 1e-2), Balanced (R 8, 1e-3), Precise (R 16, 1e-4), Reference (R 64, 1e-6). Draft, Balanced, Precise and Reference fix the frame-buffer size, tolerance, acceleration, hierarchy, final gathers and multi-level gather (the faster presets use the hierarchy on grids of 32 voxels or more along an axis, and gather multi-level on grids of 64 or more); Custom uses the properties below as set.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FrameBufferSize" command="SetFrameBufferSize" number_of_elements="1" default_values="16">
        <IntRangeDomain name="range" min="1" max="1024" />
        <Documentation>Pixels per edge of each of the six faces of the global cube (R). Cost grows as R^2.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Accuracy" value="0" />
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="ConvergenceTolerance" command="SetConvergenceTolerance" number_of_elements="1" default_values="1e-4">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Relaxation stops when the largest relative change of a face radiance in one step is below this.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Accuracy" value="0" />
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="HierarchyLevels" command="SetHierarchyLevels" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="30" />
        <Documentation>Levels of the Haar hierarchy above the voxels (the hierarchical global cube): the coarsest level's cells of 2^M voxels are solved first and refined where the oracles say, down to the voxels. 0: the flat global cube. The Hierarchy output shows the elements per level.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Accuracy" value="0" />
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="EmissionThreshold" command="SetEmissionThreshold" number_of_elements="1" default_values="0.05" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Static oracle: refine a cluster where a Haar detail of the Source inside it exceeds this fraction of the largest Source.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Accuracy" value="0" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OpacityThreshold" command="SetOpacityThreshold" number_of_elements="1" default_values="0.05" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Static oracle: refine a cluster where a Haar detail of the opacity (in [0, 1]) inside it exceeds this.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Accuracy" value="0" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RadiosityThreshold" command="SetRadiosityThreshold" number_of_elements="1" default_values="0.05" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Dynamic oracle: refine a cluster whose face radiances differ, among themselves or from their neighbours', by more than this fraction of the scene's radiosity range (lamps excluded).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Accuracy" value="0" />
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="FinalGathers" command="SetFinalGathers" number_of_elements="1" default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100" />
        <Documentation>Sweeps of every voxel at FrameBufferSize from the hierarchy's converged light at the end of a hierarchical run: each brings the answer closer to the flat solve's (by how much: docs/benchmarks.md), at the cost of one flat sweep.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Accuracy" value="0" />
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="GatherLevels" command="SetGatherLevels" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="16" />
        <Documentation>Levels of cells a pixel's ray samples, the voxels counted. Beyond a near field the ray samples cells of 2^m voxels, coarser with distance, whose transmittance and radiance are pre-integrated along the six directions of the cube's faces: its steps grow with the logarithm of the grid's size. 1: every ray samples the voxels (the single-level gather).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Accuracy" value="0" />
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="GatherFootprint" command="SetGatherFootprint" number_of_elements="1" default_values="4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.25" max="64" />
        <Documentation>With GatherLevels above 1: a ray samples cells of 2^m voxels from the distance at which a pixel of the cube is 2^m / GatherFootprint voxels wide. Larger is faster and coarser (what it costs in accuracy: docs/benchmarks.md).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Accuracy" value="0" />
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="GatherLevels" value="1" inverse="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Albedo" command="SetAlbedo" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Single-scattering albedo where no Albedo array is selected.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OpacityUnitDistance" command="SetOpacityUnitDistance" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>The distance over which Opacity is the fraction of light removed; 0: the mean voxel spacing (opacity per voxel).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations" number_of_elements="1" default_values="1000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" />
        <Documentation>Relaxation steps at most; a run that stops here reports Converged = 0.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Backend" command="SetBackend" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto" />
          <Entry value="1" text="OpenGL" />
          <Entry value="2" text="CPU" />
        </EnumerationDomain>
        <Documentation>Where the global cube runs: Auto (OpenGL on a GPU, else the CPU; the run summary's BackendChoice says why), OpenGL (3D textures on an OpenGL context of its own), CPU (exact voxel traversal, all cores). Both compute the same discretisation.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Device" command="SetDevice" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto" />
          <Entry value="1" text="Software" />
          <Entry value="2" text="GPU" />
        </EnumerationDomain>
        <Documentation>The OpenGL backend's device: a GPU through EGL's device platform where there is one (Auto), Mesa's software renderer, or a GPU only. Inside a process that already has an OpenGL window (the ParaView GUI), the backend uses an offscreen window of its own on the X display; the run summary's Device says which.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Backend" value="2" inverse="1" />
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="Acceleration" command="SetAcceleration" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto" />
          <Entry value="1" text="Jacobi" />
          <Entry value="2" text="Krylov" />
          <Entry value="3" text="Diffusion" />
        </EnumerationDomain>
        <Documentation>How the relaxation converges: Jacobi sweeps; GMRES with the sweep as its operator (Krylov); or GMRES preconditioned by a diffusion solve of the slow, smooth error modes (Diffusion: diffusion synthetic acceleration, the fastest in optically thick media at albedo near 1). Auto: Jacobi while it converges fast, then Diffusion.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Accuracy" value="0" />
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="DirectLight" command="SetDirectLight" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto" />
          <Entry value="1" text="On" />
          <Entry value="2" text="Off" />
        </EnumerationDomain>
        <Documentation>The light straight from the emitters, by rays aimed at clusters of them with exact transmittance, before the global cube relaxes the scattered light: it removes the ray effects of small bright sources (voxels left dark between the cube's fixed directions). Auto runs it where a small share of the voxels emits most of the light; the run summary (Effects) says which and why. Off: the global cube gathers the emitters with the rest of the light.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="IncidentRadiationEverywhere" command="SetIncidentRadiationEverywhere" number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Compute IncidentRadiation in empty voxels (opacity 0) too. Off saves that share of the final pass where most of the volume is empty; the output then has an IncidentRadiationComputed array (1 where G was computed).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>CPU threads; 0: all cores.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MemoryLimit" command="SetMemoryLimit" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>MiB a run may use (checked against its estimate before anything is allocated); 0: the available physical memory.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Arrays">
        <Property name="SourceArray" />
        <Property name="OpacityArray" />
        <Property name="AlbedoArray" />
        <Property name="AnisotropyArray" />
        <Property name="Albedo" />
        <Property name="OpacityUnitDistance" />
      </PropertyGroup>
      <PropertyGroup label="Accuracy">
        <Property name="Accuracy" />
        <Property name="FrameBufferSize" />
        <Property name="ConvergenceTolerance" />
        <Property name="MaximumIterations" />
        <Property name="Acceleration" />
        <Property name="DirectLight" />
        <Property name="GatherLevels" />
        <Property name="GatherFootprint" />
      </PropertyGroup>
      <PropertyGroup label="Hierarchy">
        <Property name="HierarchyLevels" />
        <Property name="EmissionThreshold" />
        <Property name="OpacityThreshold" />
        <Property name="RadiosityThreshold" />
        <Property name="FinalGathers" />
      </PropertyGroup>
      <PropertyGroup label="Backend">
        <Property name="Backend" />
        <Property name="Device" />
        <Property name="NumberOfThreads" />
      </PropertyGroup>
      <PropertyGroup label="Advanced">
        <Property name="IncidentRadiationEverywhere" />
        <Property name="MemoryLimit" />
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="Global Illumination" />
        <!-- The light as a slice coloured by IncidentRadiation (the output's active scalars, on a
             log colour map: vtkGlobalCubePluginDefaults.h); the hierarchy and the convergence
             log are there to show, not shown by themselves. -->
        <RepresentationType view="RenderView" type="Slice" port="0" />
        <View type="None" port="1" />
        <View type="None" port="2" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <!-- Global Cube Scene: vtkGlobalCubeScene -->
  <ProxyGroup name="sources">
    <SourceProxy name="GlobalCubeScene" class="vtkGlobalCubeScene" label="Global Cube Scene">
      <Documentation
        long_help="A procedural scene for the global cube (Source, Opacity, Albedo arrays)."
        short_help="A procedural scene for the global cube.">
        The scenes of the validation (isothermal-cube, burns-christon, scattering-cube,
        point-source, wall, haze-block) and the paper's RGB rooms (lounge, entrance; see
        `globalcube scenes`), on a Size^3 grid (0: the scene's default size), with the scene's
        default parameters.
      </Documentation>
      <StringVectorProperty name="SceneName" command="SetSceneName" number_of_elements="1" default_values="haze-block">
        <StringListDomain name="list">
          <String value="haze-block" />
          <String value="wall" />
          <String value="isothermal-cube" />
          <String value="burns-christon" />
          <String value="scattering-cube" />
          <String value="point-source" />
          <String value="lounge" />
          <String value="entrance" />
        </StringListDomain>
        <Documentation>Which scene.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Size" command="SetSize" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1024" />
        <Documentation>Voxels per axis (0: the scene's default).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Global Illumination" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
