#pragma once
// The pair terms of WCSPH (seed eqs. 5, 12c, 19 and the viscosity of eq. 10 or Monaghan's), one
// function for both particles of a pair: header functions on plain values, callable from host
// and device code (SEICHE_HD), so that the CPU pass (schemes/wcsph.cpp) and a device kernel call
// the same arithmetic. The pass stages the fields, collects each particle's neighbours and sums
// what wcsph_pair returns.

#include <cmath>

#include "seiche/core/config.hpp"
#include "seiche/core/vec.hpp"
#include "seiche/physics/continuity.hpp"
#include "seiche/physics/density_diffusion.hpp"
#include "seiche/physics/operators.hpp"
#include "seiche/physics/pressure_gradient.hpp"
#include "seiche/physics/time_step.hpp"
#include "seiche/physics/viscous_pair.hpp"

namespace seiche {

// Constants of the pair pass; terms that are off have a zero coefficient. With more than one
// material there is one set per material (that of particle a is read; the density diffusion acts
// between particles of one material only, so b's share of it has the same constants).
struct RatesConstants {
  real h, eta2, support2, c0;
  real alpha;        // artificial viscosity (0 when off)
  real nu;           // laminar viscosity
  real delta_h_c0;   // density diffusion delta h c0 (0 when off)
  real fourtakas;    // 1 to remove the hydrostatic part (Fourtakas et al. 2019), else 0
  real x_per_gr, c1, c2;  // hydrostatic density difference series
  real wall_visc;    // 1: walls exert viscous forces (no-slip), 0: free slip
};

// What a pair of two materials' particles reads besides the single-material terms' inputs (the
// `pair_coeff I J` of the pair): whether both are of one material, the artificial viscosity's
// alpha_ab cbar_ab, the laminar model's two kinematic viscosities.
struct PairCoeffs {
  real same;        // 1: one material (density diffusion acts), 0: an interface
  real avisc;       // (alpha_a + alpha_b)/2 (c_a + c_b)/2
  real nu_i, nu_j;  // laminar: mu = rho nu on each side
};

// The terms of one pair (a, b) with dx = x_a - x_b, u_ab = u_a - u_b, uv the velocity differences
// the viscous term sees (a - b and b - a; with Adami no-slip walls the wall's side is its ghost
// velocity), g_ab = g_a + g_b (Antuono's density gradients): continuity (12c), pressure gradient (5),
// viscosity and density diffusion (19), written once for both particles. a's share is that of
// a fluid particle (AFluid) or of a dynamic boundary particle (continuity from the fluid); b's
// share (Both) comes from the same brackets with grad_b W_ba = -grad_a W_ab and the roles of the
// masses swapped, masked by b's kind: a wall b takes the continuity of the dynamic condition
// (dbc = 1) or nothing. Fluid-only terms carry the `fluid` flag of the partner; terms that are
// off have zero coefficients, so the loops that call this have no branches and vectorise.
// Multi: the pair's coefficients come from the two materials (PairCoeffs; docs/formulations.md,
// "Two or more materials").
template <int D>
struct PairOut {
  real dr_a, dr_b, vs;
  Vec<D> acc_a, acc_b;
};

// Continuity of a pair for particle i: m_j u_ij.grad_i W_ij (seed eq. 12c); with more than one
// material rho_i V_j u_ij.grad_i W_ij (Colagrossi & Landrini 2003, sec. 2), which is the same
// within a material and does not weigh a neighbour of the other material by its mass.
template <int D, bool Multi>
SEICHE_HD inline real pair_continuity(real m_j, real rho_i, real rho_j, const Vec<D>& u, const Vec<D>& gW) {
  if constexpr (Multi) return rho_i * (m_j / rho_j) * dot(u, gW);
  else return continuity_term<D>(m_j, u, gW);
}

// One particle's share of a pair: i the particle, j its partner, gW = grad_i W_ij, dx = x_i - x_j,
// u and uv the velocity differences i - j (uv: the one the viscous term sees), g = g_i + g_j,
// q = r^2 F, drho_ji = rho_j - rho_i less its hydrostatic part, fluid_j the partner's flag, visc_w
// its viscous weight (walls: 1 no-slip, 0 free slip); pc the pair's coefficients (Multi).
template <int D, bool Laminar, bool Antuono, bool Repulsive, bool Multi>
SEICHE_HD inline void pair_share(const RatesConstants& k, const PairCoeffs& pc, const Vec<D>& gW, const Vec<D>& dx,
                                 const Vec<D>& u, const Vec<D>& uv, const Vec<D>& g, real r2, real q, real m_j,
                                 real rho_i, real rho_j, real pr2_i, real pr2_j, real fluid_j, real visc_w, real drho_ji,
                                 real& dr, Vec<D>& acc) {
  dr = pair_continuity<D, Multi>(m_j, rho_i, rho_j, u, gW);
  real f;
  if constexpr (Multi) f = pressure_gradient_factor_interface(m_j, pr2_i, pr2_j, rho_i, rho_j);
  else f = pressure_gradient_factor(m_j, pr2_i, pr2_j);
  if constexpr (Repulsive) {
    dr *= fluid_j;
    f *= fluid_j;
  }
  const ViscousConstants vk{k.h, k.eta2, k.alpha, k.c0, k.nu};
  const Vec<D> lam = viscous_pair_term<D, Laminar, Multi>(vk, visc_w, m_j, rho_i, rho_j, uv, dx, r2, q, pc.avisc, pc.nu_i,
                                                          pc.nu_j, f);
  const real V_j = m_j / rho_j;
  real diff = diffusion_molteni(k.delta_h_c0, V_j, drho_ji, q, r2, k.eta2);
  if constexpr (Antuono) diff -= k.delta_h_c0 * V_j * dot(g, gW);
  if constexpr (Multi) dr += fluid_j * pc.same * diff;  // within a material only
  else dr += fluid_j * diff;
  acc = gW * f + lam;
}

template <int D, class K, bool Laminar, bool Antuono, bool Repulsive, bool AFluid, bool Both, bool Multi>
SEICHE_HD inline PairOut<D> wcsph_pair(const K& kn, const RatesConstants& k, const PairCoeffs& pc, const Vec<D>& grav,
                                       real dbc, Vec<D> dx, Vec<D> u_ab, Vec<D> uv_ab, Vec<D> uv_ba, Vec<D> g_ab, real r2,
                                       real m_a, real m_b, real fl_b, real rho_a, real rho_b, real pr2_a, real pr2_b) {
  PairOut<D> o;
  const real F = kn.F(std::sqrt(r2));
  const Vec<D> gW = dx * F;
  const real fl_a = AFluid ? real(1) : real(0);
  const real q = r2 * F;
  o.vs = (AFluid ? real(1) : fl_b) * advection_speed_term(k.h, dot(u_ab, dx), r2, k.eta2);
  // rho_b - rho_a less its hydrostatic part, and the same seen from b (the hydrostatic series is
  // not odd in x, so it is evaluated for each side).
  const real x = k.x_per_gr * dot(grav, -dx);
  const real rho_ba = rho_b - rho_a;
  if constexpr (AFluid) {
    pair_share<D, Laminar, Antuono, Repulsive, Multi>(
        k, pc, gW, dx, u_ab, uv_ab, g_ab, r2, q, m_b, rho_a, rho_b, pr2_a, pr2_b, fl_b,
        fl_b + (real(1) - fl_b) * k.wall_visc,
        rho_ba - k.fourtakas * hydrostatic_density_difference_series(x, k.c1, k.c2), o.dr_a, o.acc_a);
  } else {
    // dynamic boundary (Crespo et al. 2007): from the fluid
    o.dr_a = fl_b * pair_continuity<D, Multi>(m_b, rho_a, rho_b, u_ab, gW);
    o.acc_a = Vec<D>::zero();
  }
  if constexpr (Both) {
    real dr;
    Vec<D> acc;
    const PairCoeffs pc_b{pc.same, pc.avisc, pc.nu_j, pc.nu_i};
    pair_share<D, Laminar, Antuono, Repulsive, Multi>(
        k, pc_b, -gW, -dx, -u_ab, uv_ba, g_ab, r2, q, m_a, rho_b, rho_a, pr2_b, pr2_a, fl_a,
        AFluid ? real(1) : k.wall_visc,
        -rho_ba - k.fourtakas * hydrostatic_density_difference_series(-x, k.c1, k.c2), dr, acc);
    // A wall b takes the continuity of the dynamic condition (dbc = 1) from a fluid a, or nothing.
    o.dr_b = fl_b * dr + (real(1) - fl_b) * dbc * fl_a * pair_continuity<D, Multi>(m_a, rho_b, rho_a, u_ab, gW);
    o.acc_b = acc * fl_b;
  } else {
    o.dr_b = 0;
    o.acc_b = Vec<D>::zero();
  }
  return o;
}

}  // namespace seiche
