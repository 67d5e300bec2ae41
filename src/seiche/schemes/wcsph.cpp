#include "seiche/schemes/wcsph.hpp"


#include <algorithm>
#include <cmath>
#include <type_traits>

#include "seiche/boundaries/wall_adami.hpp"
#include "seiche/core/exact_sum.hpp"
#include "seiche/core/execution.hpp"
#include "seiche/boundaries/wall_guard.hpp"
#include "seiche/boundaries/wall_motion.hpp"
#include "seiche/boundaries/wall_repulsive.hpp"
#include "seiche/neighbors/neighbor_buffer.hpp"
#include "seiche/neighbors/neighbor_loop.hpp"
#include "seiche/physics/continuity.hpp"
#include "seiche/physics/density_filter.hpp"
#include "seiche/physics/operators.hpp"
#include "seiche/physics/pressure_gradient.hpp"
#include "seiche/physics/viscosity_artificial.hpp"
#include "seiche/physics/viscosity_laminar.hpp"
#include "seiche/schemes/pair_stage.hpp"
#include "seiche/schemes/riemann_rates.hpp"
#include "seiche/schemes/wcsph_pair.hpp"

namespace seiche {

namespace {

constexpr auto kFluid = static_cast<std::uint8_t>(Kind::Fluid);
constexpr auto kWall = static_cast<std::uint8_t>(Kind::Wall);

// Summation density, seed eq. (3), for fluid particles over all neighbours. With more than one
// material, rho_a = m_a sum_b W_ab (Hu & Adams 2006, J. Comput. Phys. 213:844): the particle's own
// mass over its volume, so that a heavier neighbour across an interface does not make a light
// particle heavy.
template <int D, class K>
void summation_density_pass(const CellList<D>& cells, ParticleSet<D>& ps, const K& kern,
                            real support2, bool multi) {
  const Vec<D>* pos = ps.pos.data();
  for_each_particle(cells, [&](std::uint32_t a, const NeighborRange<D>* R, int nr) {
    if (ps.kind[a] != kFluid) return;
    real rho = 0;
    if (multi) {
      for_each_neighbor<D>(pos[a], R, nr, pos, support2, [&](std::uint32_t, const Vec<D>&, real r2) {
        rho += kern.W(std::sqrt(r2));
      });
      ps.rho[a] = ps.mass[a] * rho;
      return;
    }
    for_each_neighbor<D>(pos[a], R, nr, pos, support2, [&](std::uint32_t b, const Vec<D>&, real r2) {
      rho += summation_density_term(ps.mass[b], kern.W(std::sqrt(r2)));
    });
    ps.rho[a] = rho;
  });
}

// Fills the stage: positions, velocities, densities, p/rho^2, masses, the fluid flag from the kind;
// pressure (Adami walls), the viscous velocity (Adami no-slip walls), density gradient (Antuono)
// and the material index (more than one material) when the scheme uses them. Wall states and
// gradients are then filled in by their passes.
template <int D>
void fill_stage(PairStage<D>& st, const ParticleSet<D>& ps, bool pressure, bool wall_ghost_velocity, bool gradient,
                bool multi) {
  const std::size_t n = ps.size();
  auto fit = [n](std::vector<real>& v, bool on) {
    if (on) v.resize(n);
    else std::vector<real>().swap(v);
  };
  for (int d = 0; d < D; ++d) {
    fit(st.x[d], true);
    fit(st.u[d], true);
    fit(st.uv[d], wall_ghost_velocity);
    fit(st.g[d], gradient);
  }
  fit(st.rho, true);
  fit(st.pr2, true);
  fit(st.mass, true);
  fit(st.fluid, true);
  fit(st.p, pressure);
  if (multi) st.material.resize(n);
  else std::vector<std::int32_t>().swap(st.material);
  Exec::for_each_index(n, parallel_min_particles, [&](std::size_t i) {
    const bool fl = ps.acts_as_fluid(i);  // buffer particles of open boundaries are fluid to their neighbours
    for (int d = 0; d < D; ++d) {
      st.x[d][i] = ps.pos[i][d];
      st.u[d][i] = ps.vel[i][d];
      if (wall_ghost_velocity) st.uv[d][i] = ps.vel[i][d];
      if (gradient) st.g[d][i] = 0;
    }
    st.rho[i] = ps.rho[i];
    st.pr2[i] = ps.p[i] / (ps.rho[i] * ps.rho[i]);
    st.mass[i] = ps.mass[i];
    st.fluid[i] = fl ? real(1) : real(0);
    if (pressure) st.p[i] = ps.p[i];
    if (multi) st.material[i] = ps.material[i];
  });
}

// Local copies of the stage's array pointers, made inside a parallel loop body: read through
// a closure, GCC re-loads them in every vector lane (gathers with 64-bit addresses).
template <int D>
struct StageView {
  const real* x[D];
  const real* u[D];
  const real* uv[D];
  const real* g[D];
  const real *rho, *pr2, *mass, *fl, *p;
  const std::int32_t* mat;  // nullptr with one material
  explicit StageView(const PairStage<D>& st) {
    for (int d = 0; d < D; ++d) {
      x[d] = st.x[d].data();
      u[d] = st.u[d].data();
      uv[d] = st.uv[d].empty() ? st.u[d].data() : st.uv[d].data();
      g[d] = st.g[d].empty() ? nullptr : st.g[d].data();
    }
    rho = st.rho.data();
    pr2 = st.pr2.data();
    mass = st.mass.data();
    fl = st.fluid.data();
    p = st.p.empty() ? nullptr : st.p.data();
    mat = st.material.empty() ? nullptr : st.material.data();
  }
};

// Adami et al. (2012) wall state from the fluid around each wall particle (boundaries/
// wall_adami.hpp). Writes ps.p, ps.rho and ps.vel_wall of walls, then their stage entries.
template <int D, class K>
void adami_wall_pass(const CellList<D>& cells, ParticleSet<D>& ps, PairStage<D>& st, const K& kern,
                     real support2, const std::vector<Material>& materials, const Vec<D>& gravity,
                     const std::vector<Vec<D>>& group_accel, const Vec<D>* particle_accel, GhostVelocity ghost_kind,
                     real dp, std::vector<NeighborBuffer<D>>& buffers) {
  const StageView<D> view(st);
  for_each_particle(cells, [&](std::uint32_t w, const NeighborRange<D>* R, int nr) {
    const StageView<D> v = view;
    if (ps.kind[w] != kWall) return;
    const K kn = kern;
    NeighborBuffer<D>& nb = buffers[static_cast<std::size_t>(Exec::thread())];
    real xw[D];
    for (int d = 0; d < D; ++d) xw[d] = v.x[d][w];
    collect_neighbors<D>(v.x, xw, R, nr, support2, nb);
    const std::int32_t* IDX = nb.idx.data();
    const real* DX[D];
    for (int d = 0; d < D; ++d) DX[d] = nb.dx[d].data();
    const real* R2 = nb.r2.data();
    real sw = 0, spw = 0, sr0 = 0, sr1 = 0, sr2 = 0, su0 = 0, su1 = 0, su2 = 0, sx0 = 0, sx1 = 0, sx2 = 0;
#pragma omp simd reduction(+ : sw, spw, sr0, sr1, sr2, su0, su1, su2, sx0, sx1, sx2)
    for (std::uint32_t j = 0; j < nb.n; ++j) {
      const std::int32_t f = IDX[j];
      const real W = v.fl[f] * kn.W(std::sqrt(R2[j]));  // fluid neighbours only
      const real rW = v.rho[f] * W;
      sw += W;
      spw += v.p[f] * W;
      sr0 += DX[0][j] * rW;
      sr1 += DX[1][j] * rW;
      su0 += v.u[0][f] * W;
      su1 += v.u[1][f] * W;
      sx0 += DX[0][j] * W;
      sx1 += DX[1][j] * W;
      if constexpr (D == 3) {
        sr2 += DX[2][j] * rW;
        su2 += v.u[2][f] * W;
        sx2 += DX[2][j] * W;
      }
    }
    AdamiSums<D> s;
    s.w = sw;
    s.pw = spw;
    s.rho_r_w[0] = sr0;
    s.rho_r_w[1] = sr1;
    s.u_w[0] = su0;
    s.u_w[1] = su1;
    s.r_w[0] = sx0;
    s.r_w[1] = sx1;
    if constexpr (D == 3) {
      s.rho_r_w[2] = sr2;
      s.u_w[2] = su2;
      s.r_w[2] = sx2;
    }
    // The wall's acceleration: its block's, or its own where a block rotates.
    const real pw = s.pressure(gravity - (particle_accel ? particle_accel[w] : group_accel[ps.group[w]]));
    ps.p[w] = pw;
    ps.rho[w] = materials[ps.material[w]].eos().density(pw);  // the wall's own material's state equation
    real depth = 0;
    if (ghost_kind == GhostVelocity::Extrapolated) {
      const Vec<D> n = s.fluid_direction();
      real ahead = 0;
      for (std::uint32_t j = 0; j < nb.n; ++j) {
        if (ps.kind[IDX[j]] != kWall || ps.group[IDX[j]] != ps.group[w]) continue;
        Vec<D> r;
        for (int d = 0; d < D; ++d) r[d] = -DX[d][j];
        ahead = smax(ahead, wall_ahead(n, r, dp));
      }
      depth = ahead + real(0.5) * dp;
    }
    ps.vel_wall[w] = s.ghost(ghost_kind, ps.vel[w], depth);
  });
  // The stage's wall entries, now that no pass reads them.
  const std::size_t n = ps.size();
  const bool ghost = !st.uv[0].empty();
  Exec::for_each_index(n, parallel_min_particles, [&](std::size_t i) {
    if (ps.kind[i] != kWall) return;
    st.rho[i] = ps.rho[i];
    st.pr2[i] = ps.p[i] / (ps.rho[i] * ps.rho[i]);
    st.p[i] = ps.p[i];
    if (ghost)
      for (int d = 0; d < D; ++d) st.uv[d][i] = ps.vel_wall[i][d];
  });
}

// Renormalised density gradient of Antuono et al. (2012): <grad rho>_a = sum_b (rho_b - rho_a)
// L_a grad_a W_ab V_b, L_a = [sum_b (x_b - x_a) (x) grad_a W_ab V_b]^-1, over fluid neighbours
// (physics/operators.hpp); with more than one material (Multi) over those of a's material only, so
// that the gradient does not see the density jump of an interface. Writes ps.grad_rho, then the
// stage's copy.
template <int D, bool Multi, class K>
void density_gradient_pass(const CellList<D>& cells, ParticleSet<D>& ps, PairStage<D>& st, const K& kern,
                           real support2, std::vector<NeighborBuffer<D>>& buffers) {
  const StageView<D> view(st);
  for_each_particle(cells, [&](std::uint32_t a, const NeighborRange<D>* R, int nr) {
    const StageView<D> v = view;
    if (ps.kind[a] != kFluid) return;
    const std::int32_t mat_a = Multi ? v.mat[a] : 0;
    const K kn = kern;
    NeighborBuffer<D>& nb = buffers[static_cast<std::size_t>(Exec::thread())];
    real xa[D];
    for (int d = 0; d < D; ++d) xa[d] = v.x[d][a];
    collect_neighbors<D>(v.x, xa, R, nr, support2, nb);
    const std::int32_t* IDX = nb.idx.data();
    const real* DX[D];
    for (int d = 0; d < D; ++d) DX[d] = nb.dx[d].data();
    const real* R2 = nb.r2.data();
    const real rho_a = v.rho[a];
    // Sums in scalars for the vector loop: M (D x D, row-major) and g.
    real m00 = 0, m01 = 0, m02 = 0, m10 = 0, m11 = 0, m12 = 0, m20 = 0, m21 = 0, m22 = 0, g0 = 0, g1 = 0, g2 = 0;
#pragma omp simd reduction(+ : m00, m01, m02, m10, m11, m12, m20, m21, m22, g0, g1, g2)
    for (std::uint32_t j = 0; j < nb.n; ++j) {
      const std::int32_t b = IDX[j];
      Vec<D> dx;
      for (int d = 0; d < D; ++d) dx[d] = DX[d][j];
      const Vec<D> gW = dx * kn.F(std::sqrt(R2[j]));
      real V = v.fl[b] * v.mass[b] / v.rho[b];  // fluid neighbours only
      if constexpr (Multi) V *= v.mat[b] == mat_a ? real(1) : real(0);  // of a's material
      Mat<D> M = Mat<D>::zero();
      correction_matrix_add<D>(M, dx, gW, V);
      const Vec<D> g = gradient_difference_term<D>(V, v.rho[b] - rho_a, gW);
      m00 += M.m[0][0];
      m01 += M.m[0][1];
      m10 += M.m[1][0];
      m11 += M.m[1][1];
      g0 += g[0];
      g1 += g[1];
      if constexpr (D == 3) {
        m02 += M.m[0][2];
        m12 += M.m[1][2];
        m20 += M.m[2][0];
        m21 += M.m[2][1];
        m22 += M.m[2][2];
        g2 += g[2];
      }
    }
    Mat<D> M;
    Vec<D> g;
    M.m[0][0] = m00;
    M.m[0][1] = m01;
    M.m[1][0] = m10;
    M.m[1][1] = m11;
    g[0] = g0;
    g[1] = g1;
    if constexpr (D == 3) {
      M.m[0][2] = m02;
      M.m[1][2] = m12;
      M.m[2][0] = m20;
      M.m[2][1] = m21;
      M.m[2][2] = m22;
      g[2] = g2;
    }
    ps.grad_rho[a] = correction_matrix_inverse<D>(M) * g;
  });
  const std::size_t n = ps.size();
  Exec::for_each_index(n, parallel_min_particles, [&](std::size_t i) {
    for (int d = 0; d < D; ++d) st.g[d][i] = ps.kind[i] == kFluid ? ps.grad_rho[i][d] : real(0);
  });
}

// Repulsive walls (boundaries/wall_repulsive.hpp): adds the wall particles' push to the
// acceleration of each fluid particle within their reach.
template <int D>
void repulsive_wall_pass(const CellList<D>& cells, ParticleSet<D>& ps, real support, real k_over_beta) {
  const Vec<D>* pos = ps.pos.data();
  const real support2 = support * support, q_per_r = real(2) / support;
  for_each_particle(cells, [&](std::uint32_t a, const NeighborRange<D>* R, int nr) {
    if (ps.kind[a] != kFluid) return;
    Vec<D> f = Vec<D>::zero();
    for_each_neighbor<D>(pos[a], R, nr, pos, support2, [&](std::uint32_t k, const Vec<D>& dx, real r2) {
      if (ps.kind[k] == kWall && r2 > real(0))
        f += repulsive_wall_acceleration<D>(dx, r2, k_over_beta, q_per_r, ps.mass[a], ps.mass[k]);
    });
    ps.acc[a] += f;
  });
}

// With more than one material: each material's constants, the table of the artificial viscosity's
// alpha_IJ cbar_IJ (nmat x nmat, row-major) and each material's laminar nu (scaled as k.nu).
struct MaterialConstants {
  std::vector<RatesConstants> k;
  std::vector<real> avisc;
  std::vector<real> nu;
};

// What the pair loops read: the stage's arrays and the pass's constants, as local values (read
// through a closure, GCC re-loads them in every vector lane, gathers, instead of hoisting them).
template <int D, class K>
struct RatesView {
  K kn;
  RatesConstants k;
  Vec<D> grav;
  real dbc;  // 1: wall particles take continuity (dynamic boundaries)
  const real* X[D];
  const real* U[D];
  const real* UV[D];
  const real* G[D];
  const real *RHO, *PR2, *M, *FL;
  // More than one material: the staged material index, each material's constants, the table of
  // alpha_IJ cbar_IJ (row-major, nmat x nmat) and each material's laminar nu (scaled as k.nu).
  const std::int32_t* MAT;
  const RatesConstants* KM;
  const real* AVISC;
  const real* NU;
  std::int32_t nmat;
};

// a's sums over the pairs of one neighbour list; with Both, b's shares go to nb.share (then
// added to b by the caller: the loop stays free of scattered read-modify-writes) and the count of
// partners that take rates (fluid, or walls of the dynamic condition) to `takers`.
// (A function of its own with every call in it inlined, `flatten`: the loop vectorises only if
// the pair function and the small vector functions it calls are inlined, and GCC's size limits
// stop short of that in a translation unit with this many variants of the pass.)
template <int D, class K, bool Laminar, bool Antuono, bool Ghost, bool Repulsive, bool AFluid, bool Both, bool Multi>
[[gnu::flatten, gnu::noinline]] void pair_sums(const RatesView<D, K>& view, std::uint32_t a, NeighborBuffer<D>& nb, real& drho_out,
                      Vec<D>& acc_out, real& vs_out, real& takers) {
  const K kn = view.kn;
  const std::int32_t mat_a = Multi ? view.MAT[a] : 0;
  const RatesConstants k = Multi ? view.KM[mat_a] : view.k;
  const Vec<D> grav = view.grav;
  const real dbc = view.dbc;
  const real* U[D];
  const real* UV[D];
  const real* G[D];
  for (int d = 0; d < D; ++d) {
    U[d] = view.U[d];
    UV[d] = view.UV[d];
    G[d] = view.G[d];
  }
  const real* const RHO = view.RHO;
  const real* const PR2 = view.PR2;
  const real* const M = view.M;
  const real* const FL = view.FL;
  const std::int32_t* const MAT = view.MAT;
  const real* const AVISC_a = Multi ? view.AVISC + mat_a * view.nmat : nullptr;  // a's row of the pair table
  const real* const NU = view.NU;
  const real nu_a = Multi && Laminar ? NU[mat_a] : real(0);
  const std::int32_t* IDX = nb.idx.data();
  const real* DX[D];
  real* SH[D + 1];
  for (int d = 0; d < D; ++d) DX[d] = nb.dx[d].data();
  for (int d = 0; d <= D; ++d) SH[d] = nb.share[d].data();
  const real* R2 = nb.r2.data();
  const std::uint32_t n = nb.n;
  real ua[D], uva[D], ga[D];
  for (int d = 0; d < D; ++d) {
    ua[d] = U[d][a];
    uva[d] = UV[d][a];
    ga[d] = Antuono ? G[d][a] : real(0);
  }
  const real rho_a = RHO[a], pr2_a = PR2[a], m_a = M[a];
  real drho = 0, vs = 0, acc0 = 0, acc1 = 0, acc2 = 0, tk = 0;
#pragma omp simd reduction(+ : drho, acc0, acc1, acc2, tk) reduction(max : vs)
  for (std::uint32_t j = 0; j < n; ++j) {
    const std::int32_t b = IDX[j];
    Vec<D> dx, u_ab, uv_ab, uv_ba, g_ab;
#pragma GCC unroll 3
    for (int d = 0; d < D; ++d) {
      const real ub = U[d][b];
      dx[d] = DX[d][j];
      u_ab[d] = ua[d] - ub;
      uv_ab[d] = Ghost ? ua[d] - UV[d][b] : u_ab[d];
      uv_ba[d] = Ghost ? ub - uva[d] : -u_ab[d];
      g_ab[d] = Antuono ? ga[d] + G[d][b] : real(0);
    }
    const real fl_b = FL[b];
    PairCoeffs pc{real(1), real(0), real(0), real(0)};
    if constexpr (Multi) {
      const std::int32_t mb = MAT[b];
      pc.same = mb == mat_a ? real(1) : real(0);
      if constexpr (Laminar) {
        pc.nu_i = nu_a;
        pc.nu_j = NU[mb];
      } else {
        pc.avisc = AVISC_a[mb];
      }
    }
    const PairOut<D> o = wcsph_pair<D, K, Laminar, Antuono, Repulsive, AFluid, Both, Multi>(
        kn, k, pc, grav, dbc, dx, u_ab, uv_ab, uv_ba, g_ab, R2[j], m_a, M[b], fl_b, rho_a, RHO[b], pr2_a, PR2[b]);
    drho += o.dr_a;
    acc0 += o.acc_a[0];
    acc1 += o.acc_a[1];
    if constexpr (D == 3) acc2 += o.acc_a[2];
    vs = smax(vs, o.vs);
    if constexpr (Both) {
      for (int d = 0; d < D; ++d) SH[d][j] = o.acc_b[d];
      SH[D][j] = o.dr_b;
      tk += fl_b + (real(1) - fl_b) * dbc;
    }
  }
  takers += tk;
  drho_out += drho;
  acc_out[0] += acc0;
  acc_out[1] += acc1;
  if constexpr (D == 3) acc_out[2] += acc2;
  vs_out = smax(vs_out, vs);
}

// The fused pair pass: each pair within a tile evaluated once for both particles
// (for_each_particle_half), pairs across tiles by each side for itself. Fluid particles take
// all the terms of wcsph_pair; walls of the dynamic condition their continuity; walls of the
// Adami and repulsive conditions no rates, though their pairs still give the fluid its share.
// With Repulsive walls the continuity and pressure terms are fluid-only (the walls act by their
// force, added after this pass).
template <int D, class K, bool Laminar, bool Antuono, bool Ghost, bool Repulsive, bool Multi, class Counts>
real rates_pass(const CellList<D>& cells, ParticleSet<D>& ps, const PairStage<D>& st, const K& kern,
                const RatesConstants& k, const MaterialConstants& mk, const Vec<D>& gravity, bool dbc_walls,
                bool symmetric, std::vector<NeighborBuffer<D>>& buffers, Counts& counts) {
  RatesView<D, K> view{kern, k, gravity, dbc_walls ? real(1) : real(0), {}, {}, {}, {}, st.rho.data(), st.pr2.data(),
                       st.mass.data(), st.fluid.data(), st.material.empty() ? nullptr : st.material.data(),
                       mk.k.data(), mk.avisc.data(), mk.nu.data(), static_cast<std::int32_t>(mk.k.size())};
  for (int d = 0; d < D; ++d) {
    view.X[d] = st.x[d].data();
    view.U[d] = st.u[d].data();
    view.UV[d] = st.uv[d].empty() ? st.u[d].data() : st.uv[d].data();
    view.G[d] = Antuono ? st.g[d].data() : nullptr;
  }
  const std::size_t np = ps.size();
  const Vec<D> grav = gravity;
  Exec::for_each_index(np, parallel_min_particles, [&](std::size_t i) {
    ps.acc[i] = ps.is_fluid(i) ? grav : Vec<D>::zero();
    ps.drho[i] = 0;
  });
  // Two neighbour lists per thread: the pairs evaluated for both and those for a alone.
  buffers.resize(std::max(buffers.size(), 2 * static_cast<std::size_t>(Exec::max_threads())));
  std::vector<PassTally> tally(static_cast<std::size_t>(Exec::max_threads()));

  for_each_particle_half(cells, symmetric, [&](std::uint32_t a, const NeighborRange<D>* H, int nh,
                                               const NeighborRange<D>* Fr, int nf) {
    const std::size_t t = static_cast<std::size_t>(Exec::thread());
    NeighborBuffer<D>& both = buffers[2 * t];
    NeighborBuffer<D>& own = buffers[2 * t + 1];
    real xa[D];
    for (int d = 0; d < D; ++d) xa[d] = view.X[d][a];
    const bool a_fluid = view.FL[a] != real(0);
    collect_neighbors<D>(view.X, xa, H, nh, k.support2, both);
    // Walls of the Adami and repulsive conditions take no rates: only their pairs with the
    // fluid of their own tile, for the fluid's share.
    const bool own_rates = a_fluid || dbc_walls;
    if (own_rates) collect_neighbors<D>(view.X, xa, Fr, nf, k.support2, own);
    else own.n = own.candidates = 0;
    real drho = 0, vs = 0, takers = 0;
    Vec<D> acc = Vec<D>::zero();
    if (a_fluid) {
      pair_sums<D, K, Laminar, Antuono, Ghost, Repulsive, true, true, Multi>(view, a, both, drho, acc, vs, takers);
      pair_sums<D, K, Laminar, Antuono, Ghost, Repulsive, true, false, Multi>(view, a, own, drho, acc, vs, takers);
    } else {
      pair_sums<D, K, Laminar, Antuono, Ghost, Repulsive, false, true, Multi>(view, a, both, drho, acc, vs, takers);
      if (own_rates)
        pair_sums<D, K, Laminar, Antuono, Ghost, Repulsive, false, false, Multi>(view, a, own, drho, acc, vs, takers);
    }
    // Neighbours of the particles that take rates: a's (in `both` and `own`, and a itself, which
    // is in `own` when nothing is symmetric) and, of each pair in `both`, the partner's.
    const auto partners = static_cast<std::uint32_t>(takers);
    const std::uint32_t self = symmetric ? 1u : 0u;
    if (own_rates) tally[t].count(both.candidates + own.candidates, both.n + own.n + self + partners, both.n + own.n);
    else tally[t].count(both.candidates, partners, both.n, 0);
    // b's shares, added one pair at a time (b lies in a's tile: no other thread writes it).
    const std::int32_t* IDX = both.idx.data();
    for (std::uint32_t j = 0; j < both.n; ++j) {
      const auto b = static_cast<std::size_t>(IDX[j]);
      for (int d = 0; d < D; ++d) ps.acc[b][d] += both.share[d][j];
      ps.drho[b] += both.share[D][j];
    }
    if (own_rates) {
      ps.acc[a] += acc;
      ps.drho[a] += drho;
    }
    tally[t].v = std::max(tally[t].v, vs);
  });
  return reduce_tallies(tally, counts);
}

// The fluid's force on each particle of a floating body (boundaries/floating_body.hpp): for body
// particle b, F_b = -sum_a m_a (du_a/dt due to b) over its fluid neighbours a, from the same pair
// function as the fluid's rates (a's share of the pair a-b, b a wall), so that what the body
// receives is what the fluid lost. Writes force[b] for body particles (zero elsewhere).
template <int D, class K, bool Laminar, bool Antuono, bool Ghost, bool Multi>
void body_force_pass(const CellList<D>& cells, const ParticleSet<D>& ps, const PairStage<D>& st, const K& kern,
                     const RatesConstants& k, const MaterialConstants& mk, const Vec<D>& gravity,
                     const std::vector<char>& take, std::vector<Vec<D>>& force, std::vector<NeighborBuffer<D>>& buffers) {
  const StageView<D> view(st);
  force.assign(ps.size(), Vec<D>::zero());
  const std::int32_t nmat = static_cast<std::int32_t>(mk.k.size());
  for_each_particle(cells, [&](std::uint32_t b, const NeighborRange<D>* R, int nr) {
    if (ps.kind[b] != kWall || ps.group[b] >= take.size() || !take[ps.group[b]]) return;
    const StageView<D> v = view;
    NeighborBuffer<D>& nb = buffers[static_cast<std::size_t>(Exec::thread())];
    real xb[D];
    for (int d = 0; d < D; ++d) xb[d] = v.x[d][b];
    collect_neighbors<D>(v.x, xb, R, nr, k.support2, nb);
    Vec<D> f = Vec<D>::zero();
    for (std::uint32_t j = 0; j < nb.n; ++j) {
      const std::int32_t a = nb.idx[j];
      if (v.fl[a] == real(0)) continue;  // fluid (and open-boundary buffer) neighbours
      Vec<D> dx, u_ab, uv_ab, g_ab;
      for (int d = 0; d < D; ++d) {
        dx[d] = -nb.dx[d][j];  // x_a - x_b
        u_ab[d] = v.u[d][a] - v.u[d][b];
        uv_ab[d] = Ghost ? v.u[d][a] - v.uv[d][b] : u_ab[d];
        g_ab[d] = Antuono ? v.g[d][a] + v.g[d][b] : real(0);
      }
      PairCoeffs pc{real(1), real(0), real(0), real(0)};
      RatesConstants ka = k;
      if constexpr (Multi) {
        const std::int32_t ma = v.mat[a], mb = v.mat[b];
        ka = mk.k[static_cast<std::size_t>(ma)];
        pc.same = ma == mb ? real(1) : real(0);
        pc.avisc = mk.avisc[static_cast<std::size_t>(ma * nmat + mb)];
        pc.nu_i = mk.nu[static_cast<std::size_t>(ma)];
        pc.nu_j = mk.nu[static_cast<std::size_t>(mb)];
      }
      const PairOut<D> o = wcsph_pair<D, K, Laminar, Antuono, false, true, false, Multi>(
          kern, ka, pc, gravity, real(0), dx, u_ab, uv_ab, -uv_ab, g_ab, nb.r2[j], v.mass[a], v.mass[b], real(0), v.rho[a],
          v.rho[b], v.pr2[a], v.pr2[b]);
      f -= o.acc_a * v.mass[a];
    }
    force[b] = f;
  });
}

// The constants of one material's particles in the pair pass.
template <int D>
RatesConstants rates_constants(const WcsphSettings<D>& s, const Material& m) {
  RatesConstants k;
  k.h = s.h;
  k.eta2 = s.eta2();
  k.support2 = s.support() * s.support();
  k.c0 = m.c0;
  k.alpha = s.viscosity == ViscosityKind::Artificial ? m.alpha : real(0);
  k.nu = m.nu * s.laminar_scale;
  k.delta_h_c0 = s.diffusion == DiffusionKind::None ? real(0) : s.delta * s.h * m.c0;
  k.fourtakas = s.diffusion == DiffusionKind::Fourtakas ? real(1) : real(0);
  const real inv_gamma = real(1) / m.gamma;
  k.x_per_gr = m.rho0 / m.eos().B();
  k.c1 = m.rho0 * inv_gamma;
  k.c2 = real(0.5) * m.rho0 * inv_gamma * (inv_gamma - real(1));
  k.wall_visc = s.no_slip ? real(1) : real(0);
  return k;
}

template <int D>
MaterialConstants material_constants(const WcsphSettings<D>& s) {
  MaterialConstants mk;
  for (const auto& m : s.materials) {
    mk.k.push_back(rates_constants(s, m));
    mk.nu.push_back(mk.k.back().nu);
  }
  for (const auto& I : mk.k)
    for (const auto& J : mk.k) mk.avisc.push_back(real(0.5) * (I.alpha + J.alpha) * real(0.5) * (I.c0 + J.c0));
  return mk;
}

template <int D, class K, class Counts>
real rates_pass(const CellList<D>& cells, ParticleSet<D>& ps, PairStage<D>& st, const K& kern,
                const WcsphSettings<D>& s, std::vector<NeighborBuffer<D>>& buffers, Counts& counts) {
  const bool adami = s.walls == WallKind::Adami;
  const bool laminar = s.viscosity == ViscosityKind::Laminar;
  const bool antuono = s.diffusion == DiffusionKind::Antuono;
  const RatesConstants k = rates_constants(s, s.materials[0]);
  const bool multi = s.multi_material();
  const MaterialConstants mk = multi ? material_constants(s) : MaterialConstants{};
  const bool ghost = adami && s.no_slip;
  // The compile-time variants: laminar or artificial viscosity, Antuono's gradient term, the
  // walls: the ghost velocity of no-slip Adami walls, or repulsive walls' fluid-only terms (each
  // removes work from the inner loop), and more than one material (the pair's coefficients).
  auto run = [&](auto lam, auto ant, auto gh, auto rep, auto mul) {
    return rates_pass<D, K, decltype(lam)::value, decltype(ant)::value, decltype(gh)::value, decltype(rep)::value,
                      decltype(mul)::value>(cells, ps, st, kern, k, mk, s.gravity, s.walls == WallKind::Dynamic,
                                            s.symmetric_pairs, buffers, counts);
  };
  using T = std::true_type;
  using F = std::false_type;
  auto materials = [&](auto lam, auto ant, auto gh, auto rep) {
    return multi ? run(lam, ant, gh, rep, T{}) : run(lam, ant, gh, rep, F{});
  };
  auto walls = [&](auto gh, auto rep) {
    if (laminar) return antuono ? materials(T{}, T{}, gh, rep) : materials(T{}, F{}, gh, rep);
    return antuono ? materials(F{}, T{}, gh, rep) : materials(F{}, F{}, gh, rep);
  };
  if (ghost) return walls(T{}, F{});
  return s.walls == WallKind::Repulsive ? walls(F{}, T{}) : walls(F{}, F{});
}

template <int D, class K>
void body_force_pass(const CellList<D>& cells, const ParticleSet<D>& ps, const PairStage<D>& st, const K& kern,
                     const WcsphSettings<D>& s, const std::vector<char>& take, std::vector<Vec<D>>& force,
                     std::vector<NeighborBuffer<D>>& buffers) {
  const bool laminar = s.viscosity == ViscosityKind::Laminar, antuono = s.diffusion == DiffusionKind::Antuono;
  const bool multi = s.multi_material(), ghost = s.walls == WallKind::Adami && s.no_slip;
  const RatesConstants k = rates_constants(s, s.materials[0]);
  const MaterialConstants mk = multi ? material_constants(s) : MaterialConstants{};
  auto run = [&](auto lam, auto ant, auto gh, auto mul) {
    body_force_pass<D, K, decltype(lam)::value, decltype(ant)::value, decltype(gh)::value, decltype(mul)::value>(
        cells, ps, st, kern, k, mk, s.gravity, take, force, buffers);
  };
  using T = std::true_type;
  using F = std::false_type;
  auto g = [&](auto lam, auto ant, auto mul) { ghost ? run(lam, ant, T{}, mul) : run(lam, ant, F{}, mul); };
  auto m = [&](auto lam, auto ant) { multi ? g(lam, ant, T{}) : g(lam, ant, F{}); };
  if (laminar) antuono ? m(T{}, T{}) : m(T{}, F{});
  else antuono ? m(F{}, T{}) : m(F{}, F{});
}

}  // namespace

template <int D>
Wcsph<D>::Wcsph(const WcsphSettings<D>& s, std::vector<Motion<D>> motions)
    : s_(s), motions_(std::move(motions)) {
  s_.laminar_scale = laminar_scale(s_.viscosity_lattice_correction && s_.viscosity == ViscosityKind::Laminar, s_.kernel,
                                    double(s_.h) / double(s_.dp), D);
  TurbulenceContext tc;
  tc.kernel = s_.kernel;
  tc.h = s_.h;
  tc.dp = s_.dp;
  tc.nu = s_.materials[0].nu;
  tc.no_slip_walls = (s_.walls == WallKind::Adami && s_.no_slip) || s_.walls == WallKind::Dynamic;
  turbulence_ = Turbulence<D>(s_.turbulence, tc);
  surface_tension_ = SurfaceTension<D>(s_.surface_tension, static_cast<int>(s_.materials.size()), s_.kernel, s_.h);
  std::vector<real> rho0;
  for (const Material& m : s_.materials) rho0.push_back(m.rho0);
  capillary_dt_ = surface_tension_.time_step(rho0);
}

template <int D>
void Wcsph<D>::prepare(ParticleSet<D>& ps) const {
  ps.enable(ps.vel_wall, s_.walls == WallKind::Adami);
  ps.enable(ps.grad_rho, s_.diffusion == DiffusionKind::Antuono);
  turbulence_.prepare(ps);
}

template <int D>
RatesConstants Wcsph<D>::pair_constants(std::size_t material) const {
  return rates_constants(s_, s_.materials[material]);
}

template <int D>
bool Wcsph<D>::any_moving_wall() const {
  return any_moving(motions_);
}

template <int D>
TimeStepLimits Wcsph<D>::evaluate(const CellList<D>& cells, ParticleSet<D>& ps, double t) const {
  const real support2 = s_.support() * s_.support();
  const std::size_t n = ps.size();
  const bool multi = s_.multi_material();
  return with_kernel<D>(s_.kernel, s_.h, [&](const auto& kern) {
    if (s_.density == DensityKind::Summation) {
      ScopedTimer timer(slot(&StageTimes::pairs));
      summation_density_pass(cells, ps, kern, support2, multi);
    }
    const bool adami = s_.walls == WallKind::Adami;
    const bool riemann = s_.pairs == PairModel::Riemann;
    const std::vector<Material>& mats = s_.materials;
    const bool antuono = s_.diffusion == DiffusionKind::Antuono && !riemann;
    {
      ScopedTimer timer(slot(&StageTimes::integration));
      Exec::for_each_index(n, parallel_min_particles, [&](std::size_t i) {
        if (ps.is_fluid(i) || !adami) ps.p[i] = mats[ps.material[i]].eos().pressure(ps.rho[i]);  // its material's
      });
    }
    if (open_) {
      ScopedTimer timer(slot(&StageTimes::boundary));
      open_->impose(cells, ps, t);
    }
    buffers_.resize(std::max(buffers_.size(), static_cast<std::size_t>(Exec::max_threads())));
    {
      ScopedTimer timer(slot(&StageTimes::pairs));
      fill_stage(stage_, ps, adami || riemann, adami && s_.no_slip, antuono, multi);
    }
    halo(HaloPoint::Staged);
    if (adami) {
      ScopedTimer timer(slot(&StageTimes::boundary));
      group_accel_.assign(std::max<std::size_t>(motions_.size(), 1), Vec<D>::zero());
      for (std::size_t g = 0; g < motions_.size(); ++g)
        group_accel_[g] = motions_[g].acceleration(t).template cast<real>();
      if (bodies_)  // a floating body's: its acceleration at the last advance
        for (std::size_t b = 0; b < bodies_->size(); ++b)
          for (int d = 0; d < D; ++d) group_accel_[bodies_->body(b).group][d] = static_cast<real>(bodies_->body(b).accel[d]);
      const bool turning = std::any_of(motions_.begin(), motions_.end(), [](const Motion<D>& m) { return m.rotates(); });
      if (turning) {  // each wall particle of a rotating block: a + alpha x r + w x (w x r), r from the turning point
        wall_accel_.resize(n);
        std::vector<Vec<D, double>> centre(motions_.size());
        std::vector<std::array<double, 3>> w(motions_.size()), alpha(motions_.size());
        for (std::size_t g = 0; g < motions_.size(); ++g) {
          centre[g] = motions_[g].center_at(t);
          w[g] = motions_[g].omega(t);
          alpha[g] = motions_[g].alpha(t);
        }
        Exec::for_each_index(n, parallel_min_particles, [&](std::size_t i) {
          const std::uint16_t g = ps.group[i];
          wall_accel_[i] = g < group_accel_.size() ? group_accel_[g] : Vec<D>::zero();
          if (ps.kind[i] != kWall || g >= motions_.size() || !motions_[g].rotates()) return;
          std::array<double, 3> r{0, 0, 0};
          for (int d = 0; d < D; ++d) r[d] = double(ps.pos[i][d]) - centre[g][d];
          const auto ar = Motion<D>::cross(alpha[g], r), wwr = Motion<D>::cross(w[g], Motion<D>::cross(w[g], r));
          for (int d = 0; d < D; ++d) wall_accel_[i][d] += static_cast<real>(ar[d] + wwr[d]);
        });
      }
      adami_wall_pass(cells, ps, stage_, kern, support2, mats, s_.gravity, group_accel_, turning ? wall_accel_.data() : nullptr,
                      s_.ghost_velocity, s_.dp, buffers_);
      halo(HaloPoint::WallState);
    }
    ScopedTimer timer(slot(&StageTimes::pairs));
    if (antuono) {
      if (multi) density_gradient_pass<D, true>(cells, ps, stage_, kern, support2, buffers_);
      else density_gradient_pass<D, false>(cells, ps, stage_, kern, support2, buffers_);
      halo(HaloPoint::DensityGradient);
    }

    TimeStepLimits lim;
    lim.max_visc_speed = riemann ? riemann_rates_pass(cells, ps, stage_, s_, buffers_, counts_)
                                 : rates_pass(cells, ps, stage_, kern, s_, buffers_, counts_);
    if (turbulence_.on())
      lim.max_eddy_viscosity =
          turbulence_.add_stress(cells, ps, stage_, any_moving_wall() || (bodies_ && !bodies_->empty()), buffers_);
    if (surface_tension_.on()) surface_tension_.add_force(cells, ps, stage_, buffers_);
    const bool floating = bodies_ && !bodies_->empty();
    if (floating || !reported_.empty()) {
      ScopedTimer body_timer(slot(&StageTimes::boundary));
      const std::size_t groups = std::max(reported_.size(), motions_.size());
      take_.assign(groups, 0);
      for (std::size_t g = 0; g < groups; ++g)
        take_[g] = (g < reported_.size() && reported_[g]) || (floating && bodies_->body_of(static_cast<std::uint16_t>(g)) >= 0);
      body_force_pass(cells, ps, stage_, kern, s_, take_, body_force_, buffers_);
      if (floating) bodies_->gather_forces(ps, body_force_);
      if (!reported_.empty()) sum_block_loads(ps, t);
    }
    if (s_.walls == WallKind::Repulsive) {
      ScopedTimer wall_timer(slot(&StageTimes::boundary));
      repulsive_wall_pass(cells, ps, s_.support(), s_.repulsion_k / s_.repulsion_beta);
    }
    if (s_.guard_strength > 0) {
      ScopedTimer wall_timer(slot(&StageTimes::boundary));
      wall_guard_pass(cells, ps, s_.guard_strength, static_cast<real>(kGuardRadius) * s_.dp,
                      [&](std::uint32_t a, const Vec<D>& f) { ps.acc[a] += f; });
    }
    const real amax2 = Exec::reduce_max(n, parallel_min_particles, real(0),
                                        [&](std::size_t i) { return ps.is_fluid(i) ? norm2(ps.acc[i]) : real(0); });
    lim.max_accel = std::sqrt(amax2);
    return lim;
  });
}

template <int D>
void Wcsph<D>::density_filter(const CellList<D>& cells, ParticleSet<D>& ps) const {
  ScopedTimer timer(slot(&StageTimes::pairs));
  const real support2 = s_.support() * s_.support();
  std::vector<real> out(ps.rho);
  with_kernel<D>(s_.kernel, s_.h, [&](const auto& kern) {
    const Vec<D>* pos = ps.pos.data();
    for_each_particle(cells, [&](std::uint32_t a, const NeighborRange<D>* R, int nr) {
      if (ps.kind[a] != kFluid) return;
      ShepardSums sums;
      const std::uint8_t mat = ps.material[a];
      for_each_neighbor<D>(pos[a], R, nr, pos, support2, [&](std::uint32_t b, const Vec<D>&, real r2) {
        // Fluid of a's material: a filter across an interface would mix the two densities.
        if (ps.kind[b] == kFluid && ps.material[b] == mat) sums.add(ps.mass[b], ps.rho[b], kern.W(std::sqrt(r2)));
      });
      out[a] = sums.density(ps.rho[a]);
    });
  });
  ps.rho.swap(out);
}

// The loads of the reported blocks from the per-particle forces of the body pass: the force, and
// the moment about the block's reference point (the rotation's centre at t, a floating body's
// centre of mass, else the centroid of the block's wall particles).
template <int D>
void Wcsph<D>::sum_block_loads(const ParticleSet<D>& ps, double t) const {
  const std::size_t groups = reported_.size();
  loads_.assign(groups, BlockLoad{});
  std::vector<char> fixed_point(groups, 0);
  for (std::size_t g = 0; g < groups; ++g) {
    if (!reported_[g]) continue;
    if (g < motions_.size() && motions_[g].rotates()) {
      const auto c = motions_[g].center_at(t);
      for (int d = 0; d < D; ++d) loads_[g].point[d] = c[d];
      fixed_point[g] = 1;
    } else if (bodies_ && bodies_->body_of(static_cast<std::uint16_t>(g)) >= 0) {
      const BodyState& b = bodies_->body(static_cast<std::size_t>(bodies_->body_of(static_cast<std::uint16_t>(g))));
      for (int d = 0; d < D; ++d) loads_[g].point[d] = b.c[d];
      fixed_point[g] = 1;
    }
  }
  // Exact sums (core/exact_sum.hpp): the same loads whatever the particles' order, and over the
  // ranks of a distributed run (each its own particles, the sums added by the sum hook).
  std::vector<ExactSum> point(groups * D), count(groups);
  auto own = [&](std::size_t i) { return !owner_ || (*owner_)[i] == 0; };
  for (std::size_t i = 0; i < ps.size(); ++i) {  // centroids
    const std::uint16_t g = ps.group[i];
    if (ps.kind[i] != kWall || g >= groups || !reported_[g] || fixed_point[g] || !own(i)) continue;
    for (int d = 0; d < D; ++d) point[g * D + std::size_t(d)].add(double(ps.pos[i][d]));
    count[g].add(1.0);
  }
  if (sum_hook_) {
    sum_hook_(point);
    sum_hook_(count);
  }
  for (std::size_t g = 0; g < groups; ++g) {
    const double c = count[g].value();
    if (c > 0)
      for (int d = 0; d < D; ++d) loads_[g].point[d] = point[g * D + std::size_t(d)].value() / c;
  }
  std::vector<ExactSum> sums(groups * 6);  // force, then moment, three components each
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const std::uint16_t g = ps.group[i];
    if (ps.kind[i] != kWall || g >= groups || !reported_[g] || !own(i)) continue;
    double r[3] = {0, 0, 0}, f[3] = {0, 0, 0};
    for (int d = 0; d < D; ++d) {
      r[d] = double(ps.pos[i][d]) - loads_[g].point[d];
      f[d] = double(body_force_[i][d]);
      sums[6 * g + std::size_t(d)].add(f[d]);
    }
    sums[6 * g + 3].add(r[1] * f[2] - r[2] * f[1]);
    sums[6 * g + 4].add(r[2] * f[0] - r[0] * f[2]);
    sums[6 * g + 5].add(r[0] * f[1] - r[1] * f[0]);
  }
  if (sum_hook_) sum_hook_(sums);
  for (std::size_t g = 0; g < groups; ++g)
    for (int k = 0; k < 3; ++k) {
      loads_[g].force[k] = sums[6 * g + std::size_t(k)].value();
      loads_[g].moment[k] = sums[6 * g + 3 + std::size_t(k)].value();
    }
}

template <int D>
void Wcsph<D>::move_walls(ParticleSet<D>& ps, double t0, double t1) const {
  const bool bodies = bodies_ && !bodies_->empty();
  if (!any_moving_wall() && !bodies) return;
  ScopedTimer timer(slot(&StageTimes::boundary));
  move_wall_blocks(motions_, ps, t0, t1);
  if (bodies) bodies_->move(ps, t1 - t0);
}

template class Wcsph<2>;
template class Wcsph<3>;

}  // namespace seiche
