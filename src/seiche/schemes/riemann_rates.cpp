#include "seiche/schemes/riemann_rates.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "seiche/neighbors/neighbor_loop.hpp"
#include "seiche/physics/continuity.hpp"
#include "seiche/physics/riemann.hpp"
#include "seiche/physics/time_step.hpp"
#include "seiche/schemes/pair_stage.hpp"
#include "seiche/physics/viscosity_artificial.hpp"
#include "seiche/physics/viscosity_laminar.hpp"

namespace seiche {

namespace {

struct RiemannConstants {
  real h, eta2, support2, c0;
  real eta;        // Zhang's limiter
  real alpha;      // artificial viscosity on top of the solver's dissipation (0 when off)
  real nu;         // laminar viscosity
  real wall_visc;  // 1: walls exert viscous forces (no-slip), 0: free slip
  real mirror;     // 1: Adami walls enter with the mirrored velocity, 0: dynamic boundaries with their own
  real hydro;      // rho0 with sph.riemann_hydrostatic_correction, else 0 (riemann_pressure_jump)
};

// One pass over the neighbour pairs. For each particle the neighbours within the support are
// collected into a dense list and the pair loop has no branches: the wall flag of b selects
// the mirrored state, terms that are off have zero coefficients.
template <int D, class K, RiemannSolverKind Solver, bool Laminar, bool Ghost, bool Repulsive>
real pass(const CellList<D>& cells, ParticleSet<D>& ps, const PairStage<D>& st, const K& kern,
          const RiemannConstants& k, const Vec<D>& gravity, bool dbc_walls, const real* impedance,
          std::vector<NeighborBuffer<D>>& buffers, typename Wcsph<D>::PairCounts& counts) {
  const real* X[D];
  const real* U[D];
  const real* UV[D];
  for (int d = 0; d < D; ++d) {
    X[d] = st.x[d].data();
    U[d] = st.u[d].data();
    UV[d] = st.uv[d].empty() ? st.u[d].data() : st.uv[d].data();
  }
  const real* RHO = st.rho.data();
  const real* P = st.p.data();
  const real* M = st.mass.data();  // signed by kind
  buffers.resize(std::max(buffers.size(), static_cast<std::size_t>(omp_get_max_threads())));
  std::vector<PassTally> vmax(buffers.size());

  for_each_particle(cells, [&](std::uint32_t a, const NeighborRange<D>* R, int nr) {
    // Loop constants as locals (read through the closure, GCC re-loads them in every lane).
    const K kn = kern;
    const real h = k.h, eta2 = k.eta2, c0 = k.c0, eta = k.eta, alpha = k.alpha, nu = k.nu;
    const real wall_visc = k.wall_visc, mirror_walls = k.mirror, hydro = k.hydro;
    const Vec<D> g = gravity;
    const real* Xl[D];
    const real* Ul[D];
    const real* UVl[D];
    for (int d = 0; d < D; ++d) {
      Xl[d] = X[d];
      Ul[d] = U[d];
      UVl[d] = UV[d];
    }
    const real* const rho_v = RHO;
    const real* const p_v = P;
    const real* const m_v = M;
    const real* const z_v = impedance;
    NeighborBuffer<D>& nb = buffers[static_cast<std::size_t>(omp_get_thread_num())];
    real xa[D], ua[D];
    for (int d = 0; d < D; ++d) {
      xa[d] = Xl[d][a];
      ua[d] = Ul[d][a];
    }
    const bool a_fluid = staged_fluid(m_v[a]) != real(0);
    if (!a_fluid && !dbc_walls) {  // walls of the Adami and repulsive conditions take no rates
      ps.acc[a] = Vec<D>::zero();
      ps.drho[a] = 0;
      return;
    }
    collect_neighbors<D>(Xl, xa, R, nr, k.support2, nb);
    vmax[static_cast<std::size_t>(omp_get_thread_num())].count(nb.candidates, nb.n, nb.n);
    const std::int32_t* IDX = nb.idx.data();
    const real* DX[D];
    for (int d = 0; d < D; ++d) DX[d] = nb.dx[d].data();
    const real* R2 = nb.r2.data();
    const std::uint32_t n = nb.n;

    if (!a_fluid) {  // dynamic boundary (Crespo et al. 2007): continuity from the fluid, as in WCSPH
      real drho = 0;
#pragma omp simd reduction(+ : drho)
      for (std::uint32_t j = 0; j < n; ++j) {
        const std::int32_t b = IDX[j];
        Vec<D> dx, u_ab;
        for (int d = 0; d < D; ++d) {
          dx[d] = DX[d][j];
          u_ab[d] = ua[d] - Ul[d][b];
        }
        const real ms = m_v[b];
        drho += staged_fluid(ms) * continuity_term<D>(staged_mass(ms), u_ab, dx * kn.F(std::sqrt(R2[j])));
      }
      ps.acc[a] = Vec<D>::zero();
      ps.drho[a] = drho;
      return;
    }
    const real rho_a = rho_v[a], p_a = p_v[a];
    const real z_a = Solver == RiemannSolverKind::ParshikovMedin ? z_v[a] : real(0);
    real drho = 0, vs = 0, acc0 = 0, acc1 = 0, acc2 = 0;
#pragma omp simd reduction(+ : drho, acc0, acc1, acc2) reduction(max : vs)
    for (std::uint32_t j = 0; j < n; ++j) {
      const std::int32_t b = IDX[j];
      Vec<D> dx, u_ab, uv_ab;
      for (int d = 0; d < D; ++d) {
        dx[d] = DX[d][j];
        u_ab[d] = ua[d] - Ul[d][b];
        uv_ab[d] = Ghost ? ua[d] - UVl[d][b] : u_ab[d];  // Adami no-slip walls: ghost velocity
      }
      const real r2 = R2[j], r = std::sqrt(r2);
      const real F = kn.F(r);
      const Vec<D> gW = dx * F;
      const real ms = m_v[b], m_b = staged_mass(ms), rho_b = rho_v[b], fl_b = staged_fluid(ms), p_b = p_v[b];
      const real ur = dot(u_ab, dx);
      const real dU = riemann_velocity_jump(ur, r, mirror_walls * (real(1) - fl_b));
      const real dP = riemann_pressure_jump(p_a, p_b, hydro, dot(g, dx));
      real p_star, left_minus_star;
      if constexpr (Solver == RiemannSolverKind::ZhangLimited) {
        const real rhobar = real(0.5) * (rho_a + rho_b);
        // Against a free-slip wall the limiter's dissipation is off: the mirrored state of the
        // pair axis holds the tangential motion too, and its dissipation would be a friction
        // on the wall (the dam-break front reached the far wall 19 % late at H/dp = 30).
        const real eta_ab = eta * (fl_b + (real(1) - fl_b) * wall_visc);
        p_star = zhang_star_pressure(p_a, p_b, rhobar, dU, c0, eta_ab);
        left_minus_star = zhang_left_minus_star(dU, dP, rhobar, c0);
      } else {
        const real z_b = z_v[b];
        p_star = parshikov_star_pressure(z_a, z_b, p_a, p_b, dU);
        left_minus_star = parshikov_left_minus_star(z_a, z_b, dU, dP);
      }
      // Repulsive walls take no part in continuity and pressure (their force comes after this pass).
      const real couple = Repulsive ? fl_b : real(1);
      drho += couple * riemann_continuity_term(rho_a, m_b / rho_b, left_minus_star, -F * r);
      real f = couple * riemann_pressure_factor(m_b, p_star, rho_a, rho_b);
      vs = smax(vs, advection_speed_term(h, ur, r2, eta2));
      const real visc_w = fl_b + (real(1) - fl_b) * wall_visc;
      Vec<D> lam = Vec<D>::zero();
      if constexpr (Laminar) {
        lam = uv_ab * (visc_w * laminar_viscosity_factor(m_b, nu, rho_a, rho_b, r2 * F, r2, eta2));
      } else {
        f += visc_w * artificial_viscosity_factor(m_b, alpha, h, c0, rho_a, rho_b, dot(uv_ab, dx), r2, eta2);
      }
      acc0 += gW[0] * f + lam[0];
      acc1 += gW[1] * f + lam[1];
      if constexpr (D == 3) acc2 += gW[2] * f + lam[2];
    }
    Vec<D> acc;
    acc[0] = acc0;
    acc[1] = acc1;
    if constexpr (D == 3) acc[2] = acc2;
    ps.acc[a] = acc + gravity;
    ps.drho[a] = drho;
    PassTally& m = vmax[static_cast<std::size_t>(omp_get_thread_num())];
    m.v = std::max(m.v, vs);
  });
  return reduce_tallies(vmax, counts);
}

}  // namespace

template <int D>
real riemann_rates_pass(const CellList<D>& cells, ParticleSet<D>& ps, const PairStage<D>& st,
                        const WcsphSettings<D>& s, std::vector<NeighborBuffer<D>>& buffers,
                        typename Wcsph<D>::PairCounts& counts) {
  const bool adami = s.walls == WallKind::Adami;
  RiemannConstants k;
  k.h = s.h;
  k.eta2 = s.eta2();
  k.support2 = s.support() * s.support();
  k.c0 = s.eos.c0;
  k.eta = s.riemann_eta;
  k.alpha = s.viscosity == ViscosityKind::Artificial ? s.alpha : real(0);
  k.nu = s.nu * s.laminar_scale;
  k.wall_visc = s.no_slip ? real(1) : real(0);
  k.mirror = adami ? real(1) : real(0);
  k.hydro = s.riemann_hydrostatic_correction ? s.eos.rho0 : real(0);
  const bool laminar = s.viscosity == ViscosityKind::Laminar;
  const bool ghost = adami && s.no_slip;
  // Impedances rho c of the Tait equation, once per particle (Parshikov & Medin only).
  std::vector<real> impedance;
  if (s.riemann_solver == RiemannSolverKind::ParshikovMedin) {
    const std::size_t n = ps.size();
    impedance.resize(n);
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
    for (std::size_t i = 0; i < n; ++i) impedance[i] = st.rho[i] * tait_sound_speed(s.eos, st.rho[i]);
  }
  return with_kernel<D>(s.kernel, s.h, [&](const auto& kern) {
    using K = std::decay_t<decltype(kern)>;
    auto run3 = [&](auto solver, auto lam, auto gh, auto rep) {
      return pass<D, K, decltype(solver)::value, decltype(lam)::value, decltype(gh)::value, decltype(rep)::value>(
          cells, ps, st, kern, k, s.gravity, s.walls == WallKind::Dynamic, impedance.data(), buffers, counts);
    };
    const bool repulsive = s.walls == WallKind::Repulsive;
    auto run = [&](auto solver, auto lam, auto gh) {
      if constexpr (decltype(gh)::value) return run3(solver, lam, gh, std::false_type{});
      else return repulsive ? run3(solver, lam, gh, std::true_type{}) : run3(solver, lam, gh, std::false_type{});
    };
    using T = std::true_type;
    using F = std::false_type;
    using Zh = std::integral_constant<RiemannSolverKind, RiemannSolverKind::ZhangLimited>;
    using PM = std::integral_constant<RiemannSolverKind, RiemannSolverKind::ParshikovMedin>;
    if (s.riemann_solver == RiemannSolverKind::ZhangLimited) {
      if (laminar) return ghost ? run(Zh{}, T{}, T{}) : run(Zh{}, T{}, F{});
      return ghost ? run(Zh{}, F{}, T{}) : run(Zh{}, F{}, F{});
    }
    if (laminar) return ghost ? run(PM{}, T{}, T{}) : run(PM{}, T{}, F{});
    return ghost ? run(PM{}, F{}, T{}) : run(PM{}, F{}, F{});
  });
}

template real riemann_rates_pass<2>(const CellList<2>&, ParticleSet<2>&, const PairStage<2>&, const WcsphSettings<2>&,
                                    std::vector<NeighborBuffer<2>>&, Wcsph<2>::PairCounts&);
template real riemann_rates_pass<3>(const CellList<3>&, ParticleSet<3>&, const PairStage<3>&, const WcsphSettings<3>&,
                                    std::vector<NeighborBuffer<3>>&, Wcsph<3>::PairCounts&);

}  // namespace seiche
