// The piston wave maker (geometry[].motion.type = "piston_wave") in cases/wave_flume_2d.toml at
// half its resolution (h/dp = 10): the wave at the gauge one wavelength from the paddle, after the
// ramp and before the far wall's reflection returns, has the period of the paddle and about the
// height first-order theory gives its stroke.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "physics_util.hpp"
#include "seiche/io/probes.hpp"
#include "seiche/run/simulation.hpp"

using namespace seiche;
using namespace seiche::test;

TEST(WaveFlume, PistonMakesTheTargetWave) {
  const CaseSpec c = edited_case(source("cases/wave_flume_2d.toml"), {{"dp = 0.02 ", "dp = 0.04 "}});
  RunOptions opt;
  opt.log = nullptr;
  opt.write_outputs = false;
  opt.threads = 2;
  Simulation<2> sim(c, opt);
  const double H = 0.04, T = 1.5, depth = 0.4;
  const Vec<2> gauge{real(2.6), real(0.2)}, up{real(0), real(1)};
  std::vector<double> t, eta;
  for (double next = 5.0; next <= 8.5; next += 0.02) {
    while (sim.state().time < next) sim.step();
    const double level = with_kernel<2>(c.kernel, static_cast<real>(c.h), [&](const auto& kern) {
      return probe_level(sim.cells(), sim.particles(), kern, gauge, up, static_cast<real>(c.dp), 0.0);
    });
    t.push_back(sim.state().time);
    eta.push_back(level - depth);
  }
  // Zero up-crossings of the level about its mean: the period from the first to the last.
  double mean = 0;
  for (double e : eta) mean += e;
  mean /= static_cast<double>(eta.size());
  std::vector<double> ups;
  for (std::size_t i = 0; i + 1 < eta.size(); ++i)
    if (eta[i] < mean && eta[i + 1] >= mean)
      ups.push_back(t[i] + (t[i + 1] - t[i]) * (mean - eta[i]) / (eta[i + 1] - eta[i]));
  ASSERT_GE(ups.size(), 2u) << "no wave at the gauge";
  const double period = (ups.back() - ups.front()) / static_cast<double>(ups.size() - 1);
  const double height = *std::max_element(eta.begin(), eta.end()) - *std::min_element(eta.begin(), eta.end());
  std::printf("gauge at x = 2.6 m, t = 5 .. 8.5 s: period %.4f s (paddle %.2f s), height %.4f m (target %.3f m), "
              "mean level %.4f m above still water\n", period, T, height, H, mean);
  EXPECT_NEAR(period, T, 0.02 * T);
  EXPECT_NEAR(height, H, 0.15 * H);
  EXPECT_LT(std::abs(mean), 0.1 * H);
}
