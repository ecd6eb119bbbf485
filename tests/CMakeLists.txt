find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(sphflume_unit_tests
  unit/test_kernels.cpp
  unit/test_eos.cpp
  unit/test_neighbours.cpp
  unit/test_expression.cpp
  unit/test_scene_errors.cpp
  unit/test_hydrostatic.cpp
  unit/test_dam_break.cpp)
target_link_libraries(sphflume_unit_tests PRIVATE sphflume_core GTest::gtest_main)
target_compile_definitions(sphflume_unit_tests PRIVATE SPHFLUME_SCENES="${PROJECT_SOURCE_DIR}/states/scenes")
gtest_discover_tests(sphflume_unit_tests DISCOVERY_TIMEOUT 60)

add_test(NAME cli_exit_codes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:sphflume> ${PROJECT_SOURCE_DIR}/states/scenes)

add_subdirectory(bench)
