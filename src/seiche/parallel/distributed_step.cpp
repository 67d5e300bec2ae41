#include "seiche/parallel/distributed_step.hpp"

#include "seiche/integrators/integrator_steps.hpp"
#include "seiche/schemes/wcsph.hpp"

namespace seiche::parallel {

template <int D>
double integrate_distributed_step(IntegratorKind kind, IntegratorState& st, const Wcsph<D>& scheme, Domain<D>& domain,
                                  const CellList<D>& cells, ParticleSet<D>& ps, double t) {
  const DistributedRates<D, Wcsph<D>> rates{scheme, domain};
  const double dt = integrator_steps::integrate_step<D>(kind, st, rates, cells, ps, t);
  domain.touched();
  return dt;
}

template double integrate_distributed_step<2>(IntegratorKind, IntegratorState&, const Wcsph<2>&, Domain<2>&,
                                              const CellList<2>&, ParticleSet<2>&, double);
template double integrate_distributed_step<3>(IntegratorKind, IntegratorState&, const Wcsph<3>&, Domain<3>&,
                                              const CellList<3>&, ParticleSet<3>&, double);

}  // namespace seiche::parallel
