#pragma once
// The viscous part of one particle's share of a pair, as WCSPH and Riemann SPH both take it: the
// artificial viscosity (Monaghan 1992) as a factor along grad W added to the pressure-gradient
// factor `f`, or the laminar viscosity (Morris et al. 1997, seed eq. 10) as a vector along the
// velocity difference, returned. i is the particle, j its partner: uv the velocity difference
// the viscous term sees (i - j; a no-slip Adami wall's side its ghost velocity), dx = x_i - x_j,
// q = r^2 F, visc_w the partner's weight (walls: 1 no-slip, 0 free slip). Multi: the pair of two
// materials' particles takes `avisc` = (alpha_I + alpha_J)/2 (c_I + c_J)/2 (speed scale 1) and
// each side's kinematic viscosity (mu = rho nu); else alpha, c0 and nu of the one material.

#include "seiche/core/config.hpp"
#include "seiche/core/vec.hpp"
#include "seiche/physics/viscosity_artificial.hpp"
#include "seiche/physics/viscosity_laminar.hpp"

namespace seiche {

struct ViscousConstants {
  real h, eta2;
  real alpha, c0;  // artificial viscosity (alpha 0 when off)
  real nu;         // laminar viscosity
};

template <int D, bool Laminar, bool Multi>
SEICHE_HD inline Vec<D> viscous_pair_term(const ViscousConstants& k, real visc_w, real m_j, real rho_i, real rho_j,
                                          const Vec<D>& uv, const Vec<D>& dx, real r2, real q, real avisc, real nu_i,
                                          real nu_j, real& f) {
  Vec<D> lam = Vec<D>::zero();
  if constexpr (Laminar) {
    if constexpr (Multi)
      lam = uv * (visc_w * laminar_viscosity_factor_mu(m_j, rho_i * nu_i, rho_j * nu_j, rho_i, rho_j, q, r2, k.eta2));
    else
      lam = uv * (visc_w * laminar_viscosity_factor(m_j, k.nu, rho_i, rho_j, q, r2, k.eta2));
  } else {
    if constexpr (Multi)
      f += visc_w * artificial_viscosity_factor(m_j, avisc, k.h, real(1), rho_i, rho_j, dot(uv, dx), r2, k.eta2);
    else
      f += visc_w * artificial_viscosity_factor(m_j, k.alpha, k.h, k.c0, rho_i, rho_j, dot(uv, dx), r2, k.eta2);
  }
  return lam;
}

}  // namespace seiche
