#pragma once
// SPH differential operators on one pair (a, b), V_b = m_b / rho_b, grad W = grad_a W_ab:
//   difference gradient   <grad f>_a = sum_b V_b (f_b - f_a) grad W          (seed eq. 4)
//   symmetric gradient    <grad f>_a = sum_b V_b (f_a + f_b) grad W          (seed eq. 8, with
//   difference divergence <div u>_a  = sum_b V_b (u_b - u_a) . grad W         these two skew-adjoint)
//   correction matrix     L_a^-1     = sum_b V_b (x_b - x_a) (x) grad W      (Bonet & Lok 1999)
// A corrected gradient L_a <grad f>_a is exact for linear fields on any particle distribution.

#include "seiche/core/vec.hpp"
#include "seiche/physics/free_surface.hpp"

namespace seiche {

template <int D>
SEICHE_HD inline Vec<D> gradient_difference_term(real V_b, real f_b_minus_f_a, const Vec<D>& gradW) {
  return gradW * (V_b * f_b_minus_f_a);
}

template <int D>
SEICHE_HD inline Vec<D> gradient_symmetric_term(real V_b, real f_a, real f_b, const Vec<D>& gradW) {
  return gradW * (V_b * (f_a + f_b));
}

template <int D>
SEICHE_HD inline real divergence_difference_term(real V_b, const Vec<D>& u_b_minus_u_a, const Vec<D>& gradW) {
  return V_b * dot(u_b_minus_u_a, gradW);
}

// dx = x_a - x_b, so x_b - x_a = -dx.
template <int D>
SEICHE_HD inline void correction_matrix_add(Mat<D>& M, const Vec<D>& dx, const Vec<D>& gradW, real V_b) {
  add_outer(M, -dx, gradW, V_b);
}

// The inverse used by corrected gradients; the identity where the matrix is near singular
// (isolated particles), which falls back to the uncorrected gradient.
template <int D>
SEICHE_HD inline Mat<D> correction_matrix_inverse(const Mat<D>& M) {
  Mat<D> L;
  invert(M, L, real(1e-3));
  return L;
}

// The same where the support is full enough: M^-1 where the smallest eigenvalue of M's symmetric
// part is at least min_eigenvalue, else the identity (the gradient as it stands). On a lattice
// the eigenvalue is 1 inside and about 0.5 on the top layer; a thin jet, a splash or a particle
// that has come off the water has less, and there M^-1 multiplies the gradient across the thin
// direction by the inverse of that eigenvalue. min_eigenvalue <= 0: correction_matrix_inverse.
template <int D>
SEICHE_HD inline Mat<D> correction_matrix_inverse_where_filled(const Mat<D>& M, real min_eigenvalue) {
  if (min_eigenvalue > 0 && !(smallest_eigenvalue<D>(M) >= min_eigenvalue)) return Mat<D>::identity();
  return correction_matrix_inverse<D>(M);
}

}  // namespace seiche
