// The fluid's load on wall blocks (probes.forces, Wcsph::block_loads): in still water 0.4 m deep,
// a gate hinged at the bed (a rotation block standing still) carries the hydrostatic force
// rho g h^2 / 2 and the moment rho g h^3 / 6 about its hinge, and the tank's floor the water's
// weight; probes/forces.csv carries them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <vector>
#include <string>

#include "../common/sanitizers.hpp"
#include "physics_util.hpp"
#include "seiche/io/case_reader.hpp"
#include "seiche/run/simulation.hpp"

using namespace seiche;
using namespace seiche::test;

namespace {

// cases/hydrostatic_2d.toml with the water 0.8 m long and 0.4 m deep, a gate standing on the bed at
// its end (hinged at its wet face's foot, a rotation block that does not turn) and the loads probed.
std::string gate_tank() {
  std::string t = read_text(source("cases/hydrostatic_2d.toml"));
  auto edit = [&](const std::string& from, const std::string& to) {
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) t.replace(at, from.size(), to);
  };
  edit("end_time = 2.0", "end_time = 1.5");
  edit("max = [1.0, 0.5]", "max = [0.8, 0.4]");
  edit("\n[output]\nframe_interval = 0.1\n",
       "\n[[geometry]]\nshape = \"box\"\nkind = \"wall\"\nmin = [0.8, 0.0]\nmax = [0.88, 0.6]\n"
       "motion = { type = \"rotation\", center = [0.8, 0.0], angle = 0.0, frequency = 1.0 }\n"
       "\n[output]\nframe_interval = 0.5\n\n[probes]\ninterval = 0.05\nforces = true\n");
  return t;
}

}  // namespace

TEST(BlockLoads, HingedGateCarriesTheHydrostaticForceAndMoment) {
  // 1.5 s of a small tank, 8 s in the release build; under the sanitizers the loads' sums run in
  // Restart.SameStateAsUninterruptedAbsorbingPaddle (probes.forces) instead.
  if (SEICHE_UNDER_SANITIZER) GTEST_SKIP() << "a long run; its code is under the sanitizers in the restart test";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("seiche_loads_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const CaseSpec c = read_case_text(gate_tank(), (dir / "gate.toml").string());
  RunOptions opt;
  opt.log = nullptr;
  opt.output_dir = (dir / "out").string();
  Simulation<2> sim(c, opt);
  sim.run();
  // probes/forces.csv over the last half second, averaged (the fill's first adjustment over).
  const std::string csv = read_text((dir / "out/probes/forces.csv").string());
  ASSERT_EQ(csv.substr(0, csv.find('\n')), "time,g0_fx,g0_fy,g0_mz,g0_x,g0_y,g2_fx,g2_fy,g2_mz,g2_x,g2_y");
  std::istringstream in(csv.substr(csv.find('\n') + 1));
  std::string line;
  double fx = 0, mz = 0, floor = 0, n = 0, rows = 0, hinge_x = 0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream ls(line);
    for (std::string f; std::getline(ls, f, ',');) v.push_back(std::stod(f));
    ASSERT_EQ(v.size(), 11u) << line;
    rows += 1;
    if (v[0] < 1.0) continue;
    floor += v[2], fx += v[6], mz += v[8], hinge_x = v[9];
    n += 1;
  }
  fx /= n, mz /= n, floor /= n;
  const double rho = 1000, g = 9.81, h = 0.4, F = rho * g * h * h / 2, M = rho * g * h * h * h / 6, W = rho * g * 0.8 * h;
  std::printf("gate: force %.2f N/m (hydrostatic %.2f), moment about the hinge %.3f N m/m (%.3f); tank: vertical %.1f N/m "
              "(the water's weight %.1f)\n", fx, F, mz, -M, floor, W);
  EXPECT_GT(rows, 25) << "a row per probe interval";
  EXPECT_DOUBLE_EQ(hinge_x, 0.8) << "the gate's moment is about its hinge";
  EXPECT_NEAR(fx, F, 0.03 * F);
  EXPECT_NEAR(mz, -M, 0.03 * M) << "the water pushes the gate's face toward +x a third of the depth up: clockwise";
  EXPECT_NEAR(floor, -W, 0.02 * W);
  std::filesystem::remove_all(dir);
}

TEST(BlockLoads, RefusedOutsideWcsph) {
  std::string riemann = gate_tank();
  riemann.replace(riemann.find("kernel = \"wendland_c2\""), 22, "kernel = \"wendland_c2\"\nscheme = \"riemann\"");
  EXPECT_THROW(read_case_text(riemann, "gate.toml"), InputError);
}
