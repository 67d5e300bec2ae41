#pragma once
// The integrators' steps, written against the rates interface (integrators/rates.hpp) and not
// against a scheme: WCSPH and Riemann SPH instantiate them in integrator.cpp; a new scheme, phase
// or body model that offers the interface is advanced by the same steps unchanged.

#include <algorithm>

#include "seiche/core/execution.hpp"
#include "seiche/integrators/integrator.hpp"
#include "seiche/integrators/particle_update.hpp"
#include "seiche/integrators/rates.hpp"

namespace seiche::integrator_steps {

// base + delta + res rounded, with what the rounding lost left in res (Fast2Sum: |base| is far
// above |delta + res| for a density).
inline real add_compensated(real base, real delta, real& res) {
  const real y = delta + res;
  const real t = base + y;
  res = y - (t - base);
  return t;
}

// A compensated position update x + dx, componentwise. (The plain updates are written out where
// they happen, as before compensation existed, so that their rounding, FMA contraction included,
// is unchanged.)
template <int D>
Vec<D> add_compensated(const Vec<D>& x, const Vec<D>& dx, Vec<D>* res) {
  Vec<D> out;
  for (int d = 0; d < D; ++d) out[d] = add_compensated(x[d], dx[d], (*res)[d]);
  return out;
}

// A compensated density update base + delta; a limited result (dynamic walls held at rho0) drops
// the residual.
template <class Scheme, class PS>
real update_density(const Scheme& scheme, const PS& ps, std::size_t i, real base, real delta, real* res) {
  const real t = add_compensated(base, delta, *res);
  const real lim = scheme.limit_density(ps, i, t);
  if (lim != t) *res = 0;
  return lim;
}

template <class R>
double limited_dt(const IntegratorState& st, const R& scheme, const TimeStepLimits& lim) {
  double dt = scheme.time_step(lim, st.cfl);
  if (st.dt_max > 0) dt = std::min(dt, st.dt_max);
  return dt;
}

// Symplectic position-Verlet predictor-corrector (Leimkuhler et al. 1996, as in DualSPHysics):
// x^{n+1/2} = x^n + dt/2 u^n, u^{n+1/2} = u^n + dt/2 a^n, rho^{n+1/2} = rho^n + dt/2 D^n;
// u^{n+1} = u^n + dt a^{n+1/2}, x^{n+1} = x^{n+1/2} + dt/2 u^{n+1},
// rho^{n+1} = rho^n (2 - eps)/(2 + eps), eps = -(D/rho)^{n+1/2} dt.
template <int D, class R>
double step_symplectic(IntegratorState& st, const R& scheme, const CellList<D>& cells,
                       ParticleSet<D>& ps, double t) {
  const double dt = limited_dt(st, scheme, scheme.evaluate(cells, ps, t));
  const real h2 = static_cast<real>(0.5 * dt), rdt = static_cast<real>(dt);
  const std::size_t n = ps.size();
  real* res = ps.rho_res.empty() ? nullptr : ps.rho_res.data();
  Vec<D>* xres = ps.pos_res.empty() ? nullptr : ps.pos_res.data();
  Exec::for_each_index(n, parallel_min_particles, [&](std::size_t i) {
    if (!res && !xres) {  // the plain update, as the device engine makes it
      update::symplectic_predict<D>(scheme.integrates_density(ps, i), ps.is_fluid(i), h2, ps.rho[i], ps.rho_old[i],
                                    ps.drho[i], ps.pos[i], ps.pos_old[i], ps.vel[i], ps.vel_old[i], ps.acc[i],
                                    [&](real r) { return scheme.limit_density(ps, i, r); });
      return;
    }
    ps.rho_old[i] = ps.rho[i];
    if (scheme.integrates_density(ps, i))  // the prediction to n+1/2 keeps the residual as it is
      ps.rho[i] = scheme.limit_density(ps, i, res ? ps.rho[i] + (h2 * ps.drho[i] + res[i]) : ps.rho[i] + h2 * ps.drho[i]);
    if (!ps.is_fluid(i)) return;
    ps.pos_old[i] = ps.pos[i];
    ps.vel_old[i] = ps.vel[i];
    if (xres)
      ps.pos[i] += ps.vel[i] * h2 + xres[i];  // prediction: the residual kept as it is
    else
      ps.pos[i] += ps.vel[i] * h2;
    ps.vel[i] += ps.acc[i] * h2;
  });
  scheme.move_walls(ps, t, t + 0.5 * dt);
  scheme.evaluate(cells, ps, t + 0.5 * dt);
  Exec::for_each_index(n, parallel_min_particles, [&](std::size_t i) {
    if (!res && !xres) {
      update::symplectic_correct<D>(scheme.integrates_density(ps, i), ps.is_fluid(i), h2, rdt, ps.rho[i], ps.rho_old[i],
                                    ps.drho[i], ps.pos[i], ps.pos_old[i], ps.vel[i], ps.vel_old[i], ps.acc[i],
                                    [&](real r) { return scheme.limit_density(ps, i, r); });
      return;
    }
    if (scheme.integrates_density(ps, i)) {
      const real eps = -ps.drho[i] / ps.rho[i] * rdt;
      // Compensated: rho^n plus its increment rho^n (-2 eps)/(2 + eps). Plain: the product as
      // published, so that runs without compensation keep their arithmetic.
      ps.rho[i] = res ? update_density(scheme, ps, i, ps.rho_old[i], ps.rho_old[i] * (real(-2) * eps) / (real(2) + eps), res + i)
                      : scheme.limit_density(ps, i, ps.rho_old[i] * (real(2) - eps) / (real(2) + eps));
    }
    if (!ps.is_fluid(i)) return;
    ps.vel[i] = ps.vel_old[i] + ps.acc[i] * rdt;
    if (xres)
      ps.pos[i] = add_compensated<D>(ps.pos_old[i], (ps.vel_old[i] + ps.vel[i]) * h2, xres + i);
    else
      ps.pos[i] = ps.pos_old[i] + (ps.vel_old[i] + ps.vel[i]) * h2;
  });
  scheme.move_walls(ps, t + 0.5 * dt, t + dt);
  return dt;
}

// Leapfrog, seed eq. (14), in kick-drift-kick form with one evaluation per step:
// u^{n+1/2} = u^n + dt/2 a^n, x^{n+1} = x^n + dt u^{n+1/2}, a^{n+1} from the state at n+1 with
// u and rho predicted to n+1, then u^{n+1} = u^{n+1/2} + dt/2 a^{n+1} (rho likewise).
template <int D, class R>
double step_leapfrog(IntegratorState& st, const R& scheme, const CellList<D>& cells,
                     ParticleSet<D>& ps, double t) {
  if (!st.rates_valid) {
    st.limits = scheme.evaluate(cells, ps, t);
    st.rates_valid = true;
  }
  const double dt = limited_dt(st, scheme, st.limits);
  const real h2 = static_cast<real>(0.5 * dt), rdt = static_cast<real>(dt);
  const std::size_t n = ps.size();
  real* res = ps.rho_res.empty() ? nullptr : ps.rho_res.data();
  Vec<D>* xres = ps.pos_res.empty() ? nullptr : ps.pos_res.data();
  Exec::for_each_index(n, parallel_min_particles, [&](std::size_t i) {
    if (!res && !xres) {  // the plain update, as the device engine makes it
      update::leapfrog_first<D>(scheme.integrates_density(ps, i), ps.is_fluid(i), h2, rdt, ps.rho[i], ps.rho_old[i], ps.drho[i],
                                ps.pos[i], ps.vel[i], ps.vel_old[i], ps.acc[i],
                                [&](real r) { return scheme.limit_density(ps, i, r); });
      return;
    }
    if (scheme.integrates_density(ps, i)) {
      ps.rho_old[i] = res ? add_compensated(ps.rho[i], h2 * ps.drho[i], res[i]) : ps.rho[i] + h2 * ps.drho[i];  // rho^{n+1/2}
      ps.rho[i] = scheme.limit_density(ps, i, res ? ps.rho_old[i] + (h2 * ps.drho[i] + res[i]) : ps.rho_old[i] + h2 * ps.drho[i]);
    }
    if (!ps.is_fluid(i)) return;
    ps.vel_old[i] = ps.vel[i] + ps.acc[i] * h2;  // u^{n+1/2}
    if (xres)
      ps.pos[i] = add_compensated<D>(ps.pos[i], ps.vel_old[i] * rdt, xres + i);
    else
      ps.pos[i] += ps.vel_old[i] * rdt;
    ps.vel[i] = ps.vel_old[i] + ps.acc[i] * h2;  // predicted u^{n+1}
  });
  scheme.move_walls(ps, t, t + dt);
  st.limits = scheme.evaluate(cells, ps, t + dt);
  Exec::for_each_index(n, parallel_min_particles, [&](std::size_t i) {
    if (!res && !xres) {
      update::leapfrog_second<D>(scheme.integrates_density(ps, i), ps.is_fluid(i), h2, ps.rho[i], ps.rho_old[i], ps.drho[i],
                                 ps.vel[i], ps.vel_old[i], ps.acc[i], [&](real r) { return scheme.limit_density(ps, i, r); });
      return;
    }
    if (scheme.integrates_density(ps, i))
      ps.rho[i] = res ? update_density(scheme, ps, i, ps.rho_old[i], h2 * ps.drho[i], res + i)
                      : scheme.limit_density(ps, i, ps.rho_old[i] + h2 * ps.drho[i]);
    if (ps.is_fluid(i)) ps.vel[i] = ps.vel_old[i] + ps.acc[i] * h2;
  });
  return dt;
}

// Verlet scheme of Monaghan (1992) with an Euler step every N steps (DualSPHysics' default):
// u^{n+1} = u^{n-1} + 2 dt a^n, x^{n+1} = x^n + dt u^n + dt^2/2 a^n, rho^{n+1} = rho^{n-1} + 2 dt D^n;
// every N-th step u^{n+1} = u^n + dt a^n and rho^{n+1} = rho^n + dt D^n instead.
template <int D, class R>
double step_verlet(IntegratorState& st, const R& scheme, const CellList<D>& cells,
                   ParticleSet<D>& ps, double t) {
  const double dt = limited_dt(st, scheme, scheme.evaluate(cells, ps, t));
  const bool euler = st.verlet_euler_every <= 1 || st.step % static_cast<std::uint64_t>(st.verlet_euler_every) == 0;
  const real rdt = static_cast<real>(dt), half_dt2 = static_cast<real>(0.5 * dt * dt);
  const real k = euler ? rdt : real(2) * rdt;
  const std::size_t n = ps.size();
  const bool comp = !ps.rho_res.empty();
  Vec<D>* xres = ps.pos_res.empty() ? nullptr : ps.pos_res.data();
  Exec::for_each_index(n, parallel_min_particles, [&](std::size_t i) {
    if (!comp && !xres) {  // the plain update, as the device engine makes it
      update::verlet<D>(scheme.integrates_density(ps, i), ps.is_fluid(i), euler, k, rdt, half_dt2, ps.rho[i], ps.rho_old[i],
                        ps.drho[i], ps.pos[i], ps.vel[i], ps.vel_old[i], ps.acc[i],
                        [&](real r) { return scheme.limit_density(ps, i, r); });
      return;
    }
    if (scheme.integrates_density(ps, i)) {
      // Two interleaved sequences (n-1 -> n+1), each with its residual; an Euler step restarts
      // both from rho^n.
      const real base = euler ? ps.rho[i] : ps.rho_old[i];
      real r = comp ? (euler ? ps.rho_res[i] : ps.rho_old_res[i]) : real(0);
      if (comp) ps.rho_old_res[i] = ps.rho_res[i];
      ps.rho_old[i] = ps.rho[i];
      ps.rho[i] = comp ? update_density(scheme, ps, i, base, k * ps.drho[i], &r)
                       : scheme.limit_density(ps, i, base + k * ps.drho[i]);
      if (comp) ps.rho_res[i] = r;
    }
    if (!ps.is_fluid(i)) return;
    const Vec<D> u_n = ps.vel[i];
    const Vec<D> base = euler ? u_n : ps.vel_old[i];
    if (xres)
      ps.pos[i] = add_compensated<D>(ps.pos[i], u_n * rdt + ps.acc[i] * half_dt2, xres + i);
    else
      ps.pos[i] += u_n * rdt + ps.acc[i] * half_dt2;
    ps.vel[i] = base + ps.acc[i] * k;
    ps.vel_old[i] = u_n;
  });
  scheme.move_walls(ps, t, t + dt);
  return dt;
}

template <int D, class R>
  requires RatesModel<R, D>
double integrate_step(IntegratorKind kind, IntegratorState& st, const R& rates, const CellList<D>& cells,
                      ParticleSet<D>& ps, double t) {
  double dt = 0;
  switch (kind) {
    case IntegratorKind::Symplectic: dt = step_symplectic(st, rates, cells, ps, t); break;
    case IntegratorKind::Leapfrog: dt = step_leapfrog(st, rates, cells, ps, t); break;
    case IntegratorKind::Verlet: dt = step_verlet(st, rates, cells, ps, t); break;
  }
  ++st.step;
  return dt;
}

}  // namespace seiche::integrator_steps
