find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(sphflume_unit_tests
  unit/test_kernels.cpp
  unit/test_kernel_correction.cpp
  unit/test_eos.cpp
  unit/test_neighbours.cpp
  unit/test_expression.cpp
  unit/test_scene_errors.cpp
  unit/test_hydrostatic.cpp
  unit/test_dam_break.cpp
  unit/test_wave_theory.cpp
  unit/test_wave_flume.cpp
  unit/test_absorbing_piston.cpp
  unit/test_instability.cpp
  unit/test_gauges.cpp
  unit/test_stability.cpp
  unit/test_standing_wave.cpp
  unit/test_mdbc.cpp
  unit/test_fluid_audit.cpp
  unit/test_scene_fuzz.cpp
  unit/test_checkpoint.cpp
  unit/test_plate_forces.cpp
  unit/test_riemann.cpp
  unit/test_wall_pairs.cpp
  unit/test_positions.cpp)
target_link_libraries(sphflume_unit_tests PRIVATE sphflume_core nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(sphflume_unit_tests PRIVATE SPHFLUME_SCENES="${PROJECT_SOURCE_DIR}/states/scenes"
                                                      SPHFLUME_SOURCE="${PROJECT_SOURCE_DIR}")
# One CTest test per suite, so a suite's expensive run (a settled tank, a dam break) is
# simulated once and shared by its checks.
foreach(suite AbsorbingPiston AbsorberReflection ClosedFlume ClosedFlumeSteep FluidAudit SceneFuzz Kernels EquationOfState CellList Expression SceneErrors Hydrostatic DamBreak WaveTheory StreamFunction WaveAnalysis WaveFlume Instability Gauges
              PlatesDamBreak PlatesDamBreakFlumeScheme PlatesDamBreakKernelCorrection NearBreakingWaveOnPlates WallImpact LongSloshing SloshingPeriod
              StandingWave ModifiedBoundary Checkpoint PlateForces RiemannPressure KernelCorrection WallPairs CompensatedPositions)
  add_test(NAME ${suite} COMMAND sphflume_unit_tests --gtest_filter=${suite}.*)
endforeach()
set_tests_properties(SceneFuzz PROPERTIES TIMEOUT 60)  # a hang in the reader fails, not stalls, CI

add_test(NAME cli_exit_codes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:sphflume> ${PROJECT_SOURCE_DIR}/states/scenes)
add_test(NAME convergence_report COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_convergence_report.py
                                         $<TARGET_FILE:sphflume> ${PROJECT_SOURCE_DIR})
add_test(NAME calibrate_wavemaker COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_calibrate_wavemaker.py
                                          $<TARGET_FILE:sphflume> ${PROJECT_SOURCE_DIR})
set_tests_properties(calibrate_wavemaker PROPERTIES TIMEOUT 900)  # two or three CPU runs of about 40 s
add_test(NAME flume_report_study COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_flume_report_study.py
                                         $<TARGET_FILE:sphflume> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_checkpoint_resume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_resume.sh $<TARGET_FILE:sphflume> ${PROJECT_SOURCE_DIR}/states/scenes)

add_subdirectory(bench)

# GPU parity tests (they skip without a GPU) and the pvbatch tests of the ParaView plugin.
add_subdirectory(gpu)
if(TARGET SPHFlume)
  add_subdirectory(pvbatch)
  add_subdirectory(gui)
endif()
