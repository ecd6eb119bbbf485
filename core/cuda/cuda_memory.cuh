#pragma once
// Owning handles of CUDA memory: device buffers (cudaMalloc) and pinned host buffers
// (cudaMallocHost), freed with their handle. Move-only: std::swap of two handles swaps what
// they own, as the backend's double buffers need. A handle reads as the raw pointer, for
// kernel arguments and copies.
#include <cuda_runtime.h>

#include <algorithm>
#include <cstddef>
#include <utility>

namespace sph::cuda {

struct DeviceMemory {
  static cudaError_t allocate(void** p, size_t bytes) { return cudaMalloc(p, bytes); }
  static void release(void* p) { cudaFree(p); }
};

struct PinnedMemory {
  static cudaError_t allocate(void** p, size_t bytes) { return cudaMallocHost(p, bytes); }
  static void release(void* p) { cudaFreeHost(p); }
};

template <class T, class Memory>
class CudaBuffer {
 public:
  CudaBuffer() = default;
  CudaBuffer(const CudaBuffer&) = delete;
  CudaBuffer& operator=(const CudaBuffer&) = delete;
  CudaBuffer(CudaBuffer&& o) noexcept : p_(std::exchange(o.p_, nullptr)), count_(std::exchange(o.count_, 0)) {}
  CudaBuffer& operator=(CudaBuffer&& o) noexcept {
    if (this != &o) {
      reset();
      p_ = std::exchange(o.p_, nullptr);
      count_ = std::exchange(o.count_, 0);
    }
    return *this;
  }
  ~CudaBuffer() { reset(); }  // never throws: it may run while an earlier CUDA error unwinds

  // Replaces what the handle owns by room for count values (at least one); on failure the
  // handle is empty and the error is returned for the caller to report.
  cudaError_t allocate(size_t count) {
    reset();
    void* p = nullptr;
    const cudaError_t e = Memory::allocate(&p, std::max<size_t>(count, 1) * sizeof(T));
    if (e == cudaSuccess) p_ = static_cast<T*>(p), count_ = std::max<size_t>(count, 1);
    return e;
  }
  void reset() {
    if (p_) Memory::release(p_);
    p_ = nullptr;
    count_ = 0;
  }

  T* get() const { return p_; }
  operator T*() const { return p_; }
  T* operator->() const { return p_; }
  size_t size() const { return count_; }
  size_t bytes() const { return count_ * sizeof(T); }

 private:
  T* p_ = nullptr;
  size_t count_ = 0;
};

template <class T>
using DeviceBuffer = CudaBuffer<T, DeviceMemory>;
template <class T>
using PinnedBuffer = CudaBuffer<T, PinnedMemory>;

}  // namespace sph::cuda
