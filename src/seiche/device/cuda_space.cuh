#pragma once
// The CUDA memory space for the device engine (device/device_engine.hpp): buffers in device
// memory, each loop a kernel of one thread per particle calling the loop body's functor, the
// sort by key thrust's radix sort, the reduction thrust's. Compiled by nvcc only
// (device/device_wcsph_cuda.cu).

#include <cuda_runtime.h>
#include <thrust/device_ptr.h>
#include <thrust/execution_policy.h>
#include <thrust/functional.h>
#include <thrust/reduce.h>
#include <thrust/sort.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "seiche/core/config.hpp"

namespace seiche::device {

inline void cuda_check(cudaError_t e, const char* what) {
  if (e != cudaSuccess) throw std::runtime_error(std::string("CUDA: ") + what + ": " + cudaGetErrorString(e));
}

template <class F>
__global__ void for_each_kernel(std::size_t n, F f) {
  const std::size_t i = static_cast<std::size_t>(blockIdx.x) * blockDim.x + threadIdx.x;
  if (i < n) f(i);
}

struct CudaSpace {
  static constexpr const char* name = "cuda";
  static constexpr int block = 128;

  template <class T>
  class Buffer {
   public:
    Buffer() = default;
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;
    ~Buffer() { cudaFree(p_); }
    // Grows to at least n (the contents are kept).
    void resize(std::size_t n) {
      if (n <= cap_) {
        n_ = n;
        return;
      }
      T* q = nullptr;
      cuda_check(cudaMalloc(&q, n * sizeof(T)), "cudaMalloc");
      if (p_ && n_) cuda_check(cudaMemcpy(q, p_, n_ * sizeof(T), cudaMemcpyDeviceToDevice), "cudaMemcpy");
      cudaFree(p_);
      p_ = q;
      cap_ = n;
      n_ = n;
    }
    std::size_t size() const { return n_; }
    T* data() { return p_; }
    const T* data() const { return p_; }
    void upload(const T* src, std::size_t n) {
      resize(n);
      if (n) cuda_check(cudaMemcpy(p_, src, n * sizeof(T), cudaMemcpyHostToDevice), "cudaMemcpy to the device");
    }
    void download(T* dst, std::size_t n) const {
      if (n) cuda_check(cudaMemcpy(dst, p_, n * sizeof(T), cudaMemcpyDeviceToHost), "cudaMemcpy to the host");
    }
    void swap(Buffer& o) noexcept {
      std::swap(p_, o.p_);
      std::swap(n_, o.n_);
      std::swap(cap_, o.cap_);
    }
    void fill(const T& x, std::size_t n);

   private:
    T* p_ = nullptr;
    std::size_t n_ = 0, cap_ = 0;
  };

  template <class F>
  static void for_each(std::size_t n, const F& f) {
    if (n == 0) return;
    const unsigned blocks = static_cast<unsigned>((n + block - 1) / block);
    for_each_kernel<<<blocks, block>>>(n, f);
    cuda_check(cudaGetLastError(), "kernel launch");
  }

  static real reduce_max(const real* v, std::size_t n) {
    if (n == 0) return 0;
    const thrust::device_ptr<const real> p(v);
    return thrust::reduce(thrust::device, p, p + static_cast<std::ptrdiff_t>(n), real(0), thrust::maximum<real>());
  }

  static void sort_by_key(std::uint64_t* keys, std::uint32_t* idx, std::size_t n) {
    const thrust::device_ptr<std::uint64_t> k(keys);
    const thrust::device_ptr<std::uint32_t> v(idx);
    thrust::sort_by_key(thrust::device, k, k + static_cast<std::ptrdiff_t>(n), v);
  }

  static void synchronize() { cuda_check(cudaDeviceSynchronize(), "cudaDeviceSynchronize"); }
};

template <class T>
struct CudaFill {
  T* out;
  T value;
  __device__ void operator()(std::size_t i) const { out[i] = value; }
};

template <class T>
void CudaSpace::Buffer<T>::fill(const T& x, std::size_t n) {
  if (n > n_) resize(n);
  CudaSpace::for_each(n, CudaFill<T>{p_, x});
}

}  // namespace seiche::device
