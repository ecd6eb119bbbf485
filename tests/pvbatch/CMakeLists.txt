# pvbatch-driven tests of the SPHFlume plugin (tests/CMakeLists.txt adds this folder when
# the plugin target exists). Each script loads the plugin from the build tree.
find_program(SPHFLUME_PVBATCH pvbatch)
find_program(SPHFLUME_XVFB_RUN xvfb-run)
if(NOT SPHFLUME_PVBATCH)
  message(STATUS "sph-flume: pvbatch not found, no pvbatch tests")
  return()
endif()

# Other codes' particles for the filter tests, shipped with the sources so no test skips.
set(sphflume_pvbatch_data "${PROJECT_SOURCE_DIR}/tests/data")

function(sphflume_pvbatch_test name)
  cmake_parse_arguments(arg "RENDER" "TIMEOUT" "" ${ARGN})
  set(command "${SPHFLUME_PVBATCH}")
  if(arg_RENDER)
    if(NOT SPHFLUME_XVFB_RUN)
      message(STATUS "sph-flume: xvfb-run not found, skipping ${name}")
      return()
    endif()
    set(command bash "${PROJECT_SOURCE_DIR}/states/xvfb.sh" "${SPHFLUME_PVBATCH}")
  endif()
  add_test(NAME pvbatch_${name}
    COMMAND ${command} "${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py"
      --plugin "$<TARGET_FILE:SPHFlume>"
      --source-dir "${PROJECT_SOURCE_DIR}"
      --cli "$<TARGET_FILE:sphflume>"
      --data "${sphflume_pvbatch_data}"
      --out "${CMAKE_CURRENT_BINARY_DIR}/out_${name}"
      --pvbatch "${SPHFLUME_PVBATCH}")
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 120)
  endif()
  set_tests_properties(pvbatch_${name} PROPERTIES
    # One thread: the tests run beside other work on small machines, where spinning OpenMP
    # threads slow each other down many times over.
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR};OMP_NUM_THREADS=1"
    TIMEOUT ${arg_TIMEOUT}
    SKIP_RETURN_CODE 77
    LABELS pvbatch)
endfunction()

sphflume_pvbatch_test(plugin_loads)
sphflume_pvbatch_test(time_steps)
sphflume_pvbatch_test(arrays)
sphflume_pvbatch_test(still_tank)
sphflume_pvbatch_test(cli_agreement)
sphflume_pvbatch_test(earlier_time)
sphflume_pvbatch_test(errors)
sphflume_pvbatch_test(dualsphysics)
sphflume_pvbatch_test(screenshot RENDER)
sphflume_pvbatch_test(run_scene)
sphflume_pvbatch_test(abort)
sphflume_pvbatch_test(moving)
sphflume_pvbatch_test(absorbing_piston)
sphflume_pvbatch_test(checkpoint)
sphflume_pvbatch_test(breakwater)
sphflume_pvbatch_test(state_gui RENDER)
sphflume_pvbatch_test(parallel_renders RENDER)
sphflume_pvbatch_test(sloshing TIMEOUT 300)

# C++ unit tests of the filters on small hand-made particle sets.
find_package(GTest QUIET)
if(GTest_FOUND AND TARGET SPHFlume::Filters)
  include(GoogleTest)
  add_executable(sphflume_filter_tests unit/test_filters.cxx)
  target_link_libraries(sphflume_filter_tests PRIVATE SPHFlume::Filters sphflume_core
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel GTest::gtest_main)
  gtest_discover_tests(sphflume_filter_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS filters)
endif()
