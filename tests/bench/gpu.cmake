# GPU benchmark (issue 3), included from tests/bench/CMakeLists.txt when present.
if(TARGET sphflume_cuda)
  add_executable(bench_gpu ${CMAKE_CURRENT_LIST_DIR}/bench_gpu.cpp)
  target_link_libraries(bench_gpu PRIVATE sphflume_core)
  target_link_options(bench_gpu PRIVATE -static-libstdc++ -static-libgcc)
endif()
