#pragma once
// A step of WCSPH or Riemann SPH on one rank of a distributed run: the integrators' own steps
// (integrators/integrator_steps.hpp) through the rates interface, wrapped so that each
// evaluation first brings the halo up to date and its time-step limits are those of the whole
// run (parallel/domain.hpp). Every rank takes the same step size.

#include "seiche/integrators/integrator.hpp"
#include "seiche/parallel/domain.hpp"

namespace seiche {

template <int D>
class Wcsph;

namespace parallel {

// The rates interface (integrators/rates.hpp) of a scheme on one rank.
template <int D, class R>
struct DistributedRates {
  const R& rates;
  Domain<D>& domain;

  TimeStepLimits evaluate(const CellList<D>& cells, ParticleSet<D>& ps, double t) const {
    domain.sync(ps);
    return domain.reduce(rates.evaluate(cells, ps, t), ps);
  }
  double time_step(const TimeStepLimits& lim, double cfl) const { return rates.time_step(lim, cfl); }
  void move_walls(ParticleSet<D>& ps, double t0, double t1) const { rates.move_walls(ps, t0, t1); }
  bool integrates_density(const ParticleSet<D>& ps, std::size_t i) const { return rates.integrates_density(ps, i); }
  real limit_density(const ParticleSet<D>& ps, std::size_t i, real rho) const { return rates.limit_density(ps, i, rho); }
};

template <int D>
double integrate_distributed_step(IntegratorKind kind, IntegratorState& st, const Wcsph<D>& scheme, Domain<D>& domain,
                                  const CellList<D>& cells, ParticleSet<D>& ps, double t);

}  // namespace parallel
}  // namespace seiche
