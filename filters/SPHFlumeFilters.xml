<ServerManagerConfiguration>
  <!-- What every SPH filter shares (vtkSPHParticleFilter): the particles and how to read
       them. The filters inherit these properties (base_proxygroup/base_proxyname). -->
  <ProxyGroup name="sphflume_filter_base">
    <SourceProxy name="SPHParticleFilter" class="vtkSPHParticleFilter">
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <Documentation>Particles (points with point arrays), from SPH Flume or another SPH code.</Documentation>
      </InputProperty>

      <StringVectorProperty name="DensityArrayName" command="SetDensityArrayName" number_of_elements="1"
                            default_values="Density" panel_visibility="advanced">
        <Documentation>Point array with the particle density (kg/m^3): Density for SPH Flume, Rhop for DualSPHysics.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="TypeArrayName" command="SetTypeArrayName" number_of_elements="1"
                            default_values="Type" panel_visibility="advanced">
        <Documentation>Point array with the particle type; particles whose type is FluidType are fluid, the others boundary. Empty or absent: all fluid.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="FluidType" command="SetFluidType" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <Documentation>The type value of fluid particles: 0 for SPH Flume, 3 for DualSPHysics PartVTK files.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmoothingLength" command="SetSmoothingLength" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Smoothing length h (m), kernel support 2h; 0 takes the input's SmoothingLength field (SPH Flume writes it). DualSPHysics 2-D: coefh * sqrt(2) * dp.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ParticleMass" command="SetParticleMass" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Mass of one particle (kg per metre of width in 2-D, rho0 dp^2); 0 takes the input's ParticleMass field.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Kernel" command="SetKernel" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="From data"/>
          <Entry value="1" text="Wendland C2"/>
          <Entry value="2" text="Cubic spline"/>
        </EnumerationDomain>
        <Documentation>Smoothing kernel: from the input's Kernel field (else Wendland C2), or chosen here.</Documentation>
      </IntVectorProperty>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">

    <SourceProxy name="SPHFreeSurface" class="vtkSPHFreeSurface" label="SPH Free Surface"
                 base_proxygroup="sphflume_filter_base" base_proxyname="SPHParticleFilter">
      <Documentation long_help="The free-surface line of 2-D SPH particles." short_help="SPH free surface.">
        Interpolates the particles onto an x-z grid with vtkSPHInterpolator and the scene's
        kernel, and contours the volume fraction (sum of m/rho W over all particles) at 1/2
        where the fluid share is at least 1/2. Output 0: the free-surface polylines. Output 1:
        the grid with VolumeFraction and FluidShare.
      </Documentation>

      <DoubleVectorProperty name="GridSpacingFactor" command="SetGridSpacingFactor" number_of_elements="1"
                            default_values="0.25">
        <DoubleRangeDomain name="range" min="0.01" max="10"/>
        <Documentation>Grid spacing as a fraction of the smoothing length h.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ContourValue" command="SetContourValue" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Volume fraction on the surface (1/2: the level the wave gauges use).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumFluidShare" command="SetMinimumFluidShare" number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Keep the contour where fluid makes up at least this share of the volume fraction (removes wall edges).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumAirSideFraction" command="SetMaximumAirSideFraction" number_of_elements="1"
                            default_values="0.25" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Keep the contour where the volume fraction 2h into its air side is at most this: removes the thin gaps SPH leaves along the bed and walls; 1 keeps every contour.</Documentation>
      </DoubleVectorProperty>

      <OutputPort name="Surface" index="0"/>
      <OutputPort name="Grid" index="1"/>
      <Hints>
        <ShowInMenu category="SPH"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SPHWaveGauge" class="vtkSPHWaveGauge" label="SPH Wave Gauge"
                 base_proxygroup="sphflume_filter_base" base_proxyname="SPHParticleFilter">
      <Documentation long_help="Water levels at gauge positions from SPH particles, now or as hydrographs over all time steps."
                     short_help="SPH wave gauges.">
        The level at x is sph-flume's gauge level (the height where the kernel-interpolated
        volume fraction drops below 1/2 above the bed), the same function the SPH Flume
        source samples with. Output 0: time and one level column per gauge (one row, or one
        row per time step with ComputeOverAllTimeSteps), then one pressure column per probe. Output 1: per gauge the mean level,
        the mean and maximum crest-to-trough wave height (zero up-crossing) in the window.
      </Documentation>

      <IntVectorProperty name="UseSceneGauges" command="SetUseSceneGauges" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Use the gauges of the scene (the input's GaugeNames and GaugeX fields).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="GaugePositions" command="AddGaugePosition" clean_command="RemoveAllGaugePositions"
                            repeat_command="1" number_of_elements_per_command="1" number_of_elements="0">
        <Documentation>More gauge x positions (m); their columns are named x=....</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseSceneProbes" command="SetUseSceneProbes" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Also give the pressure at the scene's probes (the input's ProbeNames, ProbeX, ProbeZ fields), as the run's own sample table does.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Probes" command="AddProbe" clean_command="RemoveAllProbes"
                            repeat_command="1" number_of_elements_per_command="2" number_of_elements="0">
        <Documentation>More pressure probes, as x z pairs (m); their columns are named p(x,z). Pressure: Shepard-normalised kernel interpolation over fluid particles, the core's probe.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ComputeOverAllTimeSteps" command="SetComputeOverAllTimeSteps" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Walk all time steps of the input (running the simulation to its end when needed) and output the hydrographs.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="WindowStart" command="SetWindowStart" number_of_elements="1" default_values="0">
        <Documentation>Start (s) of the time window of the wave statistics.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="WindowEnd" command="SetWindowEnd" number_of_elements="1" default_values="0">
        <Documentation>End (s) of the time window of the wave statistics; not after WindowStart: all times.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LevelZMin" command="SetLevelZMin" number_of_elements="1" default_values="0"
                            panel_visibility="advanced">
        <Documentation>Bottom (m) of the level scan; when LevelZMax is not above it, the input's GaugeZMin/GaugeZMax fields (the run's own range) or its z bounds widened by 2h.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LevelZMax" command="SetLevelZMax" number_of_elements="1" default_values="0"
                            panel_visibility="advanced">
        <Documentation>Top (m) of the level scan; see LevelZMin.</Documentation>
      </DoubleVectorProperty>

      <StringVectorProperty name="PressureArrayName" command="SetPressureArrayName" number_of_elements="1"
                            default_values="Pressure" panel_visibility="advanced">
        <Documentation>Point array with the particle pressure (Pa), for the probes: Pressure for SPH Flume, Press for DualSPHysics.</Documentation>
      </StringVectorProperty>

      <OutputPort name="Levels" index="0"/>
      <OutputPort name="WaveStatistics" index="1"/>
      <Hints>
        <ShowInMenu category="SPH"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SPHPlatePressure" class="vtkSPHPlatePressure" label="SPH Plate Pressure"
                 base_proxygroup="sphflume_filter_base" base_proxyname="SPHParticleFilter">
      <Documentation long_help="Pressure over depth on the upstream and downstream faces of plates, and the net horizontal force per row."
                     short_help="SPH plate-face pressures.">
        Selects boundary particles by part or by box, groups them into rows (by x) and plates
        (by z), and samples the pressure along each plate's upstream and downstream face with
        sph-flume's probe using only the fluid on that side. Output 0: one polyline per face
        with Pressure. Output 1: the profiles (row, plate, face, x, z, pressure). Output 2: the
        horizontal force per row on its upstream and downstream faces and the net force
        (N per metre of width).
      </Documentation>

      <StringVectorProperty name="PartNames" command="SetPartNames" number_of_elements="1" default_values="">
        <Documentation>Parts making up the plates, separated by commas or spaces: names from the PartNames field or Part (Mk) values; a trailing * matches a prefix, e.g. "row_up*".</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="SelectByBox" command="SetSelectByBox" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Select the boundary particles inside Box instead of by part.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Box" command="SetBox" number_of_elements="4" default_values="0 0 0 0">
        <Documentation>xmin xmax zmin zmax (m) of the selection box.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SampleSpacing" command="SetSampleSpacing" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Distance (m) between pressure samples along a face; 0: half the particle spacing.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ParticleSpacing" command="SetParticleSpacing" number_of_elements="1"
                            default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Particle spacing dp (m): a face lies dp/2 beyond the outermost particle centres; 0 takes the input's ParticleSpacing field.</Documentation>
      </DoubleVectorProperty>

      <StringVectorProperty name="PressureArrayName" command="SetPressureArrayName" number_of_elements="1"
                            default_values="Pressure" panel_visibility="advanced">
        <Documentation>Point array with the particle pressure (Pa): Pressure for SPH Flume, Press for DualSPHysics.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="PartArrayName" command="SetPartArrayName" number_of_elements="1"
                            default_values="Part" panel_visibility="advanced">
        <Documentation>Point array telling which object a particle belongs to: Part for SPH Flume (names in the PartNames field), Mk for DualSPHysics.</Documentation>
      </StringVectorProperty>

      <OutputPort name="Faces" index="0"/>
      <OutputPort name="Profiles" index="1"/>
      <OutputPort name="Forces" index="2"/>
      <Hints>
        <ShowInMenu category="SPH"/>
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
