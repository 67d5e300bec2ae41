#include "seiche/schemes/isph.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "seiche/boundaries/wall_adami.hpp"
#include "seiche/boundaries/wall_guard.hpp"
#include "seiche/boundaries/wall_motion.hpp"
#include "seiche/core/error.hpp"
#include "seiche/neighbors/neighbor_loop.hpp"
#include "seiche/physics/operators.hpp"
#include "seiche/physics/ppe.hpp"
#include "seiche/physics/pressure_gradient.hpp"
#include "seiche/physics/viscosity_artificial.hpp"
#include "seiche/physics/viscosity_laminar.hpp"
#include "seiche/schemes/isph_pressure.hpp"

namespace seiche {

namespace {

// Adami et al. (2012) sums of a wall particle over its fluid neighbours.
template <int D, class K>
AdamiSums<D> adami_sums(const ParticleSet<D>& ps, const K& kern, real support2, std::uint32_t w,
                        const NeighborRange<D>* R, int nr) {
  AdamiSums<D> s;
  for_each_neighbor<D>(ps.pos[w], R, nr, ps.pos.data(), support2, [&](std::uint32_t f, const Vec<D>& dx, real r2) {
    if (ps.is_fluid(f)) s.add(kern.W(std::sqrt(r2)), ps.p[f], ps.rho[f], dx, ps.vel[f]);
  });
  return s;
}

// Ghost velocity of a no-slip wall particle (boundaries/wall_adami.hpp).
template <int D, class K>
Vec<D> adami_ghost_velocity(const ParticleSet<D>& ps, const K& kern, real support2, std::uint32_t w,
                            const NeighborRange<D>* R, int nr, GhostVelocity kind, real dp) {
  const AdamiSums<D> s = adami_sums(ps, kern, support2, w, R, nr);
  real depth = 0;
  if (kind == GhostVelocity::Extrapolated) {
    const Vec<D> n = s.fluid_direction();
    real ahead = 0;
    for_each_neighbor<D>(ps.pos[w], R, nr, ps.pos.data(), support2, [&](std::uint32_t j, const Vec<D>& dx, real) {
      if (!ps.is_fluid(j) && ps.group[j] == ps.group[w]) ahead = smax(ahead, wall_ahead(n, -dx, dp));
    });
    depth = ahead + real(0.5) * dp;
  }
  return s.ghost(kind, ps.vel[w], depth);
}

template <int D>
PpeRowSettings ppe_row_settings(const IsphSettings<D>& s, double full_sum, double dt) {
  PpeRowSettings r;
  r.support2 = s.support() * s.support();
  r.eta2 = s.eta2();
  r.consistent = s.laplacian == PpeLaplacian::Consistent;
  r.air = s.surface == PpeSurface::MissingVolume;
  r.full_sum = full_sum;
  r.dt = dt;
  return r;
}

}  // namespace

template <int D>
IsphPressureBuffers<D>::IsphPressureBuffers() : p_(std::make_unique<IsphPressureWork<D>>()) {}
template <int D>
IsphPressureBuffers<D>::IsphPressureBuffers(const IsphPressureBuffers&) : IsphPressureBuffers() {}
template <int D>
IsphPressureBuffers<D>& IsphPressureBuffers<D>::operator=(const IsphPressureBuffers&) {
  return *this;  // each keeps its own
}
template <int D>
IsphPressureBuffers<D>::~IsphPressureBuffers() = default;

template <int D>
Isph<D>::Isph(const IsphSettings<D>& s, std::vector<Motion<D>> motions)
    : s_(s), retries_(retry_settings(s.solver)), motions_(std::move(motions)) {
  s_.laminar_scale = laminar_scale(s_.viscosity_lattice_correction && s_.viscosity == ViscosityKind::Laminar, s_.kernel,
                                    double(s_.h) / double(s_.dp), D);
  with_kernel<D>(s_.kernel, s_.h, [&](const auto& kern) {
    full_sum_ = ppe_full_lattice_sum<D>(kern, double(s_.dp), double(s_.support()), double(s_.rho0), double(s_.eta2()));
  });
}

template <int D>
void Isph<D>::prepare(ParticleSet<D>& ps) const {
  const real vol = static_cast<real>(std::pow(double(s_.dp), D));
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ps.rho[i] = s_.rho0;
    if (ps.is_fluid(i)) ps.mass[i] = s_.rho0 * vol;
  }
  ps.enable(ps.vel_wall, s_.viscosity != ViscosityKind::None && s_.no_slip);
  ps.enable(ps.free_surface, true);
  ps.enable(ps.pos_old, true);
  ps.enable(ps.vel_old, true);
}

template <int D>
bool Isph<D>::held(std::size_t i) const {
  return !ranks_ || !ranks_->halo()[i];
}

template <int D>
bool Isph<D>::any_moving_wall() const {
  return any_moving(motions_);
}

template <int D>
void Isph<D>::move_walls(ParticleSet<D>& ps, double t0, double t1) const {
  if (!any_moving_wall()) return;
  ScopedTimer timer(slot(&StageTimes::boundary));
  move_wall_blocks(motions_, ps, t0, t1);
}

template <int D>
TimeStepLimits Isph<D>::evaluate(const CellList<D>& cells, ParticleSet<D>& ps, double t) const {
  const real support2 = s_.support() * s_.support();
  with_kernel<D>(s_.kernel, s_.h, [&](const auto& kern) {
    ScopedTimer timer(slot(&StageTimes::boundary));
    std::vector<real> pw(ps.size(), real(0));
    for_each_particle(cells, [&](std::uint32_t w, const NeighborRange<D>* R, int nr) {
      if (ps.is_fluid(w)) return;
      const AdamiSums<D> sums = adami_sums(ps, kern, support2, w, R, nr);
      pw[w] = sums.pressure(s_.gravity - group_acceleration(motions_, ps.group[w], t));
    });
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (!ps.is_fluid(i)) ps.p[i] = pw[i];
  });
  {
    ScopedTimer timer(slot(&StageTimes::pairs));
    detect_free_surface(cells, ps, s_.kernel, s_.h, s_.free_surface, ps.free_surface, surface_indicator_);
  }
  TimeStepLimits lim;
  lim.max_accel = norm(s_.gravity);
  return lim;
}

template <int D>
double Isph<D>::time_step(const ParticleSet<D>& ps, const TimeStepLimits& lim, double cfl) const {
  real umax2 = 0;
  const std::size_t n = ps.size();
#pragma omp parallel for schedule(static) reduction(max : umax2) if (n >= parallel_min_particles)
  for (std::size_t i = 0; i < n; ++i)
    if (held(i)) umax2 = std::max(umax2, norm2(ps.vel[i]));  // moving walls too
  if (ranks_) umax2 = static_cast<real>(ranks_->max(double(umax2)));
  const double h = s_.h, umax = std::sqrt(double(umax2));
  double dt = std::numeric_limits<double>::infinity();
  if (umax > 0) dt = cfl * h / umax;                                     // advection
  // Body force: the last step's accelerations, and gravity, which a still tank balances.
  const double amax = std::fmax(double(lim.max_accel), double(norm(s_.gravity)));
  if (amax > 0) dt = std::fmin(dt, cfl * std::sqrt(h / amax));
  if (s_.viscosity == ViscosityKind::Laminar && s_.nu > 0) dt = std::fmin(dt, 0.125 * h * h / s_.nu);  // viscosity
  if (s_.viscosity == ViscosityKind::Artificial && s_.alpha > 0 && s_.c0 > 0)  // its laminar equivalent
    dt = std::fmin(dt, 0.125 * h * h / (double(s_.alpha) * s_.c0 * h / (2.0 * (D + 2))));
  if (!std::isfinite(dt) && s_.c0 > 0) dt = cfl * h / s_.c0;  // nothing moves and no force acts
  return dt;
}

// Assembles the pressure system at the present positions r* and solves it into ps.p, in the parts
// of schemes/isph_pressure.hpp: a row per particle (fluid_row, surface_row, wall_row), the rows'
// edits, the compressed matrix, the solve with its retries. Their buffers are the scheme's
// (work_), reused from step to step.
template <int D>
void Isph<D>::solve_pressure(const CellList<D>& cells, ParticleSet<D>& ps, double t, double dt,
                             std::uint64_t step) const {
  IsphPressureWork<D>& w = *work_;
  w.resize(ps.size(), omp_get_max_threads());
  wall_predicted_velocities(ps, motions_, s_.gravity, t, dt, w.wall_ustar);
  {
    ScopedTimer timer(slot(&StageTimes::pairs));
    size_rows(cells, ps, s_.support() * s_.support(), w.rows);
    with_kernel<D>(s_.kernel, s_.h, [&](const auto& kern) {
      assemble_rows(cells, ps, kern, ppe_row_settings(s_, full_sum_, dt), motions_, s_.gravity, t, w);
    });
  }
  drop_references_to_dry_walls(w.rows, w.fluid, w.scale, w.solver.b);
  if (ranks_) {  // over the ranks: every rank has the same attempts
    const PressureSolveAttempts attempts = [&] {
      ScopedTimer timer(slot(&StageTimes::integration));
      return ranks_->solve(w, ps, s_.solver, retries_, last_);
    }();
    if (!attempts.ok())
      throw AgreedRunError(solve_failure_text(attempts, s_.solver, step, t, last_.unknowns, last_.surface));
    if (last_.retries > 0) ++retried_;
    return;
  }
  const std::size_t pinned = pin_untied_groups(w.rows, w.fluid, w.scale, w.solver.b, w.solver.x, w.groups);
  compress_rows(w.rows, w.solver.A);
  PressureSolveAttempts attempts;
  {
    ScopedTimer timer(slot(&StageTimes::integration));
    attempts = solve_with_retries(s_.solver, retries_, w.solver);
  }
  last_ = solve_stats(attempts, w.rows, ps, pinned);
  if (!attempts.ok()) throw RunError(solve_failure_text(attempts, s_.solver, step, t, last_.unknowns, last_.surface));
  if (last_.retries > 0) ++retried_;
  if (pinned > 0) center_untied_groups(w.fluid, w.solver.x, w.groups);
  for (std::size_t i = 0; i < ps.size(); ++i) ps.p[i] = static_cast<real>(w.solver.x[static_cast<Eigen::Index>(i)]);
}

template <int D>
double Isph<D>::step(IntegratorState& st, const CellList<D>& cells, ParticleSet<D>& ps, double t) const {
  double dt = time_step(ps, st.limits, st.cfl);
  if (st.dt_max > 0) dt = std::min(dt, st.dt_max);
  const real rdt = static_cast<real>(dt), half = static_cast<real>(0.5 * dt);
  const std::size_t n = ps.size();
  const real support2 = s_.support() * s_.support(), eta2 = s_.eta2();
  const bool laminar = s_.viscosity == ViscosityKind::Laminar && s_.nu > 0;
  const bool artificial = s_.viscosity == ViscosityKind::Artificial && s_.alpha > 0 && s_.c0 > 0;
  const bool viscous = laminar || artificial;
  with_kernel<D>(s_.kernel, s_.h, [&](const auto& kern) {
    // (22b) the viscous part of the predictor at r^n, with the ghost velocity of no-slip walls.
    if (!viscous) return;
    ScopedTimer timer(slot(&StageTimes::pairs));
    const Vec<D>* pos = ps.pos.data();
    if (s_.no_slip) {
      for_each_particle(cells, [&](std::uint32_t w, const NeighborRange<D>* R, int nr) {
        if (ps.is_fluid(w)) return;
        ps.vel_wall[w] = adami_ghost_velocity(ps, kern, support2, w, R, nr, s_.ghost_velocity, s_.dp);
      });
    }
    for_each_particle(cells, [&](std::uint32_t a, const NeighborRange<D>* R, int nr) {
      if (!ps.is_fluid(a)) return;
      Vec<D> acc = Vec<D>::zero();
      for_each_neighbor<D>(pos[a], R, nr, pos, support2, [&](std::uint32_t b, const Vec<D>& dx, real r2) {
        if (b == a) return;
        const bool fl = ps.is_fluid(b);
        if (!fl && !s_.no_slip) return;  // free-slip walls exert no viscous force
        const Vec<D> ub = fl ? ps.vel[b] : ps.vel_wall[b];
        const real F = kern.F(std::sqrt(r2));
        if (laminar)
          acc += (ps.vel[a] - ub) * laminar_viscosity_factor(ps.mass[b], s_.nu * s_.laminar_scale, ps.rho[a], ps.rho[b], r2 * F, r2, eta2);
        else
          acc += dx * (F * artificial_viscosity_factor(ps.mass[b], s_.alpha, s_.h, s_.c0, ps.rho[a], ps.rho[b],
                                                       dot(ps.vel[a] - ub, dx), r2, eta2));
      });
      ps.acc[a] = acc;
    });
  });
  const bool guard = s_.guard_strength > 0;
  if (guard) {  // the wall guard at r^n, a body force of the predictor
    ScopedTimer timer(slot(&StageTimes::boundary));
    guard_.assign(n, Vec<D>::zero());
    wall_guard_pass(cells, ps, s_.guard_strength, static_cast<real>(kGuardRadius) * s_.dp,
                    [&](std::uint32_t a, const Vec<D>& f) {
                      guard_[a] = s_.guard_limit ? guard_step_limited<D>(f, ps.vel[a], s_.guard_strength, rdt) : f;
                    });
  }
  {
    ScopedTimer timer(slot(&StageTimes::integration));
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
    for (std::size_t i = 0; i < n; ++i) {
      if (!ps.is_fluid(i)) continue;
      ps.pos_old[i] = ps.pos[i];
      ps.vel_old[i] = ps.vel[i];
      const Vec<D> visc = viscous ? ps.acc[i] : Vec<D>::zero();
      const Vec<D> body = guard ? s_.gravity + guard_[i] : s_.gravity;
      ps.vel[i] += (visc + body) * rdt;  // (22b)
      ps.pos[i] += ps.vel_old[i] * rdt;        // (22a)
    }
  }
  move_walls(ps, t, t + dt);
  if (ranks_) ranks_->refresh(ps);  // the halo at r*, as its owners predicted it
  {
    ScopedTimer timer(slot(&StageTimes::pairs));
    detect_free_surface(cells, ps, s_.kernel, s_.h, s_.free_surface, ps.free_surface, surface_indicator_);
  }
  solve_pressure(cells, ps, t + dt, dt, st.step + 1);
  // (22d) the correction at r*, then (22e).
  real amax2 = 0;
  const bool corrected = s_.position_update == IsphPositionUpdate::Corrected;
  with_kernel<D>(s_.kernel, s_.h, [&](const auto& kern) {
    ScopedTimer timer(slot(&StageTimes::pairs));
    const Vec<D>* pos = ps.pos.data();
    for_each_particle(cells, [&](std::uint32_t a, const NeighborRange<D>* R, int nr) {
      if (!ps.is_fluid(a)) return;
      const real p_a = ps.p[a];
      Vec<D> g = Vec<D>::zero();
      Mat<D> M = Mat<D>::zero();
      for_each_neighbor<D>(pos[a], R, nr, pos, support2, [&](std::uint32_t b, const Vec<D>& dx, real r2) {
        const Vec<D> gW = dx * kern.F(std::sqrt(r2));
        const real V = ps.mass[b] / ps.rho[b];
        g += gradient_difference_term<D>(V, ps.p[b] - p_a, gW);
        correction_matrix_add<D>(M, dx, gW, V);
      });
      ps.acc[a] = correction_matrix_inverse_where_filled<D>(M, s_.correction_min_eigenvalue) * g *
                  (real(-1) / ps.rho[a]);  // -grad p / rho
    });
  });
  {
    ScopedTimer timer(slot(&StageTimes::integration));
#pragma omp parallel for schedule(static) reduction(max : amax2) if (n >= parallel_min_particles)
    for (std::size_t i = 0; i < n; ++i) {
      if (!ps.is_fluid(i)) continue;
      ps.vel[i] += ps.acc[i] * rdt;                                  // (22d)
      if (corrected)
        ps.pos[i] = ps.pos_old[i] + ps.vel[i] * rdt;  // isph.position_update = "corrected"
      else
        ps.pos[i] = ps.pos_old[i] + (ps.vel_old[i] + ps.vel[i]) * half;  // (22e)
      ps.acc[i] = (ps.vel[i] - ps.vel_old[i]) * (real(1) / rdt);     // du/dt of the step
      if (held(i)) amax2 = std::max(amax2, norm2(ps.acc[i]));  // a halo copy far out lacks neighbours
    }
  }
  if (ranks_) amax2 = static_cast<real>(ranks_->max(double(amax2)));
  st.limits.max_accel = std::sqrt(amax2);
  ++st.step;
  return dt;
}

template class IsphPressureBuffers<2>;
template class IsphPressureBuffers<3>;
template class Isph<2>;
template class Isph<3>;

}  // namespace seiche
