# CUDA backend (issue 3): built whenever nvcc is found; replaces src/no_cuda.cpp.
# sm_90 machine code plus compute_90 PTX (so newer GPUs can JIT it), static CUDA runtime.
set(CMAKE_CUDA_ARCHITECTURES 90)
set(CMAKE_CUDA_RUNTIME_LIBRARY Static)
set(CMAKE_CUDA_STANDARD 17)
set(CMAKE_CUDA_STANDARD_REQUIRED ON)

add_library(sphflume_cuda STATIC cuda_backend.cu)
target_include_directories(sphflume_cuda PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/../include)
set_target_properties(sphflume_cuda PROPERTIES
  CUDA_ARCHITECTURES 90
  CUDA_RUNTIME_LIBRARY Static
  POSITION_INDEPENDENT_CODE ON)
# The same formulas as the CPU (physics.hpp); by default division and square root use the
# GPU's 2-ulp instructions instead of the correctly rounded (IEEE) sequences, which are ~10x
# longer and dominated the pair loop (five divisions and one sqrt per pair): a rounding-level
# difference that the parity tests cover (tests/gpu). Denormals (|x| < 1.2e-38, far below any
# quantity of a run) flush to zero, which removes the range fix-ups of those instructions.
# No other fast-math (no FMA changes, no approximate exp/pow: there are none).
# SPHFLUME_CUDA_IEEE=ON restores IEEE division, square root and denormals.
# SPHFLUME_CUDA_VERBOSE=ON prints ptxas' register / spill report for each kernel.
option(SPHFLUME_CUDA_IEEE "CUDA backend: correctly rounded division and square root" OFF)
option(SPHFLUME_CUDA_VERBOSE "Print ptxas resource usage of the CUDA kernels" OFF)
target_compile_options(sphflume_cuda PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr -Xcompiler=-Wall>)
if(NOT SPHFLUME_CUDA_IEEE)
  target_compile_options(sphflume_cuda PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:-prec-div=false -prec-sqrt=false -ftz=true>)
endif()
if(SPHFLUME_CUDA_VERBOSE)
  target_compile_options(sphflume_cuda PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:-Xptxas=-v>)
endif()

find_package(CUDAToolkit REQUIRED)
target_link_libraries(sphflume_cuda PUBLIC CUDA::cudart_static)
target_link_libraries(sphflume_core PUBLIC sphflume_cuda)
