#pragma once
// Antisymmetric (momentum-conserving) pressure gradient, seed eq. (5) used in (12b):
// du_a/dt = - sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2) grad_a W_ab.
// With more than one material, the form of Colagrossi & Landrini (2003), J. Comput. Phys.
// 191:448, sec. 2: du_a/dt = - sum_b m_b (p_a + p_b)/(rho_a rho_b) grad_a W_ab, which weighs a
// neighbour by its volume m_b/rho_b, not by its density: across a density jump the first form
// leaves a force of order p (Delta rho/rho)^2 / h on each side (docs/formulations.md).
// Both factors are symmetric in (a, b) and grad_a W_ab antisymmetric, so pair forces cancel.

#include "seiche/core/config.hpp"

namespace seiche {

// p_over_rho2 = p / rho^2 of each particle, computed once per particle.
SEICHE_HD inline real pressure_gradient_factor(real m_b, real p_over_rho2_a, real p_over_rho2_b) {
  return -m_b * (p_over_rho2_a + p_over_rho2_b);
}

// -m_b (p_a + p_b)/(rho_a rho_b) from the same p/rho^2 of each particle.
SEICHE_HD inline real pressure_gradient_factor_interface(real m_b, real p_over_rho2_a, real p_over_rho2_b, real rho_a,
                                                         real rho_b) {
  return -m_b * (p_over_rho2_a * rho_a / rho_b + p_over_rho2_b * rho_b / rho_a);
}

}  // namespace seiche
