#pragma once
// The host's memory space for the device engine (device/device_engine.hpp): buffers are host
// arrays and the engine's loops run on OpenMP threads. The engine's passes run here exactly as
// they run in CUDA (device/cuda_space.cuh), so the tests of this machine, which has no GPU, check
// every pass the GPU runs against the CPU engine; only the launches, the device memory and the
// sort are CUDA's own.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

#include "seiche/core/config.hpp"

namespace seiche::device {

struct HostSpace {
  static constexpr const char* name = "host";

  template <class T>
  class Buffer {
   public:
    void resize(std::size_t n) { v_.resize(n); }
    std::size_t size() const { return v_.size(); }
    T* data() { return v_.data(); }
    const T* data() const { return v_.data(); }
    void upload(const T* src, std::size_t n) {
      v_.resize(n);
      std::copy(src, src + n, v_.begin());
    }
    void download(T* dst, std::size_t n) const { std::copy(v_.begin(), v_.begin() + static_cast<std::ptrdiff_t>(n), dst); }
    void swap(Buffer& o) noexcept { v_.swap(o.v_); }
    void fill(const T& x, std::size_t n) {
      v_.resize(std::max(v_.size(), n));
      std::fill(v_.begin(), v_.begin() + static_cast<std::ptrdiff_t>(n), x);
    }

   private:
    std::vector<T> v_;
  };

  template <class F>
  static void for_each(std::size_t n, const F& f) {
#pragma omp parallel for schedule(static) if (n >= parallel_min_pair_particles)
    for (std::size_t i = 0; i < n; ++i) f(i);
  }

  // The largest of v[0, n) and 0.
  static real reduce_max(const real* v, std::size_t n) {
    real m = 0;
#pragma omp parallel for schedule(static) reduction(max : m) if (n >= parallel_min_particles)
    for (std::size_t i = 0; i < n; ++i) m = std::max(m, v[i]);
    return m;
  }

  // idx[0, n) reordered so that keys[idx[i]] ascend (the keys are distinct); keys sorted with it.
  static void sort_by_key(std::uint64_t* keys, std::uint32_t* idx, std::size_t n) {
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), std::uint32_t(0));
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
    std::vector<std::uint64_t> k(n);
    std::vector<std::uint32_t> v(n);
    for (std::size_t i = 0; i < n; ++i) {
      k[i] = keys[order[i]];
      v[i] = idx[order[i]];
    }
    std::copy(k.begin(), k.end(), keys);
    std::copy(v.begin(), v.end(), idx);
  }

  static void synchronize() {}
};

}  // namespace seiche::device
