#include "seiche/integrators/integrator.hpp"

#include "seiche/integrators/integrator_steps.hpp"
#include "seiche/schemes/wcsph.hpp"

namespace seiche {

template <int D>
void prepare_integrator(IntegratorKind kind, ParticleSet<D>& ps, bool compensated_sums) {
  ps.enable(ps.rho_old, true);
  ps.enable(ps.rho_res, compensated_sums);
  ps.enable(ps.pos_res, compensated_sums);
  ps.enable(ps.rho_old_res, compensated_sums && kind == IntegratorKind::Verlet);
  ps.enable(ps.vel_old, true);
  ps.enable(ps.pos_old, kind == IntegratorKind::Symplectic);
}

template <int D>
double integrate_step(IntegratorKind kind, IntegratorState& st, const Wcsph<D>& scheme,
                      const CellList<D>& cells, ParticleSet<D>& ps, double t) {
  return integrator_steps::integrate_step<D>(kind, st, scheme, cells, ps, t);
}

template void prepare_integrator<2>(IntegratorKind, ParticleSet<2>&, bool);
template void prepare_integrator<3>(IntegratorKind, ParticleSet<3>&, bool);
template double integrate_step<2>(IntegratorKind, IntegratorState&, const Wcsph<2>&,
                                  const CellList<2>&, ParticleSet<2>&, double);
template double integrate_step<3>(IntegratorKind, IntegratorState&, const Wcsph<3>&,
                                  const CellList<3>&, ParticleSet<3>&, double);

}  // namespace seiche
