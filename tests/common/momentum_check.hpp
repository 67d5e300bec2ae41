#pragma once
// The momentum check of a periodic box without walls or gravity: the particles stirred (random
// velocities up to 0.3 m/s, densities within 1 % of their material's rho0), one evaluation's net
// force zero relative to sum |m a| (pair forces cancel pair by pair), and the momentum after 60
// steps that of the start, relative to sum |m u|, while the flow does change.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "seiche/run/simulation.hpp"

namespace seiche::test {

template <class Rho0>
void expect_momentum_conserved(Simulation<2>& sim, unsigned seed, Rho0 rho0_of, std::size_t particles,
                               const char* what = nullptr) {
  auto& ps = sim.particles();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ps.vel[i] = Vec<2>{{real(0.3 * U(rng)), real(0.3 * U(rng))}};
    ps.rho[i] = real(rho0_of(ps.material[i]) * (1 + 0.01 * U(rng)));
  }
  auto momentum = [&](double& px, double& py, double& scale) {
    px = py = scale = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      px += double(ps.mass[i]) * ps.vel[i][0];
      py += double(ps.mass[i]) * ps.vel[i][1];
      scale += double(ps.mass[i]) * norm(ps.vel[i]);
    }
  };
  double px0, py0, s0;
  momentum(px0, py0, s0);
  sim.initial_time_step();  // one evaluation
  double fx = 0, fy = 0, fs = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    fx += double(ps.mass[i]) * ps.acc[i][0];
    fy += double(ps.mass[i]) * ps.acc[i][1];
    fs += double(ps.mass[i]) * norm(ps.acc[i]);
  }
  ASSERT_GT(fs, 0.0);
  const double tol = sizeof(real) == 4 ? 1e-5 : 1e-12;
  if (what) std::printf("%s: net force %.3g, %.3g of sum |m a|\n", what, fx / fs, fy / fs);
  EXPECT_LT(std::fabs(fx) / fs, tol);
  EXPECT_LT(std::fabs(fy) / fs, tol);
  for (int k = 0; k < 60; ++k) sim.step();
  double px, py, s;
  momentum(px, py, s);
  EXPECT_EQ(ps.size(), particles);
  EXPECT_LT(std::fabs(px - px0) / s0, 20 * tol);
  EXPECT_LT(std::fabs(py - py0) / s0, 20 * tol);
  EXPECT_GT(std::fabs(s - s0) / s0, 1e-6);  // the flow did evolve
}

}  // namespace seiche::test
