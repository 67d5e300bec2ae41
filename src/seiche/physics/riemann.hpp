#pragma once
// Riemann-solver SPH, seed eqs. (20)-(21): the pressure and velocity of a pair (a, b) are the
// star-region values of a one-dimensional Riemann problem along the pair axis, left state a,
// right state b, velocities projected on e_ab = (x_b - x_a)/r (U_L = u_a.e_ab, U_R = u_b.e_ab):
//   d rho_a/dt = 2 rho_a sum_b V_b (U_L - U*) e_ab . grad_a W_ab    (Zhang et al. 2017, eq. 8)
//   du_a/dt    = -2 sum_b m_b P* / (rho_a rho_b) grad_a W_ab       (Zhang et al. 2017, eq. 9)
// Two solvers of the star state:
//  - zhang_limited: the linearised acoustic solver with the low-dissipation limiter of Zhang,
//    Hu & Adams (2017), J. Comput. Phys. 335:605-620, eqs. (7), (10)-(11):
//      U* = (U_L + U_R)/2 + (P_L - P_R)/(2 rhobar c0)
//      P* = (P_L + P_R)/2 + rhobar beta (U_L - U_R)/2,  beta = min(eta max(U_L - U_R, 0), c0)
//    (dissipation only where the pair closes in, never more than the acoustic solver's).
//  - parshikov_medin: the acoustic contact solution with each side's impedance Z = rho c of
//    Parshikov & Medin (2002), J. Comput. Phys. 180:358-382 (their contact algorithm, first order):
//      U* = (Z_L U_L + Z_R U_R + P_L - P_R) / (Z_L + Z_R)
//      P* = (Z_R P_L + Z_L P_R + Z_L Z_R (U_L - U_R)) / (Z_L + Z_R)
// With two materials (a pair across an interface: rho0 and c0 differ between the sides) the
// linearised solver needs each side's impedance Z = rho c, not one rhobar c0: the acoustic
// Riemann problem (Toro 2009, Riemann Solvers and Numerical Methods, sec. 9.3) gives the state of
// Parshikov & Medin above, and the two-phase solver of Rezavand, Zhang & Hu (2020), J. Comput.
// Phys. (arXiv:1903.09216), sec. 3, keeps Zhang's limiter on its dissipative part:
//      U* = (Z_L U_L + Z_R U_R + P_L - P_R) / (Z_L + Z_R)
//      P* = (Z_R P_L + Z_L P_R + Z_L Z_R beta (U_L - U_R)) / (Z_L + Z_R),
//      beta = min(eta max(U_L - U_R, 0), cbar) / cbar,  cbar = (Z_L + Z_R) / (rho_L + rho_R),
// with Z = rho c0 of each side's material; with one material (Z_L = Z_R up to rho) it is the
// zhang_limited state again.
// The pair functions below work with the jumps dU = U_L - U_R and dP = P_L - P_R: both are the
// same seen from a or from b, so P* is symmetric in (a, b) and the pair forces cancel.

#include <cmath>

#include "seiche/core/vec.hpp"
#include "seiche/physics/eos_tait.hpp"

namespace seiche {

enum class RiemannSolverKind { ZhangLimited, ParshikovMedin };

struct RiemannStar {
  real u;  // U*, along e_ab
  real p;  // P*
};

// beta of Zhang et al. (2017), eq. (11): eta max(dU, 0) bounded by the sound speed.
SEICHE_HD inline real zhang_limiter(real dU, real c0, real eta) { return smin(eta * smax(dU, real(0)), c0); }

// The star state of Zhang et al. (2017), eqs. (7) and (10), from the two sides' states.
SEICHE_HD inline RiemannStar riemann_star_zhang(real rho_L, real U_L, real P_L, real rho_R, real U_R, real P_R,
                                                real c0, real eta) {
  const real rhobar = real(0.5) * (rho_L + rho_R), dU = U_L - U_R;
  return {real(0.5) * (U_L + U_R) + real(0.5) * (P_L - P_R) / (rhobar * c0),
          real(0.5) * (P_L + P_R) + real(0.5) * rhobar * zhang_limiter(dU, c0, eta) * dU};
}

// The acoustic contact state of Parshikov & Medin (2002) with impedances Z = rho c.
SEICHE_HD inline RiemannStar riemann_star_parshikov_medin(real Z_L, real U_L, real P_L, real Z_R, real U_R, real P_R) {
  const real inv = real(1) / (Z_L + Z_R);
  return {(Z_L * U_L + Z_R * U_R + P_L - P_R) * inv, (Z_R * P_L + Z_L * P_R + Z_L * Z_R * (U_L - U_R)) * inv};
}

// dU = U_L - U_R = (u_a - u_b) . e_ab = -u_ab.r_ab / r (> 0 when a and b close in); zero for
// the particle itself (r = 0). `mirror` = 1 against a wall particle whose right state is the
// mirrored velocity U_R = 2 u_w.e_ab - U_L (Zhang et al. 2017, sec. 3.3): the jump doubles.
SEICHE_HD inline real riemann_velocity_jump(real u_ab_dot_r_ab, real r, real mirror) {
  return -(real(1) + mirror) * u_ab_dot_r_ab / smax(r, real(1e-30));
}

// Zhang et al. (2017): P* and U_L - U* from the jumps, rhobar = (rho_a + rho_b)/2.
SEICHE_HD inline real zhang_star_pressure(real P_L, real P_R, real rhobar, real dU, real c0, real eta) {
  return real(0.5) * (P_L + P_R) + real(0.5) * rhobar * zhang_limiter(dU, c0, eta) * dU;
}
SEICHE_HD inline real zhang_left_minus_star(real dU, real dP, real rhobar, real c0) {
  return real(0.5) * dU - real(0.5) * dP / (rhobar * c0);
}

// Parshikov & Medin (2002): P* and U_L - U* from the jumps and the impedances.
SEICHE_HD inline real parshikov_star_pressure(real Z_L, real Z_R, real P_L, real P_R, real dU) {
  return (Z_R * P_L + Z_L * P_R + Z_L * Z_R * dU) / (Z_L + Z_R);
}
SEICHE_HD inline real parshikov_left_minus_star(real Z_L, real Z_R, real dU, real dP) {
  return (Z_R * dU - dP) / (Z_L + Z_R);
}

// Two materials (Rezavand et al. 2020): P* with each side's impedance Z = rho c0 and Zhang's limiter;
// U_L - U* is parshikov_left_minus_star(Z_L, Z_R, dU, dP).
SEICHE_HD inline real zhang_two_material_star_pressure(real Z_L, real Z_R, real rho_L, real rho_R, real P_L, real P_R,
                                                       real dU, real eta) {
  const real Zs = Z_L + Z_R;
  const real cbar = Zs / (rho_L + rho_R);
  const real beta = zhang_limiter(dU, cbar, eta) / cbar;
  return (Z_R * P_L + Z_L * P_R + Z_L * Z_R * beta * dU) / Zs;
}

// The pressure jump dP = P_L - P_R = p_a - p_b that U* takes. With `hydro_rho0` = rho0 (the
// option sph.riemann_hydrostatic_correction) its hydrostatic part rho0 g.(x_a - x_b) is taken
// out, g.dx = g.(x_a - x_b), as Fourtakas et al. (2019) take it out of delta-SPH's diffusion:
// the term of U* in (P_L - P_R) / (2 rhobar c0) is a density diffusion, and in still water, where
// the support is cut by the free surface, the hydrostatic jump's sum is not zero. hydro_rho0 = 0:
// the jump as published (then exactly p_a - p_b).
SEICHE_HD inline real riemann_pressure_jump(real p_a, real p_b, real hydro_rho0, real g_dot_dx) {
  return (p_a - p_b) - hydro_rho0 * g_dot_dx;
}

// Continuity (Zhang et al. 2017, eq. 8): the increment of d rho_a/dt from one pair;
// e_dot_gradW = e_ab . grad_a W_ab = -F(r) r (>= 0).
SEICHE_HD inline real riemann_continuity_term(real rho_a, real V_b, real left_minus_star, real e_dot_gradW) {
  return real(2) * rho_a * V_b * left_minus_star * e_dot_gradW;
}

// Momentum (Zhang et al. 2017, eq. 9): the factor f so that du_a/dt += f grad_a W_ab.
SEICHE_HD inline real riemann_pressure_factor(real m_b, real p_star, real rho_a, real rho_b) {
  return real(-2) * m_b * p_star / (rho_a * rho_b);
}

// Sound speed of the Tait equation at density rho: c^2 = dp/drho = c0^2 (rho/rho0)^(gamma-1).
SEICHE_HD inline real tait_sound_speed(const TaitEOS& eos, real rho) {
  const real x = rho / eos.rho0;
  if (eos.gamma == real(7)) return eos.c0 * x * x * x;  // the common case, without pow()
  return eos.c0 * std::pow(x, real(0.5) * (eos.gamma - real(1)));
}

}  // namespace seiche
