#pragma once
// Weakly compressible SPH (seed eqs. 11-13): the passes of one evaluation of the rates, in
// order: summation density (optional) -> state equation -> wall update (Adami) -> density
// gradient (Antuono diffusion) -> one fused pass over neighbour pairs for d rho/dt and du/dt.
// With PairModel::Riemann the last pass is the Riemann-solver pass of schemes/riemann_rates.cpp
// (seed eqs. 20-21) instead: the same state equation, walls, time step and integrators. Repulsive
// walls add their force after the pair pass, in which their particles take no part but friction.

#include <vector>

#include "seiche/boundaries/motion.hpp"
#include "seiche/boundaries/wall_adami.hpp"
#include "seiche/core/timers.hpp"
#include "seiche/integrators/particle_update.hpp"
#include "seiche/kernels/kernel.hpp"
#include "seiche/neighbors/cell_list.hpp"
#include "seiche/particles/particle_set.hpp"
#include "seiche/physics/density_diffusion.hpp"
#include "seiche/physics/eos_tait.hpp"
#include "seiche/physics/material.hpp"
#include "seiche/physics/riemann.hpp"
#include "seiche/physics/time_step.hpp"
#include "seiche/neighbors/neighbor_buffer.hpp"
#include "seiche/boundaries/floating_body.hpp"
#include "seiche/boundaries/open_boundary.hpp"
#include "seiche/schemes/halo.hpp"
#include "seiche/schemes/pair_stage.hpp"
#include "seiche/schemes/surface_tension.hpp"
#include "seiche/schemes/turbulence.hpp"
#include "seiche/schemes/wcsph_pair.hpp"

namespace seiche {

class ExactSum;

enum class ViscosityKind { None, Artificial, Laminar };
enum class WallKind { Adami, Dynamic, Repulsive };  // boundaries/wall_adami.hpp, Crespo et al. 2007, wall_repulsive.hpp
enum class DensityKind { Continuity, Summation };
enum class PairModel { Classic, Riemann };  // WCSPH pair terms (seed eq. 12) or Riemann SPH (eqs. 20-21)

template <int D>
struct WcsphSettings {
  KernelKind kernel = KernelKind::WendlandC2;
  real dp = 0, h = 0;
  // The material table (physics/material.hpp): row 0 is the case's [fluid], further rows its
  // [[materials]]; each particle's `material` indexes it. The state equation, the viscosity
  // coefficients and the density diffusion's sound speed are read per particle from its row.
  std::vector<Material> materials = {Material{}};
  Vec<D> gravity = Vec<D>::zero();
  ViscosityKind viscosity = ViscosityKind::Artificial;  // the model; its coefficients are the materials'
  bool viscosity_lattice_correction = false;  // physics/viscosity_laminar.hpp
  real laminar_scale = 1;  // 1/M with the lattice correction (set by the scheme), else 1
  DiffusionKind diffusion = DiffusionKind::None;
  real delta = real(0.1);
  WallKind walls = WallKind::Adami;
  bool no_slip = true;
  GhostVelocity ghost_velocity = GhostVelocity::Mean;  // Adami no-slip walls (boundaries/wall_adami.hpp)
  real repulsion_k = 0;     // K of repulsive walls (boundaries/wall_repulsive.hpp), m^2/s^2
  real repulsion_beta = 2;  // their beta: dp over the wall particles' spacing
  real guard_strength = 0;  // D of the Lennard-Jones wall guard (boundaries/wall_guard.hpp); 0: off
  DensityKind density = DensityKind::Continuity;
  PairModel pairs = PairModel::Classic;
  RiemannSolverKind riemann_solver = RiemannSolverKind::ZhangLimited;
  real riemann_eta = 3;  // limiter of Zhang et al. (2017), eq. (11)
  bool riemann_hydrostatic_correction = false;  // U*'s pressure jump without rho0 g.(x_a - x_b)
  // The classic pair pass evaluates each pair within a tile of cells once, for both particles
  // (neighbors/neighbor_loop.hpp, for_each_particle_half); false: every pair from each side, as
  // the other passes do (the tests compare the two).
  bool symmetric_pairs = true;
  // A turbulence model (schemes/turbulence.hpp), its stress added after the pair pass.
  TurbulenceSettings turbulence;
  // Surface tension between pairs of materials (schemes/surface_tension.hpp), after the pair pass.
  std::vector<SurfaceTensionPair> surface_tension;

  real support() const { return kernel_support_factor(kernel) * h; }

  // More than one material: the passes run their multi-material variant (pair coefficients
  // from both particles' rows); with one, the single-material variant, whose inner loop
  // gathers nothing per neighbour for it.
  bool multi_material() const { return materials.size() > 1; }

  real eta2() const { return real(0.01) * h * h; }
};

template <int D>
class Wcsph {
 public:
  Wcsph(const WcsphSettings<D>& s, std::vector<Motion<D>> motions);

  const WcsphSettings<D>& settings() const { return s_; }
  const std::vector<Motion<D>>& motions() const { return motions_; }

  // Allocates the optional fields this scheme needs.
  void prepare(ParticleSet<D>& ps) const;

  // Rates d rho/dt and du/dt at the present state and time t. Also sets the pressure of every
  // particle and the state of wall particles. Returns what the time step depends on.
  TimeStepLimits evaluate(const CellList<D>& cells, ParticleSet<D>& ps, double t) const;

  // Shepard filter of the fluid density (seed eq. 18), over the fluid of each particle's material.
  void density_filter(const CellList<D>& cells, ParticleSet<D>& ps) const;

  // After a step dt: what a turbulence model transports (k-epsilon) advanced.
  void end_step(const CellList<D>& cells, ParticleSet<D>& ps, double dt) const {
    if (turbulence_.transports()) turbulence_.advance(cells, ps, dt);
  }

  // Moves wall blocks with prescribed motion from t0 to t1 and sets their velocity at t1.
  void move_walls(ParticleSet<D>& ps, double t0, double t1) const;
  // An absorbing paddle's correction of block g's motion from t0: x (m) changing at v (m/s)
  // (boundaries/absorbing_paddle.hpp).
  void set_paddle_correction(std::size_t g, double t0, double x, double v) {
    motions_[g].corr_t0 = t0;
    motions_[g].corr_x = x;
    motions_[g].corr_v = v;
  }

  // Whether particle i carries an evolving density (fluid; walls of the dynamic condition).
  bool integrates_density(const ParticleSet<D>& ps, std::size_t i) const {
    return s_.density == DensityKind::Continuity &&
           (ps.is_fluid(i) || (s_.walls == WallKind::Dynamic && ps.is_wall(i)));
  }
  // Density after an update: dynamic boundary particles stay at or above rho0 (Crespo et al. 2007,
  // as in DualSPHysics), so walls never pull the fluid.
  real limit_density(const ParticleSet<D>& ps, std::size_t i, real rho) const {
    return update::floor_density(ps.is_fluid(i), s_.materials[ps.material[i]].rho0, rho);
  }

  // From the largest sound speed and (laminar) viscosity of the materials, the largest eddy
  // viscosity of a turbulence model, and the capillary bound of surface tension.
  double time_step(const TimeStepLimits& lim, double cfl) const {
    const double nu = s_.viscosity == ViscosityKind::Laminar ? double(largest_viscosity(s_.materials)) : 0.0;
    return std::fmin(seiche::time_step(lim, s_.h, largest_sound_speed(s_.materials), cfl, nu + double(lim.max_eddy_viscosity)),
                     capillary_dt_);
  }

  bool any_moving_wall() const;

  // The pair pass's constants for the particles of a material (what a device pass reads too).
  RatesConstants pair_constants(std::size_t material) const;

  // Where the passes add their wall-clock time (nullptr: not timed).
  void set_timers(StageTimes* t) { times_ = t; }

  // Called at each point of an evaluation where a distributed run brings its halo up to date
  // (schemes/halo.hpp); none on one process.
  void set_halo_hook(HaloHook<D> h) { halo_ = std::move(h); }
  // A distributed run: which particles are halo copies (1) of other ranks' (the loads on wall
  // blocks count a rank's own particles only) and how the ranks' exact sums are added.
  // The turbulence model's walls from the whole set (Turbulence::set_walls), before a distributed
  // run keeps each rank's part.
  void set_turbulence_walls(const ParticleSet<D>& whole) const {
    if (turbulence_.on()) turbulence_.set_walls(whole);
  }
  void set_distribution(const std::vector<std::uint8_t>* halo_flags, std::function<void(std::vector<ExactSum>&)> sum) {
    owner_ = halo_flags;
    sum_hook_ = std::move(sum);
  }
  // Open boundaries whose buffer particles' state is imposed at the start of each evaluation
  // (boundaries/open_boundary.hpp); none when null. Not owned.
  void set_open_boundaries(const OpenBoundaries<D>* ob) { open_ = ob; }
  // Floating bodies (boundaries/floating_body.hpp): each evaluation sums the fluid's force on
  // their particles into them, and move_walls moves them rigidly; none when null. Not owned.
  void set_bodies(FloatingBodies<D>* b) { bodies_ = b; }
  // The fluid's force and moment on wall blocks (probes.forces): each evaluation sums them on the
  // blocks whose flag is set, the moment about each block's reference point (its rotation's
  // centre where it turns, else the centroid of its particles).
  struct BlockLoad {
    double force[3] = {0, 0, 0}, moment[3] = {0, 0, 0}, point[3] = {0, 0, 0};
  };
  void set_reported_blocks(std::vector<char> flags) { reported_ = std::move(flags); }
  const std::vector<BlockLoad>& block_loads() const { return loads_; }

  // Pairs seen by the rates pass since construction: candidates tested (from the cells),
  // neighbours within the support (each particle's, itself included) and pair evaluations (a pair
  // evaluated once for both particles counts once), summed over the particles that compute rates.
  struct PairCounts {
    double candidates = 0, neighbors = 0, evaluations = 0, particles = 0;
  };
  const PairCounts& pair_counts() const { return counts_; }

  // Bytes per particle of the staged arrays the passes read (after the first evaluation).
  std::size_t stage_bytes_per_particle() const { return stage_.bytes_per_particle(); }

 private:
  double* slot(double StageTimes::*m) const { return times_ ? &(times_->*m) : nullptr; }
  void sum_block_loads(const ParticleSet<D>& ps, double t) const;
  void halo(HaloPoint at) const {
    if (halo_) halo_(at, stage_);
  }
  StageTimes* times_ = nullptr;
  HaloHook<D> halo_;
  const OpenBoundaries<D>* open_ = nullptr;
  FloatingBodies<D>* bodies_ = nullptr;
  mutable std::vector<Vec<D>> body_force_;  // per particle: the fluid's force on a body particle
  const std::vector<std::uint8_t>* owner_ = nullptr;           // set_distribution: halo flags
  std::function<void(std::vector<ExactSum>&)> sum_hook_;      // set_distribution: sums over the ranks
  std::vector<char> reported_;               // per block: its load is summed (probes.forces)
  mutable std::vector<char> take_;           // per block: its particles' forces are summed (bodies, reported)
  mutable std::vector<BlockLoad> loads_;     // per block, at the last evaluation
  mutable std::vector<Vec<D>> wall_accel_;  // per particle: a rotating wall's acceleration (Adami walls)
  mutable PairStage<D> stage_;  // reused between evaluations: no allocation per step
  mutable std::vector<NeighborBuffer<D>> buffers_;  // one per thread
  mutable std::vector<Vec<D>> group_accel_;         // acceleration of each block's walls
  mutable PairCounts counts_;
  WcsphSettings<D> s_;
  std::vector<Motion<D>> motions_;  // one per geometry block
  Turbulence<D> turbulence_;
  SurfaceTension<D> surface_tension_;
  double capillary_dt_ = 0;  // the capillary time-step bound (infinite without surface tension)
};

}  // namespace seiche
