#pragma once
// Laminar viscosity of Morris, Fox & Zhu (1997), seed eq. (10):
// du_a/dt += sum_b m_b (mu_a + mu_b)/(rho_a rho_b) (r_ab . grad_a W_ab)/(r^2 + eta^2) u_ab,
// with mu = rho nu.
//
// On a lattice of spacing dp the operator applied to a quadratic field is not exact: the
// regularisation eta^2 = 0.01 h^2 and the kernel's discrete moments make it
//   M = -(1/D) sum_b dp^D (r_b . grad W_b) r_b^2 / (r_b^2 + eta^2)
// times the Laplacian instead of once: M = 0.981 for Wendland C4 at h = 2 dp, 0.985 for Wendland
// C2 at h = 1.5 dp or 2 dp, 1.000 for the cubic spline at h = 1.3 dp (2-D). The bias does not shrink
// as dp does at a fixed h/dp: a viscosity 1.9 % low at every resolution. The lattice correction
// (fluid.viscosity_correction = "lattice") divides the operator by M, a constant of the kernel,
// h/dp and the dimension, so the pair forces stay antisymmetric and momentum is conserved.

#include <cmath>

#include "seiche/core/vec.hpp"
#include "seiche/kernels/kernel.hpp"

namespace seiche {

// Returns the factor f so that du_a/dt += f u_ab.
SEICHE_HD inline real laminar_viscosity_factor(real m_b, real nu, real rho_a, real rho_b,
                                               real r_dot_gradW, real r2, real eta2) {
  return m_b * nu * (rho_a + rho_b) / (rho_a * rho_b) * r_dot_gradW / (r2 + eta2);
}

// The same with each particle's own dynamic viscosity mu = rho nu (two materials): the factor of
// m_b (mu_a + mu_b)/(rho_a rho_b), seed eq. (10) as it stands.
SEICHE_HD inline real laminar_viscosity_factor_mu(real m_b, real mu_a, real mu_b, real rho_a, real rho_b,
                                                  real r_dot_gradW, real r2, real eta2) {
  return m_b * (mu_a + mu_b) / (rho_a * rho_b) * r_dot_gradW / (r2 + eta2);
}

// The lattice moment M above, for kernel `kern` (F(r) = W'(r)/r) on the lattice of spacing dp
// around a lattice point, in double precision.
template <int D, class K>
double laminar_lattice_moment(const K& kern, double dp, double support, double eta2) {
  const int n = static_cast<int>(std::ceil(support / dp));
  const double vol = std::pow(dp, D);
  double sum = 0;
  int idx[3] = {-n, -n, D == 3 ? -n : 0};
  for (idx[0] = -n; idx[0] <= n; ++idx[0])
    for (idx[1] = -n; idx[1] <= n; ++idx[1])
      for (idx[2] = (D == 3 ? -n : 0); idx[2] <= (D == 3 ? n : 0); ++idx[2]) {
        const double r2 = dp * dp * (double(idx[0]) * idx[0] + double(idx[1]) * idx[1] + double(idx[2]) * idx[2]);
        if (r2 == 0 || r2 >= support * support) continue;
        const double F = static_cast<double>(kern.F(static_cast<real>(std::sqrt(r2))));
        sum += vol * r2 * F * r2 / (r2 + eta2);
      }
  return -sum / D;
}

// M for a kernel of kind k at h = h_over_dp dp in dimension dim, with the eta^2 = 0.01 h^2 of the
// schemes (M does not depend on dp itself).
inline double laminar_lattice_moment(KernelKind k, double h_over_dp, int dim) {
  const real h = static_cast<real>(h_over_dp);
  const double support = kernel_support_factor(k) * h_over_dp, eta2 = 0.01 * h_over_dp * h_over_dp;
  if (dim == 3) return with_kernel<3>(k, h, [&](const auto& kern) { return laminar_lattice_moment<3>(kern, 1.0, support, eta2); });
  return with_kernel<2>(k, h, [&](const auto& kern) { return laminar_lattice_moment<2>(kern, 1.0, support, eta2); });
}

// The factor the schemes apply to nu in the operator: 1/M with the lattice correction, else 1.
inline real laminar_scale(bool lattice_correction, KernelKind k, double h_over_dp, int dim) {
  return lattice_correction ? static_cast<real>(1.0 / laminar_lattice_moment(k, h_over_dp, dim)) : real(1);
}

}  // namespace seiche
