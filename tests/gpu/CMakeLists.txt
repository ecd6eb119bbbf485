# CUDA backend tests (issue 3). Built in every configuration; each GPU test skips itself
# when no usable GPU is present, so CI (no GPU) passes.
add_executable(sphflume_gpu_tests test_gpu_backend.cpp test_gpu_checkpoint.cpp test_device_grid.cpp test_device_sampling.cpp)
target_link_libraries(sphflume_gpu_tests PRIVATE sphflume_core GTest::gtest_main)
# device_grid.hpp and device_sampling.hpp are plain C++: their tests run without CUDA too.
target_include_directories(sphflume_gpu_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/cuda)
target_compile_definitions(sphflume_gpu_tests PRIVATE SPHFLUME_SCENES="${PROJECT_SOURCE_DIR}/states/scenes")
if(SPHFLUME_CUDA)
  # Self-contained binary for the GPU machine: static C++ runtime (and static CUDA runtime).
  target_link_options(sphflume_gpu_tests PRIVATE -static-libstdc++ -static-libgcc)
endif()
gtest_discover_tests(sphflume_gpu_tests DISCOVERY_TIMEOUT 60)

# A small scene for compute-sanitizer (memcheck, racecheck) on the GPU machine:
#   compute-sanitizer --tool memcheck sphflume_gpu_sanitize
add_executable(sphflume_gpu_sanitize sanitize_main.cpp)
target_link_libraries(sphflume_gpu_sanitize PRIVATE sphflume_core)
target_compile_definitions(sphflume_gpu_sanitize PRIVATE SPHFLUME_SCENES="${PROJECT_SOURCE_DIR}/states/scenes")
if(SPHFLUME_CUDA)
  target_link_options(sphflume_gpu_sanitize PRIVATE -static-libstdc++ -static-libgcc)
endif()
