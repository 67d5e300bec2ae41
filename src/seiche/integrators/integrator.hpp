#pragma once
// Time integration. Each integrator is a plain function that advances the particle set by one
// step and returns the step size it took; the run loop sorts the particles by cell before
// each call. The steps call a scheme only through the rates interface (integrators/rates.hpp;
// the steps themselves are in integrators/integrator_steps.hpp). State an integrator carries
// between steps lives in ParticleSet (vel_old, rho_old) and in IntegratorState, both saved in
// checkpoints.

#include <cstdint>

#include "seiche/neighbors/cell_list.hpp"
#include "seiche/particles/particle_set.hpp"
#include "seiche/physics/time_step.hpp"

namespace seiche {

enum class IntegratorKind { Symplectic, Leapfrog, Verlet };

struct IntegratorState {
  std::uint64_t step = 0;        // steps taken so far
  bool rates_valid = false;      // leapfrog: ps.acc/drho hold the rates at the present state
  TimeStepLimits limits;         // leapfrog: what the next step size depends on
  int verlet_euler_every = 40;   // Verlet: an Euler step every N steps (Monaghan 1992)
  double cfl = 0.2;
  double dt_max = 0;             // 0: no limit
};

// Allocates the fields the integrator keeps between stages or steps. With `compensated_sums`
// each density and position update is a compensated (Kahan) sum: in single precision a slow
// flow's increment per step, below half a unit in the last place (3e-5 kg/m^3 of a density of
// 1000, 3e-8 m of a position of 0.5 m), is otherwise lost or doubled, and the water cannot
// settle (docs/performance.md, "Precision").
template <int D>
void prepare_integrator(IntegratorKind kind, ParticleSet<D>& ps, bool compensated_sums = false);

template <int D>
class Wcsph;

// WCSPH and Riemann SPH's step (instantiated in integrator.cpp); any other rates model calls
// integrator_steps::integrate_step directly.
template <int D>
double integrate_step(IntegratorKind kind, IntegratorState& st, const Wcsph<D>& scheme,
                      const CellList<D>& cells, ParticleSet<D>& ps, double t);

}  // namespace seiche
