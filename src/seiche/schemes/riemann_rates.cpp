#include "seiche/schemes/riemann_rates.hpp"


#include <algorithm>
#include <cmath>
#include <type_traits>

#include "seiche/core/execution.hpp"
#include "seiche/neighbors/neighbor_loop.hpp"
#include "seiche/physics/continuity.hpp"
#include "seiche/physics/riemann.hpp"
#include "seiche/physics/time_step.hpp"
#include "seiche/schemes/pair_stage.hpp"
#include "seiche/schemes/riemann_pair.hpp"
#include "seiche/schemes/wcsph_pair.hpp"
#include "seiche/physics/viscosity_artificial.hpp"
#include "seiche/physics/viscosity_laminar.hpp"

namespace seiche {

namespace {

// With more than one material, the pair's coefficients from the two materials' rows (nmat x nmat
// tables, row-major) and each material's sound speed: the impedances rho c0 of the two sides.
struct RiemannMaterials {
  std::vector<real> c0;     // per material
  std::vector<real> avisc;  // (alpha_I + alpha_J)/2 (c_I + c_J)/2, artificial viscosity on top
  std::vector<real> nu;     // per material, laminar (scaled as RiemannConstants::nu)
  std::vector<real> hydro;  // (rho0_I + rho0_J)/2 with the hydrostatic correction, else 0
  std::vector<real> jump;   // the pressure jump's weight in U*: 1 if I = J, else 0
  std::int32_t n = 0;
};

// One pass over the neighbour pairs. For each particle the neighbours within the support are
// collected into a dense list and the pair loop has no branches: the wall flag of b selects
// the mirrored state, terms that are off have zero coefficients. Multi: more than one material,
// each side of the Riemann problem with its own impedance (riemann.hpp, zhang_two_material_*).
template <int D, class K, RiemannSolverKind Solver, bool Laminar, bool Ghost, bool Repulsive, bool Multi>
real pass(const CellList<D>& cells, ParticleSet<D>& ps, const PairStage<D>& st, const K& kern,
          const RiemannConstants& k, const RiemannMaterials& rm, const Vec<D>& gravity, bool dbc_walls,
          const real* impedance, std::vector<NeighborBuffer<D>>& buffers, typename Wcsph<D>::PairCounts& counts) {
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
  const real* M = st.mass.data();
  const real* FL = st.fluid.data();
  const std::int32_t* MAT = st.material.empty() ? nullptr : st.material.data();
  buffers.resize(std::max(buffers.size(), static_cast<std::size_t>(Exec::max_threads())));
  std::vector<PassTally> vmax(buffers.size());

  for_each_particle(cells, [&](std::uint32_t a, const NeighborRange<D>* R, int nr) {
    // Loop constants as locals (read through the closure, GCC re-loads them in every lane).
    const K kn = kern;
    const RiemannConstants kc = k;
    const real c0 = k.c0, nu = k.nu, hydro = k.hydro;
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
    const real* const fl_v = FL;
    const real* const z_v = impedance;
    const std::int32_t* const mat_v = MAT;
    NeighborBuffer<D>& nb = buffers[static_cast<std::size_t>(Exec::thread())];
    real xa[D], ua[D];
    for (int d = 0; d < D; ++d) {
      xa[d] = Xl[d][a];
      ua[d] = Ul[d][a];
    }
    const bool a_fluid = fl_v[a] != real(0);
    if (!a_fluid && !dbc_walls) {  // walls of the Adami and repulsive conditions take no rates
      ps.acc[a] = Vec<D>::zero();
      ps.drho[a] = 0;
      return;
    }
    collect_neighbors<D>(Xl, xa, R, nr, k.support2, nb);
    vmax[static_cast<std::size_t>(Exec::thread())].count(nb.candidates, nb.n, nb.n);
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
        const Vec<D> gW = dx * kn.F(std::sqrt(R2[j]));
        drho += fl_v[b] * pair_continuity<D, Multi>(m_v[b], rho_v[a], rho_v[b], u_ab, gW);
      }
      ps.acc[a] = Vec<D>::zero();
      ps.drho[a] = drho;
      return;
    }
    const real rho_a = rho_v[a], p_a = p_v[a];
    const real z_a = Solver == RiemannSolverKind::ParshikovMedin ? z_v[a] : real(0);
    const std::int32_t mat_a = Multi ? mat_v[a] : 0;
    const real c_a = Multi ? rm.c0[static_cast<std::size_t>(mat_a)] : c0;
    const real* const c_m = rm.c0.data();
    const real* const nu_m = rm.nu.data();
    const real nu_a = Multi && Laminar ? nu_m[mat_a] : nu;
    const real* const avisc_a = Multi ? rm.avisc.data() + mat_a * rm.n : nullptr;  // a's rows of the pair tables
    const real* const hydro_a = Multi ? rm.hydro.data() + mat_a * rm.n : nullptr;
    const real* const jump_a = Multi ? rm.jump.data() + mat_a * rm.n : nullptr;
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
      const real fl_b = fl_v[b];
      RiemannPairCoeffs pc{c0, c0, real(0), hydro, nu, nu, real(1)};
      if constexpr (Multi) {
        const std::int32_t mat_b = mat_v[b];
        pc.c_a = c_a;
        pc.c_b = c_m[mat_b];
        pc.hydro = hydro_a[mat_b];
        pc.jump = jump_a[mat_b];
        pc.nu_a = nu_a;
        if constexpr (Laminar) pc.nu_b = nu_m[mat_b];
        else pc.avisc = avisc_a[mat_b];
      }
      const RiemannPairOut<D> o = riemann_pair<D, K, Solver, Laminar, Repulsive, Multi>(
          kn, kc, pc, g, dx, u_ab, uv_ab, R2[j], m_v[b], fl_b, rho_a, rho_v[b], p_a, p_v[b], z_a,
          Solver == RiemannSolverKind::ParshikovMedin ? z_v[b] : real(0));
      drho += o.dr;
      vs = smax(vs, o.vs);
      acc0 += o.acc[0];
      acc1 += o.acc[1];
      if constexpr (D == 3) acc2 += o.acc[2];
    }
    Vec<D> acc;
    acc[0] = acc0;
    acc[1] = acc1;
    if constexpr (D == 3) acc[2] = acc2;
    ps.acc[a] = acc + gravity;
    ps.drho[a] = drho;
    PassTally& m = vmax[static_cast<std::size_t>(Exec::thread())];
    m.v = std::max(m.v, vs);
  });
  return reduce_tallies(vmax, counts);
}

}  // namespace

template <int D>
RiemannConstants riemann_constants(const WcsphSettings<D>& s) {
  RiemannConstants k;
  k.h = s.h;
  k.eta2 = s.eta2();
  k.support2 = s.support() * s.support();
  k.c0 = s.materials[0].c0;
  k.eta = s.riemann_eta;
  k.alpha = s.viscosity == ViscosityKind::Artificial ? s.materials[0].alpha : real(0);
  k.nu = s.materials[0].nu * s.laminar_scale;
  k.wall_visc = s.no_slip ? real(1) : real(0);
  k.mirror = s.walls == WallKind::Adami ? real(1) : real(0);
  k.hydro = s.riemann_hydrostatic_correction ? s.materials[0].rho0 : real(0);
  return k;
}

template <int D>
real riemann_rates_pass(const CellList<D>& cells, ParticleSet<D>& ps, const PairStage<D>& st,
                        const WcsphSettings<D>& s, std::vector<NeighborBuffer<D>>& buffers,
                        typename Wcsph<D>::PairCounts& counts) {
  const bool adami = s.walls == WallKind::Adami;
  const RiemannConstants k = riemann_constants(s);
  const bool laminar = s.viscosity == ViscosityKind::Laminar;
  const bool ghost = adami && s.no_slip;
  const bool multi = s.multi_material();
  RiemannMaterials rm;
  if (multi) {
    rm.n = static_cast<std::int32_t>(s.materials.size());
    for (const Material& I : s.materials) {
      rm.c0.push_back(I.c0);
      rm.nu.push_back(I.nu * s.laminar_scale);
      for (const Material& J : s.materials) {
        rm.avisc.push_back(s.viscosity == ViscosityKind::Artificial
                               ? real(0.5) * (I.alpha + J.alpha) * real(0.5) * (I.c0 + J.c0) : real(0));
        rm.hydro.push_back(s.riemann_hydrostatic_correction ? real(0.5) * (I.rho0 + J.rho0) : real(0));
        rm.jump.push_back(&I == &J ? real(1) : real(0));
      }
    }
  }
  // Impedances rho c of the Tait equation of each particle's material, once per particle
  // (Parshikov & Medin only).
  std::vector<real> impedance;
  if (s.riemann_solver == RiemannSolverKind::ParshikovMedin) {
    const std::size_t n = ps.size();
    impedance.resize(n);
    const std::vector<Material>& mats = s.materials;
    Exec::for_each_index(n, parallel_min_particles, [&](std::size_t i) {
      impedance[i] = st.rho[i] * tait_sound_speed(mats[ps.material[i]].eos(), st.rho[i]);
    });
  }
  return with_kernel<D>(s.kernel, s.h, [&](const auto& kern) {
    using K = std::decay_t<decltype(kern)>;
    auto run4 = [&](auto solver, auto lam, auto gh, auto rep, auto mul) {
      return pass<D, K, decltype(solver)::value, decltype(lam)::value, decltype(gh)::value, decltype(rep)::value,
                  decltype(mul)::value>(cells, ps, st, kern, k, rm, s.gravity, s.walls == WallKind::Dynamic,
                                        impedance.data(), buffers, counts);
    };
    auto run3 = [&](auto solver, auto lam, auto gh, auto rep) {
      return multi ? run4(solver, lam, gh, rep, std::true_type{}) : run4(solver, lam, gh, rep, std::false_type{});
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

template RiemannConstants riemann_constants<2>(const WcsphSettings<2>&);
template RiemannConstants riemann_constants<3>(const WcsphSettings<3>&);
template real riemann_rates_pass<2>(const CellList<2>&, ParticleSet<2>&, const PairStage<2>&, const WcsphSettings<2>&,
                                    std::vector<NeighborBuffer<2>>&, Wcsph<2>::PairCounts&);
template real riemann_rates_pass<3>(const CellList<3>&, ParticleSet<3>&, const PairStage<3>&, const WcsphSettings<3>&,
                                    std::vector<NeighborBuffer<3>>&, Wcsph<3>::PairCounts&);

}  // namespace seiche
