# The plugin in the real ParaView window (paraview --script under a virtual X server):
# Apply, Play, First Frame, and a look at the screenshot.
find_program(SPHFLUME_PARAVIEW paraview)
find_program(SPHFLUME_XVFB_RUN xvfb-run)
if(NOT SPHFLUME_PARAVIEW OR NOT SPHFLUME_XVFB_RUN)
  message(STATUS "sph-flume: paraview or xvfb-run not found, no GUI test")
  return()
endif()
add_test(NAME gui_animation
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.sh ${SPHFLUME_PARAVIEW} $<TARGET_FILE:SPHFlume>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/out_animation)
set_tests_properties(gui_animation PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1" TIMEOUT 300 LABELS gui)
