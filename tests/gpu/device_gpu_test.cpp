// The device engine in CUDA against the CPU engine (label `gpu`): the same comparisons as
// tests/physics/device_engine_test.cpp's on the host's threads, with the GPU's kernels, device
// memory and thrust's sort. Where no CUDA device is present every test reports "skipped: no CUDA
// device". The GPU contracts a * b + c into one rounding (FMA), the CPU build does not: the
// bounds are those of the host engine's tests, a decade above its round-off.
#include <gtest/gtest.h>

#include "../physics/device_compare.hpp"
#include "seiche/device/device_wcsph.hpp"

namespace seiche::test {
namespace {

class Gpu : public ::testing::Test {
 protected:
  void SetUp() override {
    const device::CudaInfo c = device::cuda_info();
    if (c.devices == 0) GTEST_SKIP() << "skipped: no CUDA device (" << (c.built ? c.error : "this build has no CUDA") << ")";
    std::printf("%s\n", device::cuda_summary().c_str());
  }
};

CaseSpec dam_break_2d(const char* dp = "dp = 0.015 ") { return edited_case(source("cases/dam_break_2d.toml"), {{"dp = 0.005 ", dp}}); }
CaseSpec dam_break_3d(const char* dp = "\ndp = 0.04") {
  return edited_case(source("cases/bench_dam_break_3d.toml"), {{"\ndp = 0.0085", dp}});
}

void expect_close(const DeviceDiff& d, bool one_step) {
  EXPECT_EQ(d.cpu_particles, d.device_particles);
  EXPECT_NEAR(d.time_device, d.time_cpu, (one_step ? 1e-6 : 1e-4) * d.time_cpu) << d;
  EXPECT_LT(d.pos, one_step ? 1e-5 : 1e-4) << d;
  EXPECT_LT(d.vel, one_step ? 1e-5 : 1e-3) << d;
  EXPECT_LT(d.rho, one_step ? 1e-5 : 2e-5) << d;
  EXPECT_LT(d.p, one_step ? 1e-5 : 1e-3) << d;
}

TEST_F(Gpu, OneStepOfTheDamBreak2d) { expect_close(compare_device<2>(dam_break_2d(), DeviceKind::Gpu, 1), true); }
TEST_F(Gpu, HundredStepsOfTheDamBreak2d) { expect_close(compare_device<2>(dam_break_2d(), DeviceKind::Gpu, 100), false); }
TEST_F(Gpu, OneStepOfTheDamBreak3d) { expect_close(compare_device<3>(dam_break_3d(), DeviceKind::Gpu, 1, 4), true); }
TEST_F(Gpu, HundredStepsOfTheDamBreak3d) { expect_close(compare_device<3>(dam_break_3d(), DeviceKind::Gpu, 100, 4), false); }
// Enough particles (about 60,000) for hundreds of thread blocks and a sort of many cells.
TEST_F(Gpu, HundredStepsOfTheFinerDamBreak3d) {
  expect_close(compare_device<3>(dam_break_3d("\ndp = 0.016"), DeviceKind::Gpu, 100, 8), false);
}
TEST_F(Gpu, NoSlipLaminar2d) {
  const CaseSpec c = edited_case(source("cases/dam_break_2d.toml"),
                                 {{"dp = 0.005 ", "dp = 0.015 "},
                                  {"viscosity = \"artificial\"", "viscosity = \"laminar\"\nkinematic_viscosity = 1e-3"},
                                  {"slip = \"free_slip\"", "slip = \"no_slip\""}});
  expect_close(compare_device<2>(c, DeviceKind::Gpu, 100), false);
}

TEST_F(Gpu, RiemannSphNoSlip2d) {
  const CaseSpec c = edited_case(source("cases/dam_break_2d.toml"),
                                 {{"dp = 0.005 ", "dp = 0.015 "},
                                  {"kernel = \"wendland_c2\"", "kernel = \"wendland_c2\"\nscheme = \"riemann\""},
                                  {"density_diffusion = \"fourtakas\"", "density_diffusion = \"none\""},
                                  {"slip = \"free_slip\"", "slip = \"no_slip\""}});
  expect_close(compare_device<2>(c, DeviceKind::Gpu, 100), false);
}
TEST_F(Gpu, RepulsiveWalls2d) {
  const CaseSpec c = edited_case(source("cases/dam_break_2d.toml"), {{"dp = 0.005 ", "dp = 0.015 "}, {"model = \"adami\"", "model = \"repulsive\""}});
  expect_close(compare_device<2>(c, DeviceKind::Gpu, 100), false);
}
TEST_F(Gpu, DynamicWallsLeapfrog2d) {
  const CaseSpec c = edited_case(source("cases/dam_break_2d.toml"), {{"dp = 0.005 ", "dp = 0.015 "},
                                                                     {"model = \"adami\"", "model = \"dynamic\""},
                                                                     {"integrator = \"symplectic\"", "integrator = \"leapfrog\""}});
  expect_close(compare_device<2>(c, DeviceKind::Gpu, 100), false);
}

}  // namespace
}  // namespace seiche::test
