#pragma once
// The device engine against the CPU engine: one case run for some steps on each, the particles
// matched by identity, the largest differences of their state. The host engine's tests
// (tests/physics/device_engine_test.cpp) and the GPU's (tests/gpu/device_gpu_test.cpp) use it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <cmath>
#include <unordered_map>

#include "physics_util.hpp"

namespace seiche::test {

struct DeviceDiff {
  std::size_t cpu_particles = 0, device_particles = 0;
  double time_cpu = 0, time_device = 0;
  double pos = 0;   // max |dx| / dp
  double vel = 0;   // max |du| / max |u| of the CPU run
  double rho = 0;   // max |d rho| / rho0
  double p = 0;     // max |dp| / max |p| of the CPU run
  double umax = 0;  // max |u| of the CPU run (m/s)
};

inline std::ostream& operator<<(std::ostream& o, const DeviceDiff& d) {
  return o << "particles " << d.cpu_particles << " / " << d.device_particles << ", t " << d.time_cpu << " / " << d.time_device
           << ", max |dx|/dp " << d.pos << ", max |du|/umax " << d.vel << " (umax " << d.umax << " m/s), max |drho|/rho0 " << d.rho
           << ", max |dp|/pmax " << d.p;
}

template <int D>
DeviceDiff compare_device(const CaseSpec& spec, DeviceKind device, int steps, int threads = 1) {
  Simulation<D> cpu(spec, quiet_options(threads));
  RunOptions dopt = quiet_options(threads);
  dopt.device = device;
  Simulation<D> dev(spec, dopt);
  EXPECT_EQ(cpu.device_space(), nullptr);
  EXPECT_STREQ(dev.device_space(), device == DeviceKind::Gpu ? "cuda" : "host");
  for (int i = 0; i < steps; ++i) {
    cpu.step();
    dev.step();
  }
  const ParticleSet<D>& a = cpu.particles();
  const ParticleSet<D>& b = dev.particles();
  DeviceDiff d;
  d.cpu_particles = a.size();
  d.device_particles = b.size();
  d.time_cpu = cpu.state().time;
  d.time_device = dev.state().time;
  std::unordered_map<std::uint32_t, std::size_t> at;
  for (std::size_t j = 0; j < b.size(); ++j) at[b.id[j]] = j;
  double pmax = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    d.umax = std::max(d.umax, double(norm(a.vel[i])));
    pmax = std::max(pmax, std::fabs(double(a.p[i])));
  }
  const double rho0 = spec.rho0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto it = at.find(a.id[i]);
    if (it == at.end()) {
      ADD_FAILURE() << "particle " << a.id[i] << " is not in the device's set";
      continue;
    }
    const std::size_t j = it->second;
    EXPECT_EQ(a.kind[i], b.kind[j]);
    d.pos = std::max(d.pos, double(norm(a.pos[i] - b.pos[j])) / spec.dp);
    d.vel = std::max(d.vel, double(norm(a.vel[i] - b.vel[j])) / std::max(d.umax, 1e-12));
    d.rho = std::max(d.rho, std::fabs(double(a.rho[i]) - double(b.rho[j])) / rho0);
    d.p = std::max(d.p, std::fabs(double(a.p[i]) - double(b.p[j])) / std::max(pmax, 1e-12));
  }
  std::printf("device engine (%s) after %d steps: %s\n", dev.device_space(), steps, (std::ostringstream() << d).str().c_str());
  return d;
}

}  // namespace seiche::test
