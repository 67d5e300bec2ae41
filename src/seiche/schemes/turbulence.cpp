#include "seiche/schemes/turbulence.hpp"

#include <algorithm>
#include <cmath>

#include "seiche/core/execution.hpp"
#include "seiche/neighbors/neighbor_loop.hpp"
#include "seiche/physics/operators.hpp"
#include "seiche/physics/turbulence.hpp"

namespace seiche {

namespace {

constexpr auto kFluid = static_cast<std::uint8_t>(Kind::Fluid);
constexpr auto kWall = static_cast<std::uint8_t>(Kind::Wall);

// The staged arrays as local pointers (see StageView in wcsph.cpp).
template <int D>
struct TurbView {
  const real* x[D];
  const real* u[D];
  const real* uv[D];  // the velocity the viscous terms see (no-slip Adami walls: the ghost's)
  const real *rho, *mass, *fl;
  explicit TurbView(const PairStage<D>& st) {
    for (int d = 0; d < D; ++d) {
      x[d] = st.x[d].data();
      u[d] = st.u[d].data();
      uv[d] = st.uv[d].empty() ? st.u[d].data() : st.uv[d].data();
    }
    rho = st.rho.data();
    mass = st.mass.data();
    fl = st.fluid.data();
  }
};

// This thread's buffer, filled with the neighbours of particle a within the support.
template <int D>
NeighborBuffer<D>& neighbors_of(const TurbView<D>& v, std::uint32_t a, const NeighborRange<D>* R, int nr, real support2,
                                std::vector<NeighborBuffer<D>>& buffers) {
  NeighborBuffer<D>& nb = buffers[static_cast<std::size_t>(Exec::thread())];
  real xa[D];
  for (int d = 0; d < D; ++d) xa[d] = v.x[d][a];
  collect_neighbors<D>(v.x, xa, R, nr, support2, nb);
  return nb;
}

}  // namespace

template <int D>
real Turbulence<D>::add_stress(const CellList<D>& cells, ParticleSet<D>& ps, const PairStage<D>& st, bool walls_move,
                               std::vector<NeighborBuffer<D>>& buffers) const {
  if (!on()) return 0;
  const std::size_t n = ps.size();
  const bool sps = s_.model == TurbulenceModel::Sps;
  const bool wall_fn = s_.wall_function == WallFunction::Spalding;
  const real support = kernel_support_factor(c_.kernel) * c_.h, support2 = support * support;
  // Walls in the velocity gradient: no-slip walls with their ghost velocity; else the fluid's
  // own neighbours, with the renormalised gradient (first-order consistent in a truncated support).
  const bool walls_in_gradient = c_.no_slip_walls && !wall_fn;
  // Walls in the stress's divergence: where they have a stress (no slip, or the wall function).
  const real wall_w = (c_.no_slip_walls || wall_fn) ? real(1) : real(0);
  const real cs = static_cast<real>(s_.smagorinsky), ci = static_cast<real>(s_.blin), dp = c_.dp;
  const real kappa = static_cast<real>(s_.kappa), a_plus = static_cast<real>(s_.van_driest);
  const real law_b = static_cast<real>(s_.log_law_b);
  const real l_max = std::isfinite(s_.max_length) ? static_cast<real>(s_.max_length) : std::numeric_limits<real>::max();
  const real nu = c_.nu;
  if (ps.eddy_viscosity.size() != n) ps.eddy_viscosity.assign(n, real(0));
  tau_.assign(n, Mat<D>::zero());
  const bool ke = s_.model == TurbulenceModel::KEpsilon;
  const KEpsilonConstants kc;
  if (ke) production_.assign(n, real(0));

  if (!sps) {  // the mixing length's and k-epsilon's wall distance
    if (!walls_built_ || walls_move) set_walls(ps);
    y_.resize(n);
    // A wall particle lies dp/2 behind the wall's surface.
    Exec::for_each_index(n, parallel_min_particles, [&](std::size_t i) {
      y_[i] = ps.acts_as_fluid(i) ? std::max(walls_.distance(ps.pos[i]) - real(0.5) * dp, real(0)) : real(0);
    });
  }
  buffers.resize(std::max(buffers.size(), static_cast<std::size_t>(Exec::max_threads())));
  const TurbView<D> view(st);
  with_kernel<D>(c_.kernel, c_.h, [&](const auto& kern) {
    using K = std::decay_t<decltype(kern)>;
    // (1) velocity gradient, eddy viscosity, stress of the fluid (and of open-boundary buffers).
    for_each_particle(cells, [&](std::uint32_t a, const NeighborRange<D>* R, int nr) {
      const TurbView<D> v = view;
      if (v.fl[a] == real(0)) {
        ps.eddy_viscosity[a] = 0;
        return;
      }
      const K kn = kern;
      NeighborBuffer<D>& nb = neighbors_of<D>(v, a, R, nr, support2, buffers);
      Mat<D> G = Mat<D>::zero(), L = Mat<D>::zero();
      for (std::uint32_t j = 0; j < nb.n; ++j) {
        const std::int32_t b = nb.idx[j];
        if (v.fl[b] == real(0) && !walls_in_gradient) continue;
        Vec<D> dx, u_ba;
        for (int d = 0; d < D; ++d) {
          dx[d] = nb.dx[d][j];
          u_ba[d] = v.uv[d][b] - v.u[d][a];
        }
        const Vec<D> gW = dx * kn.F(std::sqrt(nb.r2[j]));
        const real V = v.mass[b] / v.rho[b];
        velocity_gradient_add<D>(G, V, u_ba, gW);
        if (!walls_in_gradient) correction_matrix_add<D>(L, dx, gW, V);
      }
      if (!walls_in_gradient) {  // G L^-1: exact for a linear field whatever the support's fill
        const Mat<D> Li = correction_matrix_inverse<D>(L);
        Mat<D> GL = Mat<D>::zero();
        for (int i = 0; i < D; ++i)
          for (int j = 0; j < D; ++j)
            for (int k = 0; k < D; ++k) GL.m[i][j] += G.m[i][k] * Li.m[k][j];
        G = GL;
      }
      const Mat<D> S = strain_rate<D>(G);
      const real smag = strain_rate_magnitude<D>(S);
      real nu_t;
      if (sps) {
        nu_t = smagorinsky_viscosity(cs, dp, smag);
      } else if (ke) {
        nu_t = k_epsilon_viscosity(ps.tke[a], ps.epsilon[a], kc.c_mu);
        production_[a] = nu_t * smag * smag;
      } else {
        nu_t = mixing_length_viscosity(kappa, y_[a], smag, nu, a_plus, l_max);
      }
      ps.eddy_viscosity[a] = nu_t;
      tau_[a] = sps_stress<D>(S, nu_t, sps ? ci : real(0), dp, smag);
    });
    // (2) the walls' stress.
    if (wall_fn) {
      // Spalding's law for each fluid neighbour f (its distance to the wall's surface along the
      // wall's normal, its speed along the wall relative to the wall particle), u_tau^2 along
      // its direction of slip, Shepard-averaged: tau/rho = s n^T + n s^T, s = <u_tau^2 t>.
      for_each_particle(cells, [&](std::uint32_t w, const NeighborRange<D>* R, int nr) {
        const TurbView<D> v = view;
        if (ps.kind[w] != kWall) return;
        const K kn = kern;
        NeighborBuffer<D>& nb = neighbors_of<D>(v, w, R, nr, support2, buffers);
        Vec<D> nrm = Vec<D>::zero();
        for (std::uint32_t j = 0; j < nb.n; ++j) {
          const std::int32_t f = nb.idx[j];
          if (v.fl[f] == real(0)) continue;
          const real W = kn.W(std::sqrt(nb.r2[j]));
          for (int d = 0; d < D; ++d) nrm[d] -= nb.dx[d][j] * W;  // dx = x_w - x_f: the fluid lies along -dx
        }
        const real len = norm(nrm);
        if (!(len > real(0))) return;
        nrm = nrm * (real(1) / len);
        Vec<D> sv = Vec<D>::zero();
        real sw = 0;
        for (std::uint32_t j = 0; j < nb.n; ++j) {
          const std::int32_t f = nb.idx[j];
          if (v.fl[f] == real(0)) continue;
          Vec<D> r, du;
          for (int d = 0; d < D; ++d) {
            r[d] = -nb.dx[d][j];
            du[d] = v.u[d][f] - v.u[d][w];
          }
          const real yf = dot(r, nrm) - real(0.5) * dp;
          const Vec<D> ut = du - nrm * dot(du, nrm);
          const real us = norm(ut);
          const real W = kn.W(std::sqrt(nb.r2[j]));
          sw += W;
          if (!(yf > real(0)) || !(us > real(0))) continue;
          const real utau = spalding_friction_velocity(us, yf, nu, kappa, law_b);
          sv += ut * (W * utau * utau / us);
        }
        if (!(sw > real(0))) return;
        sv = sv * (real(1) / sw);
        Mat<D> T;
        for (int r = 0; r < D; ++r)
          for (int c = 0; c < D; ++c) T.m[r][c] = sv[r] * nrm[c] + nrm[r] * sv[c];
        tau_[w] = T;
      });
    } else if (sps && c_.no_slip_walls) {  // the Shepard average of the fluid neighbours' stress
      for_each_particle(cells, [&](std::uint32_t w, const NeighborRange<D>* R, int nr) {
        const TurbView<D> v = view;
        if (ps.kind[w] != kWall) return;
        const K kn = kern;
        NeighborBuffer<D>& nb = neighbors_of<D>(v, w, R, nr, support2, buffers);
        Mat<D> T = Mat<D>::zero();
        real sw = 0;
        for (std::uint32_t j = 0; j < nb.n; ++j) {
          const std::int32_t f = nb.idx[j];
          if (v.fl[f] == real(0)) continue;
          const real W = kn.W(std::sqrt(nb.r2[j]));
          sw += W;
          for (int r = 0; r < D; ++r)
            for (int c = 0; c < D; ++c) T.m[r][c] += W * tau_[static_cast<std::size_t>(f)].m[r][c];
        }
        if (sw > real(0))
          for (int r = 0; r < D; ++r)
            for (int c = 0; c < D; ++c) T.m[r][c] /= sw;
        tau_[w] = T;
      });
    }
    // (3) the stress's divergence, sum_b m_b (T_a/rho_a + T_b/rho_b) . grad_a W_ab, for the fluid.
    for_each_particle(cells, [&](std::uint32_t a, const NeighborRange<D>* R, int nr) {
      const TurbView<D> v = view;
      if (ps.kind[a] != kFluid) return;
      const K kn = kern;
      NeighborBuffer<D>& nb = neighbors_of<D>(v, a, R, nr, support2, buffers);
      const real rho_a = v.rho[a];
      const Mat<D> Ta = tau_[a];
      Vec<D> acc = Vec<D>::zero();
      for (std::uint32_t j = 0; j < nb.n; ++j) {
        const std::int32_t b = nb.idx[j];
        const auto bi = static_cast<std::size_t>(b);
        const real wb = v.fl[b] + (real(1) - v.fl[b]) * wall_w;
        if (wb == real(0) || bi == a) continue;
        Vec<D> dx;
        for (int d = 0; d < D; ++d) dx[d] = nb.dx[d][j];
        const Vec<D> gW = dx * kn.F(std::sqrt(nb.r2[j]));
        if (wall_fn && v.fl[b] == real(0))  // the wall's shear alone, twice: sum over the fluid = tau_w . n A
          acc += sps_pair_acceleration<D>(v.mass[b], tau_[bi], v.rho[b], tau_[bi], v.rho[b], gW);
        else
          acc += sps_pair_acceleration<D>(v.mass[b], Ta, rho_a, tau_[bi], v.rho[b], gW);
      }
      ps.acc[a] += acc;
    });
  });
  return Exec::reduce_max(n, parallel_min_particles, real(0), [&](std::size_t i) { return ps.eddy_viscosity[i]; });
}

template <int D>
void Turbulence<D>::set_walls(const ParticleSet<D>& whole) const {
  std::vector<Vec<D>> w;
  for (std::size_t i = 0; i < whole.size(); ++i)
    if (whole.kind[i] == kWall) w.push_back(whole.pos[i]);
  walls_.build(std::move(w));
  walls_built_ = true;
}

template <int D>
void Turbulence<D>::prepare(ParticleSet<D>& ps) const {
  ps.enable(ps.eddy_viscosity, on());
  ps.enable(ps.tke, transports());
  ps.enable(ps.epsilon, transports());
  if (transports()) {
    std::fill(ps.tke.begin(), ps.tke.end(), static_cast<real>(s_.initial_k));
    std::fill(ps.epsilon.begin(), ps.epsilon.end(), static_cast<real>(s_.initial_epsilon));
  }
}

template <int D>
void Turbulence<D>::advance(const CellList<D>& cells, ParticleSet<D>& ps, double dt) const {
  if (!transports() || production_.size() != ps.size()) return;
  const std::size_t n = ps.size();
  const KEpsilonConstants kc;
  const real support = kernel_support_factor(c_.kernel) * c_.h, support2 = support * support;
  const real eta2 = real(0.01) * c_.h * c_.h, nu = c_.nu, h = static_cast<real>(dt);
  const real kappa = static_cast<real>(s_.kappa), law_b = static_cast<real>(s_.log_law_b), dp = c_.dp;
  // Floors: a millionth of the initial values (k and eps stay positive without them; the
  // floors keep nu_t = C_mu k^2/eps finite where both fall together).
  const real k_floor = static_cast<real>(1e-6 * s_.initial_k), e_floor = static_cast<real>(1e-6 * s_.initial_epsilon);
  std::vector<real> dk(n, real(0)), de(n, real(0));
  const Vec<D>* pos = ps.pos.data();
  for_each_particle(cells, [&](std::uint32_t a, const NeighborRange<D>* R, int nr) {
    if (ps.kind[a] != kFluid) return;
    with_kernel<D>(c_.kernel, c_.h, [&](const auto& kn) {
      const real ak = nu + ps.eddy_viscosity[a] / kc.sigma_k, ae = nu + ps.eddy_viscosity[a] / kc.sigma_eps;
      real sk = 0, se = 0;
      for_each_neighbor<D>(pos[a], R, nr, pos, support2, [&](std::uint32_t b, const Vec<D>&, real r2) {
        if (b == a || ps.kind[b] != kFluid || r2 <= real(0)) return;  // the walls: no flux
        const real f = ps.mass[b] / ps.rho[b] * r2 * kn.F(std::sqrt(r2)) / (r2 + eta2);
        sk += f * (ak + nu + ps.eddy_viscosity[b] / kc.sigma_k) * (ps.tke[a] - ps.tke[b]);
        se += f * (ae + nu + ps.eddy_viscosity[b] / kc.sigma_eps) * (ps.epsilon[a] - ps.epsilon[b]);
      });
      dk[a] = sk;
      de[a] = se;
    });
  });
  Exec::for_each_index(n, parallel_min_particles, [&](std::size_t i) {
    if (ps.kind[i] != kFluid) return;
    k_epsilon_step(ps.tke[i], ps.epsilon[i], production_[i], dk[i], de[i], h, kc, k_floor, e_floor);
  });
  // The wall function: the first layer (within dp of the wall's surface) takes the log layer's
  // k and eps for Spalding's friction velocity of its speed along the nearest wall (at rest).
  if (s_.wall_function != WallFunction::Spalding || walls_.empty()) return;
  Exec::for_each_index(n, parallel_min_particles, [&](std::size_t i) {
    if (ps.kind[i] != kFluid) return;
    const real y = std::max(walls_.distance(ps.pos[i]) - real(0.5) * dp, real(0));
    if (!(y > real(0)) || y >= dp) return;
    Vec<D> nrm = ps.pos[i] - walls_.nearest(ps.pos[i]);
    nrm = nrm * (real(1) / norm(nrm));
    const Vec<D> ut = ps.vel[i] - nrm * dot(ps.vel[i], nrm);
    const real utau = spalding_friction_velocity(norm(ut), y, nu, kappa, law_b);
    if (!(utau > real(0))) return;
    k_epsilon_wall_values(utau, y, kappa, kc.c_mu, ps.tke[i], ps.epsilon[i]);
  });
}

template class Turbulence<2>;
template class Turbulence<3>;

}  // namespace seiche
