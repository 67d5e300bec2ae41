// Conservation in a periodic box without walls or gravity: the pair forces cancel (zero net
// force) and linear momentum is conserved over many steps, for each viscosity and diffusion
// model and each integrator.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "seiche/io/case_reader.hpp"
#include "seiche/run/simulation.hpp"
#include "../common/momentum_check.hpp"
#include "../common/periodic_box.hpp"

using namespace seiche;

namespace {

std::string periodic_box(const std::string& viscosity, const std::string& diffusion, const std::string& integrator) {
  return seiche::test::periodic_box_case(
      fmt::format("sound_speed = 10.0\nviscosity = \"{}\"\nalpha = 0.1\nkinematic_viscosity = 1e-3", viscosity),
      fmt::format("dp = 0.05\ndensity_diffusion = \"{}\"", diffusion), 0.02,
      fmt::format("[time]\nintegrator = \"{}\"\n", integrator));
}

void check(const std::string& viscosity, const std::string& diffusion, const std::string& integrator) {
  SCOPED_TRACE(viscosity + " / " + diffusion + " / " + integrator);
  CaseSpec c = read_case_text(periodic_box(viscosity, diffusion, integrator), "periodic.toml");
  RunOptions opt;
  opt.log = nullptr;
  opt.write_outputs = false;
  Simulation<2> sim(c, opt);
  seiche::test::expect_momentum_conserved(sim, 5, [](int) { return 1000.0; }, 400);
}

}  // namespace

TEST(Momentum, ConservedInPeriodicBoxArtificial) {
  for (const char* d : {"none", "molteni", "antuono", "fourtakas"}) check("artificial", d, "symplectic");
}
TEST(Momentum, ConservedInPeriodicBoxLaminar) { check("laminar", "fourtakas", "symplectic"); }
TEST(Momentum, ConservedWithEachIntegrator) {
  check("artificial", "molteni", "leapfrog");
  check("artificial", "molteni", "verlet");
}
