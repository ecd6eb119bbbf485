// Stand-in entry points for builds without nvcc.
#include <stdexcept>

#include "sphflume/cuda_backend.hpp"

namespace sph {

bool cudaUsable(std::string& why) {
  why = "this build of sphflume has no CUDA backend (nvcc was not found when it was built, or it was configured with -DSPHFLUME_WITH_CUDA=OFF)";
  return false;
}

std::unique_ptr<Backend<2>> makeCudaBackend(const BackendConfig<2>&) {
  std::string why;
  cudaUsable(why);
  throw std::runtime_error(why + "; use --backend cpu, or rebuild on a machine with the CUDA toolkit");
}

}  // namespace sph
