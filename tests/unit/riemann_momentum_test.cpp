// Riemann SPH conserves momentum: in a periodic box without walls or gravity, random
// velocities and densities, the pair pass of schemes/riemann_rates.cpp gives a zero net force
// (P* is the same seen from a and from b, the pair forces cancel) and the momentum stays put
// over many steps, for both star-state solvers (as tests/unit/momentum_test.cpp for WCSPH).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "seiche/io/case_reader.hpp"
#include "seiche/run/simulation.hpp"
#include "../common/momentum_check.hpp"
#include "../common/periodic_box.hpp"

using namespace seiche;

namespace {

std::string riemann_box(const std::string& solver, const std::string& viscosity) {
  return seiche::test::periodic_box_case(
      fmt::format("sound_speed = 10.0\nviscosity = \"{}\"\nkinematic_viscosity = 1e-3", viscosity),
      fmt::format("dp = 0.05\nscheme = \"riemann\"\nriemann_solver = \"{}\"\ndensity_diffusion = \"none\"", solver), 0.02);
}

void check(const std::string& solver, const std::string& viscosity) {
  SCOPED_TRACE(solver + " / " + viscosity);
  CaseSpec c = read_case_text(riemann_box(solver, viscosity), "periodic_riemann.toml");
  ASSERT_EQ(c.scheme, SchemeKind::Riemann);
  RunOptions opt;
  opt.log = nullptr;
  opt.write_outputs = false;
  Simulation<2> sim(c, opt);
  // Unequal densities: unequal impedances too. Single precision: each particle's force is a sum
  // of ~30 terms, relative round-off ~1e-7 each (the helper's bound, 1e-5 of sum |m a|). Measured
  // |sum m a| / sum |m a| <= 2e-8 for both solvers, momentum drift <= 1e-8 of sum m |u| over 60
  // steps; a P* that is not symmetric in (a, b) (rho_a in place of rhobar in Zhang's P*, tried)
  // gives a net force of 1.2e-4 and a drift of 1.2e-5.
  const std::string what = solver + " / " + viscosity;
  seiche::test::expect_momentum_conserved(sim, 11, [](int) { return 1000.0; }, 400, what.c_str());
}

}  // namespace

TEST(RiemannMomentum, ConservedZhangLimited) { check("zhang_limited", "none"); }
TEST(RiemannMomentum, ConservedParshikovMedin) { check("parshikov_medin", "none"); }
TEST(RiemannMomentum, ConservedWithLaminarViscosityOnTop) { check("zhang_limited", "laminar"); }
