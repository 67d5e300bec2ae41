// The integrators advance any rates model, not only a scheme: a model of free fall under a
// constant acceleration g (the rates interface of integrators/rates.hpp, nothing of WCSPH) is
// integrated exactly by the symplectic and leapfrog steps (x = x0 + u0 t + g t^2 / 2 and
// u = u0 + g t to round-off at every step) and by the Verlet step; the density follows a
// constant rate.
#include <gtest/gtest.h>

#include "seiche/integrators/integrator_steps.hpp"

using namespace seiche;

namespace {

struct FreeFall {
  Vec<2> g{{real(0), real(-9.81)}};
  real drho = real(-2);  // kg/m^3 per s
  double dt = 1e-3;
  mutable int evaluations = 0;
  TimeStepLimits evaluate(const CellList<2>&, ParticleSet<2>& ps, double) const {
    ++evaluations;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      ps.acc[i] = g;
      ps.drho[i] = drho;
    }
    return {};
  }
  double time_step(const TimeStepLimits&, double) const { return dt; }
  void move_walls(ParticleSet<2>&, double, double) const {}
  bool integrates_density(const ParticleSet<2>&, std::size_t) const { return true; }
  real limit_density(const ParticleSet<2>&, std::size_t, real rho) const { return rho; }
};
static_assert(RatesModel<FreeFall, 2>);

void falls_exactly(IntegratorKind kind) {
  ParticleSet<2> ps;
  ps.push_back(Vec<2>{{real(0.5), real(2)}}, Vec<2>{{real(1), real(0)}}, real(1000), real(0), real(1), Kind::Fluid, 0);
  prepare_integrator<2>(kind, ps, /*compensated_sums=*/true);  // the density increments are below its ulp
  FreeFall model;
  IntegratorState st;
  st.verlet_euler_every = 40;
  const CellList<2> cells;
  double t = 0;
  for (int k = 0; k < 200; ++k) t += integrator_steps::integrate_step<2>(kind, st, model, cells, ps, t);
  EXPECT_EQ(st.step, 200u);
  EXPECT_NEAR(t, 0.2, 1e-12);
  const double x = 0.5 + 1.0 * t, y = 2 - 0.5 * 9.81 * t * t;
  const double tol = kind == IntegratorKind::Verlet ? 2e-4 : 2e-5;  // single precision: a few ulps of 2 m
  EXPECT_NEAR(ps.pos[0][0], x, tol);
  EXPECT_NEAR(ps.pos[0][1], y, tol);
  EXPECT_NEAR(ps.vel[0][1], -9.81 * t, 1e-4);
  EXPECT_NEAR(ps.rho[0], 1000 - 2 * t, 2e-4);
  EXPECT_GE(model.evaluations, 200);
}

}  // namespace

TEST(IntegratorRates, SymplecticAdvancesAnyRatesModel) { falls_exactly(IntegratorKind::Symplectic); }
TEST(IntegratorRates, LeapfrogAdvancesAnyRatesModel) { falls_exactly(IntegratorKind::Leapfrog); }
TEST(IntegratorRates, VerletAdvancesAnyRatesModel) { falls_exactly(IntegratorKind::Verlet); }
