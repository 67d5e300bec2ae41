#pragma once
// What the CUDA translation unit (device/device_wcsph_cuda.cu) offers the host code, in plain
// C++ (no CUDA header): the runtime's and device's description, and the CUDA engine's factory.

#include <memory>

#include "seiche/device/device_engine.hpp"

namespace seiche::device {

struct CudaProbe {
  int runtime = 0, devices = 0, major = 0, minor = 0;
  char name[256] = {};
  char error[256] = {};
};
CudaProbe cuda_probe();

// Throws std::runtime_error when no device is usable.
template <int D>
std::unique_ptr<EngineBase<D>> make_cuda_engine_checked(const EngineSettings<D>& s);

}  // namespace seiche::device
