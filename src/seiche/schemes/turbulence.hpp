#pragma once
// The turbulence pass (physics/turbulence.hpp; docs/formulations.md, "Turbulence"): after the
// rates pass of WCSPH or Riemann SPH, from the staged state, (1) each fluid particle's velocity
// gradient, eddy viscosity and turbulent stress tau/rho = 2 nu_t S (and SPS's isotropic part),
// (2) the walls' stress: for SPS extrapolated from the fluid (a Shepard average, as the Adami
// condition does the pressure), for the mixing length zero (the turbulent stress vanishes at a
// no-slip wall), with a wall function the law of the wall's shear, (3) the divergence of the
// stress (Dalrymple & Rogers 2006, eq. 11) added to each fluid particle's acceleration. The eddy viscosity is written to
// ParticleSet::eddy_viscosity (frames) and its largest value bounds the time step.

#include <limits>
#include <vector>

#include "seiche/kernels/kernel.hpp"
#include "seiche/neighbors/cell_list.hpp"
#include "seiche/neighbors/neighbor_buffer.hpp"
#include "seiche/neighbors/wall_distance.hpp"
#include "seiche/particles/particle_set.hpp"
#include "seiche/schemes/pair_stage.hpp"

namespace seiche {

enum class TurbulenceModel { None, Sps, MixingLength, KEpsilon };
// How the walls take their shear: `None`, from the no-slip wall condition (resolved down to the
// wall); `Spalding`, from Spalding's law of the wall for the fluid beside them (the walls then
// free-slip for the laminar viscosity, and their particles carry the law's shear stress).
enum class WallFunction { None, Spalding };

struct TurbulenceSettings {
  TurbulenceModel model = TurbulenceModel::None;
  double smagorinsky = 0.12;  // C_s (SPS)
  double blin = 0.0066;       // C_I (SPS)
  double kappa = 0.41;        // von Karman's constant (mixing length)
  double van_driest = 26;     // A+ of the damping (mixing length); 0: none
  double max_length = std::numeric_limits<double>::infinity();  // l_max (mixing length), m
  WallFunction wall_function = WallFunction::None;
  double log_law_b = 5.2;     // B of the law of the wall (Spalding), with kappa
  double initial_k = 0;       // k-epsilon: the fluid's k at the start, m^2/s^2
  double initial_epsilon = 0; // and its epsilon, m^2/s^3
};

// What the pass needs of the scheme besides the model's constants.
struct TurbulenceContext {
  KernelKind kernel = KernelKind::WendlandC2;
  real h = 0, dp = 0;
  real nu = 0;               // the fluid's kinematic viscosity (the damping's wall units)
  bool no_slip_walls = true;  // no-slip Adami or dynamic walls: in the velocity gradient (their ghost velocity)
};

template <int D>
class Turbulence {
 public:
  Turbulence() = default;
  Turbulence(const TurbulenceSettings& s, const TurbulenceContext& c) : s_(s), c_(c) {}

  bool on() const { return s_.model != TurbulenceModel::None; }
  const TurbulenceSettings& settings() const { return s_; }

  bool transports() const { return s_.model == TurbulenceModel::KEpsilon; }

  // Allocates the fields of the model: nu_t; k and eps (k-epsilon) at their initial values.
  void prepare(ParticleSet<D>& ps) const;

  // Adds the turbulent stress's acceleration to ps.acc of the fluid; writes ps.eddy_viscosity.
  // walls_move: the wall particles may have moved since the last call (the mixing length's wall
  // distances are then found anew). Returns the largest eddy viscosity.
  real add_stress(const CellList<D>& cells, ParticleSet<D>& ps, const PairStage<D>& st, bool walls_move,
                  std::vector<NeighborBuffer<D>>& buffers) const;

  // The walls whose distance the model reads, from a whole particle set (a distributed run
  // calls it before each rank keeps its part, so that a rank finds walls beyond its halo too).
  // Kept while the walls do not move (add_stress's walls_move).
  void set_walls(const ParticleSet<D>& whole) const;

  // k-epsilon, after a step dt: k and eps advanced from the production of the step's last
  // evaluation and their diffusion among the fluid (walls: no flux), then the first layer beside
  // a wall set to the log layer's values for the friction velocity of Spalding's law.
  void advance(const CellList<D>& cells, ParticleSet<D>& ps, double dt) const;

 private:
  TurbulenceSettings s_;
  TurbulenceContext c_;
  mutable WallDistance<D> walls_;
  mutable bool walls_built_ = false;
  mutable std::vector<Mat<D>> tau_;  // tau/rho per particle
  mutable std::vector<real> y_;      // mixing length, k-epsilon: distance to the wall per particle
  mutable std::vector<real> production_;  // k-epsilon: nu_t |S|^2 per particle at the last evaluation
};

}  // namespace seiche
