#pragma once
// What an integrator needs of a scheme: the rates interface. A scheme (WCSPH and Riemann SPH
// today; a second phase or a body model later) offers these five calls and is advanced by the
// symplectic, leapfrog and Verlet steps of integrators/integrator_steps.hpp unchanged:
//   evaluate(cells, ps, t)       fills ps.acc and ps.drho at time t; returns the time-step limits
//   time_step(limits, cfl)       the step those limits allow
//   move_walls(ps, t0, t1)       prescribed motion of walls and bodies over [t0, t1]
//   integrates_density(ps, i)    whether particle i's density is advanced by drho
//   limit_density(ps, i, rho)    the density particle i keeps after an update to rho

#include <concepts>
#include <cstddef>

#include "seiche/core/config.hpp"
#include "seiche/neighbors/cell_list.hpp"
#include "seiche/particles/particle_set.hpp"
#include "seiche/physics/time_step.hpp"

namespace seiche {

template <class R, int D>
concept RatesModel = requires(const R& r, const CellList<D>& cells, ParticleSet<D>& ps, const TimeStepLimits& lim,
                              double t, double cfl, std::size_t i, real rho) {
  { r.evaluate(cells, ps, t) } -> std::same_as<TimeStepLimits>;
  { r.time_step(lim, cfl) } -> std::convertible_to<double>;
  r.move_walls(ps, t, t);
  { r.integrates_density(ps, i) } -> std::convertible_to<bool>;
  { r.limit_density(ps, i, rho) } -> std::convertible_to<real>;
};

}  // namespace seiche
