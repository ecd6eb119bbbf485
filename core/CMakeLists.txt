find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(sphflume_core STATIC
  src/absorbing_piston.cpp
  src/cpu_backend.cpp
  src/expression.cpp
  src/fluid_audit.cpp
  src/gauges.cpp
  src/generate.cpp
  src/scene_reader.cpp
  src/shapes.cpp
  src/wave_theory.cpp
  src/stream_function.cpp
  src/wave_analysis.cpp
  src/sample_table.cpp
  src/frame_writer.cpp
  src/simulation.cpp
  src/simulation_state.cpp
  src/checkpoint.cpp
  src/resume.cpp
  src/martin_moyce.cpp
  src/plate_forces.cpp)
target_include_directories(sphflume_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The code version a checkpoint records: the git revision at build time, not at configure time.
set(sphflume_version_header ${CMAKE_CURRENT_BINARY_DIR}/generated/sphflume/code_version.hpp)
add_custom_target(sphflume_code_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${sphflume_version_header} -DVERSION=${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/code_version.cmake
  BYPRODUCTS ${sphflume_version_header})
add_dependencies(sphflume_core sphflume_code_version)
target_include_directories(sphflume_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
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

add_executable(sphflume cli/main.cpp cli/outcome.cpp cli/checkpointer.cpp)
target_link_libraries(sphflume PRIVATE sphflume_core nlohmann_json::nlohmann_json)
