#pragma once
// A material: the coefficients a particle's physics reads, one row of the case's material table
// (row 0 is the case's [fluid], further rows its [[materials]]). Each particle carries the index
// of its row (ParticleSet::material); a pair term reads the rows of the pair's two particles, as
// LAMMPS' `pair_coeff I J` gives each pair of atom types its coefficients.

#include <algorithm>
#include <vector>

#include "seiche/physics/eos_tait.hpp"

namespace seiche {

struct Material {
  real rho0 = 1000, c0 = 10, gamma = 7, p_background = 0;  // Tait state equation (physics/eos_tait.hpp)
  real alpha = real(0.01);  // artificial viscosity (physics/viscosity_artificial.hpp)
  real nu = 0;              // kinematic viscosity of the laminar model (physics/viscosity_laminar.hpp), m^2/s

  // The material's state equation, B = rho0 c0^2 / gamma.
  SEICHE_HD TaitEOS eos() const { return TaitEOS{rho0, c0, gamma, p_background}; }
};

// The largest sound speed of a table: the time step's (physics/time_step.hpp).
inline real largest_sound_speed(const std::vector<Material>& m) {
  real c = 0;
  for (const auto& x : m) c = std::max(c, x.c0);
  return c;
}

// The largest kinematic viscosity of a table: the laminar model's time step limit.
inline real largest_viscosity(const std::vector<Material>& m) {
  real nu = 0;
  for (const auto& x : m) nu = std::max(nu, x.nu);
  return nu;
}

}  // namespace seiche
