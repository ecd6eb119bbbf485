find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(sphflume_core STATIC
  src/cpu_backend.cpp
  src/expression.cpp
  src/gauges.cpp
  src/generate.cpp
  src/scene_reader.cpp
  src/shapes.cpp
  src/wave_theory.cpp
  src/wave_analysis.cpp
  src/sample_table.cpp
  src/frame_writer.cpp
  src/simulation.cpp
  src/martin_moyce.cpp)
target_include_directories(sphflume_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sphflume_core PUBLIC OpenMP::OpenMP_CXX PRIVATE nlohmann_json::nlohmann_json Eigen3::Eigen)
set_target_properties(sphflume_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(sphflume_core PRIVATE -Wall -Wextra -fno-math-errno)
if(SPHFLUME_NATIVE)
  target_compile_options(sphflume_core PRIVATE -march=native)
endif()

if(SPHFLUME_CUDA)
  add_subdirectory(cuda)
else()
  target_sources(sphflume_core PRIVATE src/no_cuda.cpp)
endif()

add_executable(sphflume cli/main.cpp cli/outcome.cpp)
target_link_libraries(sphflume PRIVATE sphflume_core nlohmann_json::nlohmann_json)
