#pragma once
// Incompressible SPH by the projection method, seed eqs. (22)-(23) (Cummins & Rudman 1999;
// Shao & Lo 2003; Lind et al. 2012). One step from t to t + dt:
//   (22a) r*      = r^n + dt u^n
//   (22b) u*      = u^n + dt (nu lap u^n + g)            (Morris viscosity, seed eq. 10, at r^n)
//   (22c) div(grad p^{n+1} / rho) = div u* / dt           (at r*: physics/ppe.hpp, a sparse system)
//   (22d) u^{n+1} = u* - dt/rho grad p^{n+1}             (at r*, gradient of seed eq. 5)
//   (22e) r^{n+1} = r^n + dt (u^n + u^{n+1}) / 2
// The system (schemes/isph_pressure.hpp) is solved with BiCGSTAB (or GMRES) and a preconditioner
// (incomplete LU or Jacobi), starting from the last step's pressure. Free-surface particles (boundaries/
// free_surface.hpp) take p = 0. Walls are WCSPH's dummy particles: each wall particle's
// pressure is the Adami et al. (2012) extrapolation of the fluid's (one row of the same
// system), and in div u* a wall particle moves as fluid held by that pressure would,
// u_w + dt (g - a_w), so that the hydrostatic state solves the system. The density is rho0.
// Time step (the ISPH criteria of Violeau & Leroy 2015: advection and viscosity, no sound
// speed): dt = min(C h / |u|max, 0.125 h^2 / nu, C sqrt(h / |a|max)), C = time.cfl, with
// the body-force limit of the WCSPH step for a flow that starts from rest; for the artificial
// viscosity nu is its laminar equivalent, alpha c0 h / (2 (D + 2)).

#include <cstdint>
#include <memory>
#include <vector>

#include "seiche/boundaries/free_surface.hpp"
#include "seiche/boundaries/motion.hpp"
#include "seiche/core/timers.hpp"
#include "seiche/integrators/integrator.hpp"
#include "seiche/kernels/kernel.hpp"
#include "seiche/neighbors/cell_list.hpp"
#include "seiche/particles/particle_set.hpp"
#include "seiche/physics/ppe.hpp"
#include "seiche/physics/time_step.hpp"
#include "seiche/schemes/wcsph.hpp"

namespace seiche {

enum class LinearSolverKind { BiCGSTAB, GMRES };
enum class PreconditionerKind { IncompleteLU, Jacobi };

struct PressureSolverSettings {
  LinearSolverKind solver = LinearSolverKind::BiCGSTAB;
  PreconditionerKind preconditioner = PreconditionerKind::IncompleteLU;
  double tolerance = 1e-6;  // relative residual |A p - b| / |b|
  int max_iterations = 1000;
  int gmres_restart = 30;
  // Incomplete LU with threshold (Eigen's IncompleteLUT): entries below ilut_drop_tolerance times
  // their row's norm are dropped, and each row keeps at most ilut_fill_factor times its nonzeros
  // in L and in U. Less fill costs more iterations but less factorisation and fewer flops per
  // iteration (the factorisation and its triangular solves run on one thread; the Jacobi
  // preconditioner's iterations on all): scripts/isph-preconditioner-sweep.sh, docs/performance.md.
  double ilut_drop_tolerance = 1e-4;
  int ilut_fill_factor = 10;
  // A solve that does not converge (BiCGSTAB may also break down) is solved again from the same
  // initial guess with the settings not in use, one change at a time: the incomplete LU in place
  // of Jacobi, then GMRES in place of BiCGSTAB (retry_settings). The run stops only when the
  // last of them fails too.
  bool retry = true;
  bool operator==(const PressureSolverSettings&) const = default;
};

// The settings a failed solve is retried with, in order (empty when `retry` is off or both the
// incomplete LU and GMRES are in use already).
std::vector<PressureSolverSettings> retry_settings(const PressureSolverSettings& s);

// The position at the end of a step: eq. 22e, the mean of the step's first and corrected
// velocities (Average), or the corrected, divergence-free velocity alone, r^{n+1} = r^n + dt
// u^{n+1} (Corrected; isph.position_update).
enum class IsphPositionUpdate { Average, Corrected };

template <int D>
struct IsphSettings {
  KernelKind kernel = KernelKind::WendlandC2;
  real dp = 0, h = 0;
  real rho0 = 1000;
  real c0 = 0;  // only for a flow with no speed and no force at all: the time step is then h/c0
  Vec<D> gravity = Vec<D>::zero();
  ViscosityKind viscosity = ViscosityKind::Laminar;
  real nu = real(1e-6);
  // Artificial viscosity (Monaghan 1992, physics/viscosity_artificial.hpp, WCSPH's pair term) in
  // the predictor (22b), with c0 as its speed scale: the WCSPH case's numerical sound speed, here
  // only a measure of the dissipation, alpha c0 h / (2 (D + 2)) in the laminar equivalent
  // (Monaghan 2005), which vanishes with h.
  real alpha = 0;
  bool viscosity_lattice_correction = false;  // physics/viscosity_laminar.hpp
  real laminar_scale = 1;  // 1/M with the lattice correction (set by the scheme), else 1
  bool no_slip = true;
  GhostVelocity ghost_velocity = GhostVelocity::Mean;  // no-slip walls (boundaries/wall_adami.hpp)
  real guard_strength = 0;  // D of the Lennard-Jones wall guard (boundaries/wall_guard.hpp); 0: off
  bool guard_limit = false;  // the guard's velocity change per step limited (guard_step_limited; isph.guard_limit)
  PressureSolverSettings solver;
  PpeLaplacian laplacian = PpeLaplacian::Consistent;
  PpeSurface surface = PpeSurface::Dirichlet;  // physics/ppe.hpp
  // The correction's pressure gradient is renormalised where the smallest eigenvalue of the
  // renormalisation matrix is at least this, and left as it stands elsewhere (physics/
  // operators.hpp, correction_matrix_inverse_where_filled); 0: everywhere (isph.gradient_min_eigenvalue).
  real correction_min_eigenvalue = 0;
  IsphPositionUpdate position_update = IsphPositionUpdate::Average;
  FreeSurfaceSettings free_surface;

  real support() const { return kernel_support_factor(kernel) * h; }
  real eta2() const { return real(0.01) * h * h; }
};

// What the last pressure solve did; the run loop writes one row per step (probes/solver.csv).
struct PressureSolveStats {
  int iterations = 0;
  double residual = 0;       // relative residual reached
  std::size_t unknowns = 0;  // rows that are not p = 0 identities
  std::size_t surface = 0;   // free-surface particles
  std::size_t pinned = 0;    // groups tied to no known pressure (a closed box, a droplet): one particle each set to p = 0
  int retries = 0;           // solves after the first (retry_settings); iterations and residual are the last one's
};

template <int D>
struct IsphPressureWork;  // schemes/isph_pressure.hpp
struct PressureSolveAttempts;  // schemes/isph_pressure.hpp

// What a run over several ranks gives the scheme (parallel/isph_ranks.hpp: MPI and hypre): each
// rank assembles the rows of the particles it holds, its own and its halo's, as one process does;
// this finishes them over the ranks. Every rank calls each function at the same point of a step.
template <int D>
class IsphRanks {
 public:
  virtual ~IsphRanks() = default;
  // Per local particle: 1 for a halo copy (a copy's row is assembled but not solved here).
  virtual const std::vector<std::uint8_t>& halo() const = 0;
  // The halo's position, velocity, density and pressure from their owners.
  virtual void refresh(ParticleSet<D>& ps) = 0;
  virtual double max(double v) const = 0;  // over the ranks
  // pin_untied_groups over the ranks (a group may span several), the solve of the owned rows with
  // the settings and their retries, the pressure of every local particle into ps.p (the owned
  // from the solve, the halo's from their owners), and `stats` summed over the ranks.
  virtual PressureSolveAttempts solve(IsphPressureWork<D>& w, ParticleSet<D>& ps, const PressureSolverSettings& s,
                                      const std::vector<PressureSolverSettings>& retries, PressureSolveStats& stats) = 0;
};


// The pressure solve's buffers (schemes/isph_pressure.hpp), kept from step to step so that a step
// in steady state allocates only inside Eigen's solvers; a copy of the scheme starts with empty ones.
template <int D>
class IsphPressureBuffers {
 public:
  IsphPressureBuffers();
  IsphPressureBuffers(const IsphPressureBuffers&);
  IsphPressureBuffers& operator=(const IsphPressureBuffers&);
  ~IsphPressureBuffers();
  IsphPressureWork<D>& operator*() const { return *p_; }

 private:
  std::unique_ptr<IsphPressureWork<D>> p_;
};

template <int D>
class Isph {
 public:
  Isph(const IsphSettings<D>& s, std::vector<Motion<D>> motions);

  const IsphSettings<D>& settings() const { return s_; }

  // Fluid density rho0 and mass rho0 dp^D; allocates the fields the step uses.
  void prepare(ParticleSet<D>& ps) const;

  // At the present state: wall pressures extrapolated from the fluid's (Adami), free-surface
  // flags; returns the limits of a first step (the body force as acceleration).
  TimeStepLimits evaluate(const CellList<D>& cells, ParticleSet<D>& ps, double t) const;

  // The ISPH time step; |u|max from the particles, |a|max from `lim` (the last step's).
  double time_step(const ParticleSet<D>& ps, const TimeStepLimits& lim, double cfl) const;

  // One projection step; throws RunError when the pressure solve does not converge.
  double step(IntegratorState& st, const CellList<D>& cells, ParticleSet<D>& ps, double t) const;

  void move_walls(ParticleSet<D>& ps, double t0, double t1) const;
  // An absorbing paddle's correction of block g's motion from t0: x (m) changing at v (m/s)
  // (boundaries/absorbing_paddle.hpp).
  void set_paddle_correction(std::size_t g, double t0, double x, double v) {
    motions_[g].corr_t0 = t0;
    motions_[g].corr_x = x;
    motions_[g].corr_v = v;
  }
  bool any_moving_wall() const;

  void set_timers(StageTimes* t) { times_ = t; }
  // A run over several ranks: the halo's refresh between the passes, maxima over the ranks and the
  // pressure solve over the ranks (nullptr: one process).
  void set_ranks(IsphRanks<D>* r) { ranks_ = r; }
  const PressureSolveStats& last_solve() const { return last_; }
  // Steps whose solve converged only on a retry (isph.retry), since this object was made.
  std::uint64_t retried_steps() const { return retried_; }

 private:
  double* slot(double StageTimes::*m) const { return times_ ? &(times_->*m) : nullptr; }
  void solve_pressure(const CellList<D>& cells, ParticleSet<D>& ps, double t, double dt, std::uint64_t step) const;
  bool held(std::size_t i) const;  // owned by this rank (every particle of one process)
  StageTimes* times_ = nullptr;
  IsphRanks<D>* ranks_ = nullptr;
  mutable PressureSolveStats last_;
  mutable std::uint64_t retried_ = 0;
  mutable std::vector<Vec<D>> guard_;  // the wall guard's acceleration of each particle at r^n
  mutable std::vector<real> surface_indicator_;  // detect_free_surface's buffer
  IsphPressureBuffers<D> work_;
  IsphSettings<D> s_;
  std::vector<PressureSolverSettings> retries_;  // retry_settings(s_.solver)
  std::vector<Motion<D>> motions_;
  double full_sum_ = 0;  // C_full of physics/ppe.hpp (PpeSurface::MissingVolume)
};

}  // namespace seiche
