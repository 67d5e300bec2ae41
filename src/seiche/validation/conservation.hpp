#pragma once
// Conserved totals of the fluid: mass, linear momentum, angular momentum about the origin (the
// z component), kinetic, potential and internal (elastic) energy. The internal energy per unit
// mass of the Tait state equation p = B[(rho/rho0)^gamma - 1] + p_b is
//   e(rho) = int_{rho0}^{rho} p/rho'^2 drho'
//          = B/((gamma - 1) rho0^gamma) (rho^(gamma-1) - rho0^(gamma-1)) + (p_b - B)(1/rho0 - 1/rho),
// so that E = sum_a m_a (u_a^2/2 - g.x_a + e(rho_a)) is conserved by the inviscid equations
// (Monaghan 2005, Rep. Prog. Phys. 68:1703, section 3.3); viscosity and density diffusion dissipate it.

#include <cmath>

#include "seiche/io/case_spec.hpp"
#include "seiche/particles/particle_set.hpp"

namespace seiche::validation {

inline double tait_internal_energy(double rho, double rho0, double c0, double gamma, double p_b) {
  const double B = rho0 * c0 * c0 / gamma;
  return B / ((gamma - 1) * std::pow(rho0, gamma)) * (std::pow(rho, gamma - 1) - std::pow(rho0, gamma - 1)) +
         (p_b - B) * (1 / rho0 - 1 / rho);
}

template <int D>
struct FluidTotals {
  double mass = 0, momentum[D] = {}, angular = 0;
  double kinetic = 0, potential = 0, internal = 0;
  double total() const { return kinetic + potential + internal; }
};

template <int D>
FluidTotals<D> fluid_totals(const ParticleSet<D>& ps, const CaseSpec& c) {
  FluidTotals<D> t;
  const std::vector<MaterialSpec> mats = c.materials();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!ps.is_fluid(i)) continue;
    const double m = ps.mass[i];
    double u2 = 0, gx = 0;
    for (int d = 0; d < D; ++d) {
      u2 += double(ps.vel[i][d]) * ps.vel[i][d];
      gx += c.gravity[d] * ps.pos[i][d];
      t.momentum[d] += m * ps.vel[i][d];
    }
    t.angular += m * (double(ps.pos[i][0]) * ps.vel[i][1] - double(ps.pos[i][1]) * ps.vel[i][0]);
    t.mass += m;
    t.kinetic += 0.5 * m * u2;
    t.potential -= m * gx;
    const MaterialSpec& mat = mats[ps.material[i]];  // each particle's own state equation
    t.internal += m * tait_internal_energy(ps.rho[i], mat.rho0, mat.c0, mat.gamma, mat.p_background);
  }
  return t;
}

}  // namespace seiche::validation
