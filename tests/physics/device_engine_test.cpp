// The device engine's passes (device/device_engine.hpp) run on the host's threads against the CPU
// engine: the same case, the same steps, the particles' states matched by identity. The sums
// run in another order (cells one support wide, every pair from each side), so the states agree
// to single-precision round-off after one step, and to its growth over a hundred steps of a
// collapsing water column; the bounds are a decade above what the runs give (in the messages).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "device_compare.hpp"
#include "seiche/core/error.hpp"

namespace seiche::test {
namespace {

// The 2-D dam break of Lobovsky et al. at H/dp = 20: Adami free-slip walls, Wendland C2,
// Fourtakas diffusion, artificial viscosity, the symplectic integrator.
CaseSpec dam_break_2d(const std::vector<std::pair<std::string, std::string>>& more = {}) {
  std::vector<std::pair<std::string, std::string>> e = {{"dp = 0.005 ", "dp = 0.015 "}};
  e.insert(e.end(), more.begin(), more.end());
  return edited_case(source("cases/dam_break_2d.toml"), e);
}

// DualSPHysics' 3-D dam break with its post, coarse: dynamic walls, cubic spline, Verlet with an
// Euler step every 40 steps.
CaseSpec dam_break_3d() { return edited_case(source("cases/bench_dam_break_3d.toml"), {{"\ndp = 0.0085", "\ndp = 0.04"}}); }

// A case on the device and on the CPU engine over 100 steps of a dam break.
template <int D = 2>
void expect_hundred_steps_match(const CaseSpec& c) {
  const DeviceDiff d = compare_device<D>(c, DeviceKind::HostEngine, 100);
  EXPECT_EQ(d.cpu_particles, d.device_particles);
  EXPECT_NEAR(d.time_device, d.time_cpu, 1e-4 * d.time_cpu) << d;
  EXPECT_GT(d.umax, 0.1) << d;
  EXPECT_LT(d.pos, 1e-4) << d;
  EXPECT_LT(d.vel, 1e-3) << d;
  EXPECT_LT(d.rho, 2e-5) << d;
  EXPECT_LT(d.p, 1e-3) << d;
}

TEST(DeviceEngine, OneStepOfTheDamBreakMatchesTheCpuEngine2d) {
  const DeviceDiff d = compare_device<2>(dam_break_2d(), DeviceKind::HostEngine, 1);
  EXPECT_EQ(d.cpu_particles, d.device_particles);
  EXPECT_NEAR(d.time_device, d.time_cpu, 1e-6 * d.time_cpu) << d;
  EXPECT_LT(d.pos, 1e-5) << d;
  EXPECT_LT(d.vel, 1e-5) << d;
  EXPECT_LT(d.rho, 1e-5) << d;
  EXPECT_LT(d.p, 1e-5) << d;
}

TEST(DeviceEngine, HundredStepsOfTheDamBreakMatchTheCpuEngine2d) { expect_hundred_steps_match(dam_break_2d()); }

TEST(DeviceEngine, NoSlipAdamiWallsWithLaminarViscosityMatchTheCpuEngine2d) {
  expect_hundred_steps_match(dam_break_2d({{"viscosity = \"artificial\"", "viscosity = \"laminar\"\nkinematic_viscosity = 1e-3"},
                                           {"slip = \"free_slip\"", "slip = \"no_slip\""}}));
}

TEST(DeviceEngine, RiemannSphMatchesTheCpuEngine2d) {
  expect_hundred_steps_match(dam_break_2d({{"kernel = \"wendland_c2\"", "kernel = \"wendland_c2\"\nscheme = \"riemann\""},
                                           {"density_diffusion = \"fourtakas\"", "density_diffusion = \"none\""}}));
}

TEST(DeviceEngine, RiemannSphWithNoSlipWallsMatchesTheCpuEngine2d) {
  expect_hundred_steps_match(dam_break_2d({{"kernel = \"wendland_c2\"", "kernel = \"wendland_c2\"\nscheme = \"riemann\""},
                                           {"density_diffusion = \"fourtakas\"", "density_diffusion = \"none\""},
                                           {"slip = \"free_slip\"", "slip = \"no_slip\""}}));
}

TEST(DeviceEngine, RepulsiveWallsMatchTheCpuEngine2d) {
  expect_hundred_steps_match(dam_break_2d({{"model = \"adami\"", "model = \"repulsive\""}}));
}

TEST(DeviceEngine, DynamicWallsAndTheLeapfrogMatchTheCpuEngine2d) {
  expect_hundred_steps_match(dam_break_2d({{"model = \"adami\"", "model = \"dynamic\""},
                                           {"integrator = \"symplectic\"", "integrator = \"leapfrog\""}}));
}

TEST(DeviceEngine, HundredStepsOfTheDamBreakMatchTheCpuEngine3d) {  // three of them Euler steps
  expect_hundred_steps_match<3>(dam_break_3d());
}

}  // namespace
}  // namespace seiche::test

namespace seiche::test {
namespace {

// The probes' series of a run written to `dir`: rows of numbers (the header row left out).
std::vector<std::vector<double>> read_series(const std::string& file) {
  std::ifstream in(file);
  std::vector<std::vector<double>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<double> r;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) r.push_back(std::stod(c));
    rows.push_back(r);
  }
  return rows;
}

// A whole run with its outputs: the device's state is copied back for every probe row (10 kHz,
// about every step), frame and checkpoint, and the level gauges' series match the CPU engine's.
TEST(DeviceEngine, ARunWritesTheProbesOfTheCpuEngine) {
  namespace fs = std::filesystem;
  const fs::path base = fs::temp_directory_path() / ("seiche_device_run_" + std::to_string(::getpid()));
  const CaseSpec c = dam_break_2d({{"end_time = 1.4", "end_time = 0.3"}});
  std::vector<std::vector<std::vector<double>>> level(2);
  std::vector<RunSummary> sum(2);
  for (int k = 0; k < 2; ++k) {
    RunOptions o;
    o.log = nullptr;
    o.threads = 1;
    o.output_dir = (base / (k ? "device" : "cpu")).string();
    o.device = k ? DeviceKind::HostEngine : DeviceKind::Cpu;
    Simulation<2> sim(c, o);
    sum[k] = sim.run();
    level[k] = read_series(o.output_dir + "/probes/level.csv");
    EXPECT_TRUE(fs::exists(o.output_dir + "/checkpoint.bin"));
    EXPECT_TRUE(fs::exists(o.output_dir + "/frames/dam_break_2d_000015.vtu")) << "the frame at 0.3 s";
  }
  // Before the front reaches the far wall (0.44 s) the runs take the same steps; the four gauges
  // see the same column.
  EXPECT_EQ(sum[0].steps, sum[1].steps);
  EXPECT_EQ(sum[0].particles, sum[1].particles);
  ASSERT_EQ(level[0].size(), level[1].size());
  ASSERT_GT(level[0].size(), 2000u);
  double dlevel = 0;
  for (std::size_t r = 0; r < level[0].size(); ++r)
    for (std::size_t j = 1; j < level[0][r].size(); ++j) dlevel = std::max(dlevel, std::fabs(level[0][r][j] - level[1][r][j]));
  std::printf("device engine run to 0.3 s: %zu probe rows, max level difference %.3g m\n", level[0].size(), dlevel);
  EXPECT_LT(dlevel, 1e-3);
  fs::remove_all(base);
}

// A device run paused at --end-time and restarted from its checkpoint ends in the state of the
// run that never stopped, bit for bit (the device sorts by cell and identity whatever order the
// host hands it).
TEST(DeviceEngine, ARestartedRunEndsAsTheUninterruptedOne) {
  namespace fs = std::filesystem;
  const fs::path base = fs::temp_directory_path() / ("seiche_device_restart_" + std::to_string(::getpid()));
  const CaseSpec c = dam_break_2d({{"end_time = 1.4", "end_time = 0.06"}, {"checkpoint_interval = 0.1", "checkpoint_interval = 0.01"}});
  auto options = [&](const std::string& dir) {
    RunOptions o;
    o.log = nullptr;
    o.threads = 1;
    o.output_dir = (base / dir).string();
    o.device = DeviceKind::HostEngine;
    return o;
  };
  Simulation<2> straight(c, options("straight"));
  straight.run();
  RunOptions first = options("paused");
  first.end_time = 0.03;
  Simulation<2>(c, first).run();
  RunOptions second = options("paused");
  second.restart = true;
  Simulation<2> resumed(c, second);
  resumed.run();
  const ParticleSet<2>& a = straight.particles();
  const ParticleSet<2>& b = resumed.particles();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(straight.state().integrator.step, resumed.state().integrator.step);
  std::unordered_map<std::uint32_t, std::size_t> at;
  for (std::size_t j = 0; j < b.size(); ++j) at[b.id[j]] = j;
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t j = at.at(a.id[i]);
    for (int d = 0; d < 2; ++d) differ += a.pos[i][d] != b.pos[j][d] || a.vel[i][d] != b.vel[j][d];
    differ += a.rho[i] != b.rho[j];
  }
  EXPECT_EQ(differ, 0u) << "values that differ after the restart";
  fs::remove_all(base);
}

TEST(DeviceEngine, CasesItDoesNotRunAreRefusedWithTheirKey) {
  auto refusal = [](const CaseSpec& c) {
    try {
      Simulation<2> sim(c, [] {
        RunOptions o = quiet_options(1);
        o.device = DeviceKind::HostEngine;
        return o;
      }());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CaseSpec isph = dam_break_2d();
  isph.scheme = SchemeKind::Isph;
  const device::Refusal ri = device::device_refusal(isph, false, false, false);
  EXPECT_EQ(ri.key, "sph.scheme");
  EXPECT_NE(ri.reason.find("runs on the CPU only"), std::string::npos) << ri.reason;
  EXPECT_EQ(device::device_refusal(dam_break_2d(), false, true, false).key, "geometry");  // a floating body
  EXPECT_EQ(device::device_refusal(dam_break_2d(), false, false, true).key, "open_boundary");
  const std::string pm = refusal(dam_break_2d({{"kernel = \"wendland_c2\"", "kernel = \"wendland_c2\"\nscheme = \"riemann\"\nriemann_solver = \"parshikov_medin\""},
                                                {"density_diffusion = \"fourtakas\"", "density_diffusion = \"none\""}}));
  EXPECT_NE(pm.find("sph.riemann_solver"), std::string::npos) << pm;
  const std::string sh = refusal(dam_break_2d({{"[output]", "[shifting]\nmodel = \"lind\"\n\n[output]"}}));
  EXPECT_NE(sh.find("shifting.model"), std::string::npos) << sh;
  EXPECT_EQ(refusal(dam_break_2d()), "accepted");
}

TEST(DeviceEngine, AGpuRunWithoutADeviceSaysWhy) {
  if (device::cuda_info().devices > 0) GTEST_SKIP() << "a CUDA device is present: tests/gpu runs it";
  RunOptions o = quiet_options(1);
  o.device = DeviceKind::Gpu;
  try {
    Simulation<2> sim(dam_break_2d(), o);
    ADD_FAILURE() << "a GPU run started without a device";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--device gpu"), std::string::npos) << m;
    EXPECT_NE(m.find("CUDA"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace seiche::test
