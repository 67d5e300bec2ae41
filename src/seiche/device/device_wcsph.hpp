#pragma once
// WCSPH and Riemann SPH on a device (`seiche run --device gpu`): the case's particles resident in the device
// engine's buffers (device/device_engine.hpp) for the whole run, advanced step by step by the
// same integrator arithmetic and time step as the CPU engine, copied back only when the run
// writes a frame, probes or a checkpoint. Backend::Cuda runs the engine's passes as CUDA kernels
// (device/cuda_space.cuh, compiled when nvcc is present); Backend::Host runs the same passes on
// the host's threads, which is how the tests of a machine without a GPU check them.

#include <cstdint>
#include <memory>
#include <string>

#include "seiche/device/device_engine.hpp"
#include "seiche/integrators/integrator.hpp"
#include "seiche/particles/particle_set.hpp"

namespace seiche {
struct CaseSpec;

// Where a WCSPH run's steps run (RunOptions::device): the CPU engine; the device engine on a
// CUDA GPU (`--device gpu`); or the device engine's passes on the host's threads (the tests' way
// of checking the GPU path on a machine without one).
enum class DeviceKind { Cpu, Gpu, HostEngine };

template <int D>
class Wcsph;
}  // namespace seiche

namespace seiche::device {

enum class Backend { Host, Cuda };

// Whether this build has CUDA and what it sees: `devices` the CUDA devices, `name` the first's
// name and compute capability, `error` why none is usable (no driver, no device).
struct CudaInfo {
  bool built = false;
  std::string runtime;  // the CUDA runtime's version, when built
  int devices = 0;
  std::string name, error;
};
CudaInfo cuda_info();
// One line for `seiche --version`.
std::string cuda_summary();

// What a case uses that the device engine does not run, as the case key that selects it and
// the reason; empty `key` when the case runs on the device. `moving_walls`, `bodies`, `open`:
// what the run built from the case.
struct Refusal {
  std::string key, reason;
};
Refusal device_refusal(const CaseSpec& spec, bool moving_walls, bool bodies, bool open);

template <int D>
std::unique_ptr<EngineBase<D>> make_host_engine(const EngineSettings<D>& s);
// Throws std::runtime_error when CUDA is not built in or no device is usable.
template <int D>
std::unique_ptr<EngineBase<D>> make_cuda_engine(const EngineSettings<D>& s);

template <int D>
class DeviceWcsph {
 public:
  // The scheme's settings (a case device_refusal accepted); the domain [lo, hi) outside which
  // particles are removed.
  DeviceWcsph(Backend b, const Wcsph<D>& scheme, const Vec<D, double>& lo, const Vec<D, double>& hi);
  ~DeviceWcsph();

  // The particle set to advance (prepare_integrator's fields allocated).
  void upload(const ParticleSet<D>& ps);
  // One step from time t, as integrator_steps::integrate_step (the step count and the cap on dt
  // in st); then the particles sorted by cell and those outside the domain removed.
  double step(IntegratorKind kind, IntegratorState& st, double t);
  // The device's particles into ps, which must be the set last uploaded (the fields the device
  // does not hold are carried along from it; removed particles dropped), in the device's order.
  void download(ParticleSet<D>& ps);

  std::size_t size() const { return engine_->size(); }
  std::uint64_t removed() const { return removed_; }  // since construction
  const char* space() const { return engine_->space(); }

 private:
  const Wcsph<D>& scheme_;
  std::unique_ptr<EngineBase<D>> engine_;
  std::uint64_t removed_ = 0;
  ParticleSet<D> host_;  // the download's arrays
};

}  // namespace seiche::device
