#pragma once
// One spelling for functions that both the CPU and the CUDA backend compile,
// so every physics formula exists exactly once.
#if defined(__CUDACC__)
#define SPH_HD __host__ __device__ __forceinline__
#else
#define SPH_HD inline
#endif
