// The device engine's CUDA instantiation (device/device_engine.hpp in device/cuda_space.cuh's
// space) and what `seiche --version` reports of CUDA.

#include <cuda_runtime.h>

#include <memory>
#include <stdexcept>
#include <string>

#include <cstdio>

#include "seiche/device/cuda_probe.hpp"
#include "seiche/device/cuda_space.cuh"
#include "seiche/device/device_engine.hpp"

namespace seiche::device {

CudaProbe cuda_probe() {
  CudaProbe p;
  cudaRuntimeGetVersion(&p.runtime);
  const cudaError_t e = cudaGetDeviceCount(&p.devices);
  if (e != cudaSuccess) {
    p.devices = 0;
    std::snprintf(p.error, sizeof p.error, "%s", cudaGetErrorString(e));
    return p;
  }
  if (p.devices == 0) {
    std::snprintf(p.error, sizeof p.error, "no CUDA device is present");
    return p;
  }
  cudaDeviceProp prop{};
  if (cudaGetDeviceProperties(&prop, 0) == cudaSuccess) {
    std::snprintf(p.name, sizeof p.name, "%s", prop.name);
    p.major = prop.major;
    p.minor = prop.minor;
  }
  return p;
}

template <int D>
std::unique_ptr<EngineBase<D>> make_cuda_engine_checked(const EngineSettings<D>& s) {
  const CudaProbe p = cuda_probe();
  if (p.devices == 0) throw std::runtime_error(std::string("no usable CUDA device: ") + p.error);
  return std::make_unique<Engine<D, CudaSpace>>(s);
}

template std::unique_ptr<EngineBase<2>> make_cuda_engine_checked<2>(const EngineSettings<2>&);
template std::unique_ptr<EngineBase<3>> make_cuda_engine_checked<3>(const EngineSettings<3>&);

}  // namespace seiche::device
