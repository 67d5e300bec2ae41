#pragma once
// Pressure Poisson equation of the projection method, seed eq. (22c):
//   div(grad p^{n+1} / rho)_a = div(u*)_a / dt,
// its left side with the Laplacian of seed eq. (10) (Morris et al. 1997; as in Cummins &
// Rudman 1999 and Shao & Lo 2003), one row per particle:
//   <div(grad p / rho)>_a = sum_b c_ab (p_a - p_b),
//   c_ab = m_b 8/(rho_a + rho_b)^2 r_ab . grad_a W_ab / (r_ab^2 + eta^2)       (<= 0),
// and its right side with the difference divergence of operators.hpp,
//   <div u*>_a = sum_b V_b (u*_b - u*_a) . grad_a W_ab.
// On a regular lattice's interior the Laplacian is exact for quadratic fields up to the
// lattice error of the kernel (tests/unit/ppe_test.cpp).

#include <cmath>

#include "seiche/core/vec.hpp"

namespace seiche {

// r_dot_gradW = r_ab . grad_a W_ab = F(r) r^2.
SEICHE_HD inline real ppe_laplacian_coefficient(real m_b, real rho_a, real rho_b, real r_dot_gradW, real r2,
                                                real eta2) {
  const real s = rho_a + rho_b;
  return m_b * real(8) / (s * s) * r_dot_gradW / (r2 + eta2);
}

// Where the support is cut (the free surface, the ends of walls) the Laplacian above is not
// zero for a linear field, and a hydrostatic column would not be a solution: the top layers
// drift. The consistent form subtracts the linear part with the renormalised gradient
// <grad p>_a = L_a sum_b V_b (p_b - p_a) grad_a W_ab (operators.hpp), in the manner of
// Schwaiger (2008) and Fatehi & Manzari (2011):
//   <lap p>_a = sum_b c_ab [(p_a - p_b) - (x_a - x_b) . <grad p>_a],
// which is exact for linear fields on any particle set and equals the plain form wherever
// sum_b c_ab (x_a - x_b) = 0 (a full, symmetric support). As one row:
//   coefficient of p_b (b != a): -c_ab - V_b q_a . grad_a W_ab,  q_a = L_a^T sum_b c_ab (x_a - x_b);
//   coefficient of p_a: minus the sum of those.
enum class PpeLaplacian { Consistent, Morris };

template <int D>
SEICHE_HD inline Vec<D> ppe_consistency_vector(const Mat<D>& L, const Vec<D>& sum_c_dx) {
  Vec<D> q = Vec<D>::zero();
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) q[i] += L.m[j][i] * sum_c_dx[j];
  return q;
}

// The free surface of the pressure equation (isph.surface_condition):
//  - Dirichlet: p = 0 on the particles the free-surface criterion flags (Lind et al. 2012); their
//    neighbours' rows drop them as known. A particle flagged inside the water (a hole in a
//    disordered patch) is a pocket held at p = 0, into which its neighbours are drawn;
//  - MissingVolume: every fluid particle is an unknown, and the part of its support that no
//    particle fills (fluid or wall) is taken as air at p = 0: the row gains the coefficient
//        c_air = min(0, C_full - sum_b c_ab)        (<= 0, as the c_ab),
//    C_full the sum of the c_ab over a full lattice of spacing dp, so that
//        sum_b c_ab (p_a - p_b) + c_air (p_a - 0) = div u*_a / dt;
//    and a flagged particle keeps its row without the divergence source (its support is cut, and
//    its divergence with it): its pressure is the mean of its neighbours' and the air's, weighted
//    by the coefficients. On the top layer of a lattice about half the support is air, so p = 0
//    lies about a spacing above the top particles, not on them; a flagged particle inside the
//    water, with little air in its support, takes about its neighbours' pressure.
enum class PpeSurface { Dirichlet, MissingVolume };

SEICHE_HD inline double ppe_air_coefficient(double sum_c, double full_sum) {
  const double missing = full_sum - sum_c;
  return missing < 0 ? missing : 0.0;
}

// C_full: the sum of the Laplacian coefficients of a particle with a full lattice of spacing dp
// around it, all of density rho0 and mass rho0 dp^D (K: a kernel of physics/kernels, with F(r)).
template <int D, class K>
double ppe_full_lattice_sum(const K& kern, double dp, double support, double rho0, double eta2) {
  const int n = static_cast<int>(support / dp) + 1, side = 2 * n + 1;
  int total = 1;
  for (int d = 0; d < D; ++d) total *= side;
  const double m = rho0 * [&] {
    double v = 1;
    for (int d = 0; d < D; ++d) v *= dp;
    return v;
  }();
  double sum = 0;
  for (int k = 0; k < total; ++k) {
    int rem = k;
    double r2 = 0;
    for (int d = 0; d < D; ++d) {
      const double x = (rem % side - n) * dp;
      rem /= side;
      r2 += x * x;
    }
    if (r2 == 0 || r2 >= support * support) continue;
    const real r = static_cast<real>(std::sqrt(r2));
    sum += ppe_laplacian_coefficient(static_cast<real>(m), static_cast<real>(rho0), static_cast<real>(rho0),
                                     static_cast<real>(r2) * kern.F(r), static_cast<real>(r2), static_cast<real>(eta2));
  }
  return sum;
}

// The off-diagonal coefficient of p_b in row a; V_gradW = V_b grad_a W_ab, q = 0 for the plain form.
template <int D>
SEICHE_HD inline double ppe_offdiagonal(double c_ab, const Vec<D>& V_gradW, const Vec<D>& q) {
  return -c_ab - double(dot(q, V_gradW));
}

}  // namespace seiche
