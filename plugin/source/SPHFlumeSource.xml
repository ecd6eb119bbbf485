<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SPHFlume" class="vtkSPHFlumeSource" label="SPH Flume">
      <Documentation
        long_help="Runs an sph-flume scene (2-D weakly compressible SPH) as a time-dependent source."
        short_help="SPH wave flume simulation.">
        Reads a scene file (JSON), runs it with the sph-flume core on the CPU or a CUDA GPU and
        produces the particles at the scene's output times. Moving to a later time advances the
        run; frames already computed are kept (within FrameMemoryBudget) so going back is
        instant; an earlier frame that is no longer kept is recomputed from t = 0. Changing any
        property restarts the run. With a CheckpointFile the run starts from that checkpoint
        (a long run resumed in the GUI or pvbatch). Output 0: particles in the x-z plane (y = 0) with Velocity,
        Pressure, Density, Type (0 fluid, 1 fixed boundary, 2 moving boundary) and Part (see the
        field array PartNames). Output 1: the gauge levels and probe pressures sampled by the
        run so far, with a time column.
      </Documentation>

      <StringVectorProperty name="SceneFile" command="SetSceneFile" number_of_elements="1"
                            panel_visibility="default">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser extensions="json" file_description="sph-flume scene"/>
        </Hints>
        <Documentation>
          The scene (JSON): domain, fluid regions, solids and their motion, gauges, probes,
          physics and run settings. Examples are in states/scenes/.
        </Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="CheckpointFile" command="SetCheckpointFile" number_of_elements="1"
                            default_values="" panel_visibility="default">
        <FileListDomain name="files"/>
        <Hints>
          <FileChooser file_description="sph-flume checkpoint"/>
        </Hints>
        <Documentation>
          Optional: a checkpoint (DIR/checkpoint, written by sphflume run --checkpoint-every
          SECONDS, on SIGINT/SIGTERM, or by sphflume resume) to start the run from instead of
          t = 0. The scene and its properties must be those of the checkpointed run; EndTime and
          OutputInterval may differ (a later EndTime goes on past the run's end). Output times
          before the checkpoint are computed from t = 0. A truncated, corrupt or foreign file, or
          a scene that no longer matches it (the first differing field is named), is an error.
          On the same backend the run continues digit for digit as if it had never stopped.
        </Documentation>
      </StringVectorProperty>

      <DoubleVectorProperty name="Dp" command="SetDp" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Initial particle spacing dp in metres; 0 keeps the scene's dp. Halving dp gives four
          times the particles and about eight times the run time.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="EndTime" command="SetEndTime" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Simulated time to run to, in seconds; 0 keeps the scene's run.end_time.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="OutputInterval" command="SetOutputInterval" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Time between output frames (the animation's time steps), in seconds; 0 keeps the
          scene's run.output_interval. A whole multiple of the scene's gauge interval keeps the
          run identical to the command line's.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="Backend" command="SetBackend" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="auto"/>
          <Entry value="1" text="cpu"/>
          <Entry value="2" text="cuda"/>
        </EnumerationDomain>
        <Documentation>
          Where the particles are computed: auto (a CUDA GPU when one is usable, else the CPU),
          cpu, or cuda (an error when no GPU is usable).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="AbsorbingPiston" command="SetAbsorbingPiston" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="as the scene says"/>
          <Entry value="1" text="absorbing"/>
          <Entry value="2" text="re-reflecting"/>
        </EnumerationDomain>
        <Documentation>
          The piston wavemaker: as the scene's motion.wave.absorption says; absorbing (it swallows
          the waves a structure sends back, as a river does, so that a long run holds a steady
          train; the Gauges table gets its level and correction columns); or re-reflecting (the
          seed's protocol: what comes back is reflected again). Applied after Overrides.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Threads" command="SetThreads" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>
          CPU threads for the cpu backend; 0 uses all cores.
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="Overrides" command="AddOverride" clean_command="RemoveAllOverrides"
                            repeat_command="1" number_of_elements_per_command="1" number_of_elements="0"
                            panel_visibility="advanced">
        <Documentation>
          Scene overrides, one per entry, in the command line's --set form "key.path=value",
          e.g. "physics.alpha=0.02" or "fluid.0.box.max.1=0.4". The value is read as JSON when
          it is valid JSON, else as a string. Applied after Dp, EndTime and OutputInterval.
        </Documentation>
      </StringVectorProperty>

      <DoubleVectorProperty name="FrameMemoryBudget" command="SetFrameMemoryBudget" number_of_elements="1"
                            default_values="1024" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Memory (MB) for kept frames. When the frames computed so far need more, the least
          recently shown go; going back to one of those reruns the scene from t = 0.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
        <Documentation>The output times of the scene.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeRange" information_only="1">
        <TimeRangeInformationHelper/>
      </DoubleVectorProperty>

      <IntVectorProperty name="KeptFrames" command="GetNumberOfKeptFrames" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>How many frames are kept now.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RunStarts" command="GetNumberOfRunStarts" information_only="1">
        <SimpleIntInformationHelper/>
        <Documentation>How many times the run was started from t = 0 in this configuration or before (a restart means a frame was recomputed).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SimulationTime" command="GetSimulationTime" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>The simulated time the run has reached (s).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RunStartTime" command="GetRunStartTime" information_only="1">
        <SimpleDoubleInformationHelper/>
        <Documentation>The time the current run started from (s): 0, or the CheckpointFile's time.</Documentation>
      </DoubleVectorProperty>

      <OutputPort name="Particles" index="0"/>
      <OutputPort name="Gauges" index="1"/>

      <Hints>
        <ShowInMenu category="SPH"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
