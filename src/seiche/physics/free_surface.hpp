#pragma once
// Free-surface indicators of one particle a, summed over all its neighbours b (wall particles
// count as volume, so that a wetted wall is not taken for a surface), V_b = m_b/rho_b:
//  - divergence of position (Lind et al. 2012, J. Comput. Phys. 231:1499, sec. 2.3):
//      div r_a = sum_b V_b (x_b - x_a) . grad_a W_ab = -sum_b V_b r_ab . grad_a W_ab,
//    D inside the fluid, about 1.2 (2-D) or 2.0 (3-D) on a lattice's top layer at h = 1.5 dp;
//  - smallest eigenvalue of B_a^-1 = sum_b V_b (x_b - x_a) (x) grad_a W_ab, the renormalisation
//    matrix of operators.hpp (Doring 2005; the first step of Marrone et al. 2010, Comput.
//    Methods Appl. Mech. Eng. 199:1527): 1 inside, about 0.5 on the top layer;
//  - Marrone et al. (2010) in full: lambda <= 0.2 is surface, lambda > 0.75 inside, and between
//    them a particle is at the surface when no neighbour (fluid or wall) lies in the scan region
//    on the side of its normal n = -L sum_b V_b grad_a W_ab / |...| (L = B_a, shifting.hpp):
//    the umbrella of `in_marrone_scan_region`. A particle whose support is cut both by a wall
//    and by the surface (the tip of a surge on the floor) is found by the scan although the
//    wall fills its eigenvalue.

#include <cmath>

#include "seiche/core/vec.hpp"

namespace seiche {

// The increment of div r_a from one pair; r_dot_gradW = r_ab . grad_a W_ab (<= 0).
SEICHE_HD inline real position_divergence_term(real V_b, real r_dot_gradW) { return -V_b * r_dot_gradW; }

// Smallest eigenvalue of the symmetric part of M (closed forms: 2 x 2 directly, 3 x 3 by the
// trigonometric method of Smith 1961).
template <int D>
SEICHE_HD inline real smallest_eigenvalue(const Mat<D>& M) {
  if constexpr (D == 2) {
    const real a = M.m[0][0], d = M.m[1][1], b = real(0.5) * (M.m[0][1] + M.m[1][0]);
    const real half = real(0.5) * (a - d);
    return real(0.5) * (a + d) - std::sqrt(half * half + b * b);
  } else {
    double A[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) A[i][j] = 0.5 * (double(M.m[i][j]) + double(M.m[j][i]));
    const double p1 = A[0][1] * A[0][1] + A[0][2] * A[0][2] + A[1][2] * A[1][2];
    const double q = (A[0][0] + A[1][1] + A[2][2]) / 3;
    if (p1 <= 1e-30 * (q * q + 1e-300))  // diagonal
      return static_cast<real>(std::fmin(A[0][0], std::fmin(A[1][1], A[2][2])));
    const double p2 = (A[0][0] - q) * (A[0][0] - q) + (A[1][1] - q) * (A[1][1] - q) + (A[2][2] - q) * (A[2][2] - q) + 2 * p1;
    const double p = std::sqrt(p2 / 6);
    double B[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) B[i][j] = (A[i][j] - (i == j ? q : 0.0)) / p;
    const double detB = B[0][0] * (B[1][1] * B[2][2] - B[1][2] * B[2][1]) -
                        B[0][1] * (B[1][0] * B[2][2] - B[1][2] * B[2][0]) +
                        B[0][2] * (B[1][0] * B[2][1] - B[1][1] * B[2][0]);
    const double rr = std::fmax(-1.0, std::fmin(1.0, 0.5 * detB));
    const double phi = std::acos(rr) / 3;
    return static_cast<real>(q + 2 * p * std::cos(phi + 2.0943951023931957));  // the smallest root
  }
}

// Marrone et al. (2010), eq. 14: does neighbour b, at r_ba = x_b - x_a, lie in the scan region of
// a particle a with unit normal n and smoothing length h? With T = x_a + h n, the region is
// the disc |x_b - T| < h beyond sqrt(2) h from a, and nearer a the cone
// |r_ba - (n . r_ba) n| + |n . (x_b - T)| < h.
template <int D>
SEICHE_HD inline bool in_marrone_scan_region(const Vec<D>& r_ba, const Vec<D>& n, real h) {
  const real along = dot(r_ba, n);
  const real r2 = norm2(r_ba);
  if (r2 >= 2 * h * h) {
    const real dT2 = r2 - 2 * h * along + h * h;  // |r_ba - h n|^2
    return dT2 < h * h;
  }
  const real tangential = std::sqrt(std::fmax(r2 - along * along, real(0)));
  return tangential + std::fabs(along - h) < h;
}

// The bounds of Marrone et al. (2010) on lambda: at or below the lower a particle is at the
// surface without a scan (a splash), above the upper it is inside.
constexpr real marrone_lambda_surface = real(0.2);
constexpr real marrone_lambda_inside = real(0.75);

}  // namespace seiche
