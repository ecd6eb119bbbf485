add_executable(bench_cpu bench_cpu.cpp)
target_link_libraries(bench_cpu PRIVATE sphflume_core)
include(${CMAKE_CURRENT_SOURCE_DIR}/gpu.cmake OPTIONAL)
