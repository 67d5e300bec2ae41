#pragma once
// The integrators' updates of one particle, on plain values (SEICHE_HD): the CPU steps
// (integrators/integrator_steps.hpp, without compensated sums) and the device engine
// (device/device_engine.hpp) call the same arithmetic. `integrates`: the particle carries an
// evolving density (fluid; walls of the dynamic condition); `fluid`: it moves with its velocity;
// `limit(rho)`: the scheme's density after an update (dynamic walls held at rho0 or above).

#include "seiche/core/config.hpp"
#include "seiche/core/vec.hpp"

namespace seiche::update {

// Dynamic boundary particles stay at or above rho0 (Crespo et al. 2007, as in DualSPHysics), so
// walls never pull the fluid; a fluid particle's density is left as it is.
SEICHE_HD inline real floor_density(bool fluid, real rho0, real rho) { return (!fluid && rho < rho0) ? rho0 : rho; }

// Symplectic position Verlet, predictor to n+1/2 (integrator_steps.hpp, step_symplectic).
template <int D, class Limit>
SEICHE_HD inline void symplectic_predict(bool integrates, bool fluid, real h2, real& rho, real& rho_old, real drho,
                                         Vec<D>& pos, Vec<D>& pos_old, Vec<D>& vel, Vec<D>& vel_old, const Vec<D>& acc,
                                         const Limit& limit) {
  rho_old = rho;
  if (integrates) rho = limit(rho + h2 * drho);
  if (!fluid) return;
  pos_old = pos;
  vel_old = vel;
  pos += vel * h2;
  vel += acc * h2;
}

// Its corrector to n+1: rho^{n+1} = rho^n (2 - eps)/(2 + eps), eps = -(D/rho)^{n+1/2} dt.
template <int D, class Limit>
SEICHE_HD inline void symplectic_correct(bool integrates, bool fluid, real h2, real rdt, real& rho, real rho_old,
                                         real drho, Vec<D>& pos, const Vec<D>& pos_old, Vec<D>& vel,
                                         const Vec<D>& vel_old, const Vec<D>& acc, const Limit& limit) {
  if (integrates) {
    const real eps = -drho / rho * rdt;
    rho = limit(rho_old * (real(2) - eps) / (real(2) + eps));
  }
  if (!fluid) return;
  vel = vel_old + acc * rdt;
  pos = pos_old + (vel_old + vel) * h2;
}

// Verlet of Monaghan (1992): k = 2 dt from n-1 to n+1, or dt on an Euler step from n.
template <int D, class Limit>
SEICHE_HD inline void verlet(bool integrates, bool fluid, bool euler, real k, real rdt, real half_dt2, real& rho,
                             real& rho_old, real drho, Vec<D>& pos, Vec<D>& vel, Vec<D>& vel_old, const Vec<D>& acc,
                             const Limit& limit) {
  if (integrates) {
    const real base = euler ? rho : rho_old;
    rho_old = rho;
    rho = limit(base + k * drho);
  }
  if (!fluid) return;
  const Vec<D> u_n = vel;
  const Vec<D> base = euler ? u_n : vel_old;
  pos += u_n * rdt + acc * half_dt2;
  vel = base + acc * k;
  vel_old = u_n;
}

// Leapfrog in kick-drift-kick form (integrator_steps.hpp, step_leapfrog): the first half,
// u^{n+1/2} = u^n + dt/2 a^n, x^{n+1} = x^n + dt u^{n+1/2}, with u and rho predicted to n+1 for the
// evaluation there (rho_old and vel_old hold the half-step values) ...
template <int D, class Limit>
SEICHE_HD inline void leapfrog_first(bool integrates, bool fluid, real h2, real rdt, real& rho, real& rho_old, real drho,
                                     Vec<D>& pos, Vec<D>& vel, Vec<D>& vel_old, const Vec<D>& acc, const Limit& limit) {
  if (integrates) {
    rho_old = rho + h2 * drho;  // rho^{n+1/2}
    rho = limit(rho_old + h2 * drho);
  }
  if (!fluid) return;
  vel_old = vel + acc * h2;  // u^{n+1/2}
  pos += vel_old * rdt;
  vel = vel_old + acc * h2;  // predicted u^{n+1}
}

// ... and the second, from the rates at n+1.
template <int D, class Limit>
SEICHE_HD inline void leapfrog_second(bool integrates, bool fluid, real h2, real& rho, real rho_old, real drho, Vec<D>& vel,
                                      const Vec<D>& vel_old, const Vec<D>& acc, const Limit& limit) {
  if (integrates) rho = limit(rho_old + h2 * drho);
  if (fluid) vel = vel_old + acc * h2;
}

}  // namespace seiche::update
