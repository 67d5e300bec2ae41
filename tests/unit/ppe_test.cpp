// The Laplacian of the pressure Poisson equation (physics/ppe.hpp), one row per particle as
// fluid_row of schemes/isph_pressure.hpp assembles it: on a lattice's interior the row sum_b c_ab (p_a - p_b)
// reproduces the Laplacian of a quadratic field and is zero for a linear one; where the
// support is cut (near the edge of the particle set) only the consistent form, with
// q = L^T sum_b c_ab (x_a - x_b), is still zero for a linear field.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

#include "seiche/kernels/kernel.hpp"
#include "seiche/neighbors/neighbor_loop.hpp"
#include "seiche/physics/operators.hpp"
#include "seiche/physics/ppe.hpp"
#include "test_lattice.hpp"

using namespace seiche;
using seiche::test::make_cloud;

namespace {

constexpr int kN = 24;
constexpr double kDp = 0.1, kH = 1.5 * kDp, kSupport = 2 * kH;  // Wendland C2

struct RowStats {
  double interior_min = 1e30, interior_max = -1e30;  // the row value where the support is full
  double edge_max_abs = 0;                           // |row| where the support is cut
  double interior_scale = 0, edge_scale = 0;         // max of sum_b |off_b (p_b - p_a)|: the size of the terms
};

// The Laplacian row of every particle applied to the field f, as in fluid_row (schemes/isph_pressure.hpp):
// off_b = -c_ab - V_b q . grad_a W_ab, diag = -sum_b off_b, row = diag p_a + sum_b off_b p_b.
RowStats laplacian_rows(PpeLaplacian form, double jitter, const std::function<double(double, double)>& f) {
  auto c = make_cloud<2>(kN, kDp, jitter, kSupport, false);
  const auto& ps = c.ps;
  const real eta2 = real(0.01 * kH * kH), support2 = real(kSupport * kSupport);
  RowStats st;
  WendlandC2<2> kern(static_cast<real>(kH));
  for (int cell = 0; cell < c.cells.cell_count(); ++cell) {
    NeighborRange<2> R[CellList<2>::max_ranges];
    const int nr = c.cells.neighbor_ranges(cell, R);
    for (std::uint32_t a = c.cells.begin(cell); a < c.cells.end(cell); ++a) {
      struct Pair {
        std::uint32_t b;
        real c;
        Vec<2> VgW;
      };
      std::vector<Pair> pairs;
      Mat<2> M = Mat<2>::zero();
      Vec<2> s_a = Vec<2>::zero();
      for_each_neighbor<2>(ps.pos[a], R, nr, ps.pos.data(), support2, [&](std::uint32_t b, const Vec<2>& dx, real r2) {
        if (b == a) return;
        const real F = kern.F(std::sqrt(r2));
        const Vec<2> gW = dx * F;
        const real V = ps.mass[b] / ps.rho[b];
        correction_matrix_add<2>(M, dx, gW, V);
        const real cab = ppe_laplacian_coefficient(ps.mass[b], ps.rho[a], ps.rho[b], r2 * F, r2, eta2);
        s_a += dx * cab;
        pairs.push_back({b, cab, gW * V});
      });
      Vec<2> q = Vec<2>::zero();
      if (form == PpeLaplacian::Consistent) q = ppe_consistency_vector<2>(correction_matrix_inverse<2>(M), s_a);
      const double pa = f(ps.pos[a][0], ps.pos[a][1]);
      double row = 0, scale = 0;
      for (const auto& pt : pairs) {
        const double off = ppe_offdiagonal<2>(pt.c, pt.VgW, q);
        const double dpb = f(ps.pos[pt.b][0], ps.pos[pt.b][1]) - pa;
        row += off * dpb;  // = diag p_a + sum_b off_b p_b
        scale += std::fabs(off * dpb);
      }
      // Full support: one support (plus the jitter) inside the edges.
      bool interior = true;
      for (int d = 0; d < 2; ++d)
        interior = interior && ps.pos[a][d] > kSupport + kDp && ps.pos[a][d] < kN * kDp - kSupport - kDp;
      if (interior) {
        st.interior_min = std::min(st.interior_min, row);
        st.interior_max = std::max(st.interior_max, row);
        st.interior_scale = std::max(st.interior_scale, scale);
      } else {
        st.edge_max_abs = std::max(st.edge_max_abs, std::fabs(row));
        st.edge_scale = std::max(st.edge_scale, scale);
      }
    }
  }
  return st;
}

const double kXc = 0.5 * kN * kDp, kYc = kXc;
double quadratic(double x, double y) { return (x - kXc) * (x - kXc) + 2 * (y - kYc) * (y - kYc) + 0.3 * (x - kXc); }
double linear(double x, double y) { return 3 + 2 * x - y; }

}  // namespace

TEST(PpeLaplacian, CoefficientByHand) {
  // c_ab = m_b 8/(rho_a + rho_b)^2 r.gradW / (r^2 + eta^2): 1e-2 * 8 / 4e6 * (-5) / (1e-4 + 1e-6).
  const double expected = 1e-2 * 8 / 4e6 * (-5) / (1e-4 + 1e-6);
  EXPECT_NEAR(ppe_laplacian_coefficient(real(1e-2), 1000, 1000, -5, real(1e-4), real(1e-6)), expected, 1e-6 * std::fabs(expected));
  // q = L^T s and off = -c - q . V gradW.
  Mat<2> L = Mat<2>::zero();
  L.m[0][0] = 1;
  L.m[0][1] = 2;
  L.m[1][0] = 3;
  L.m[1][1] = 4;
  const Vec<2> q = ppe_consistency_vector<2>(L, Vec<2>{{real(1), real(-1)}});
  EXPECT_FLOAT_EQ(q[0], 1 - 3);  // L^T (1, -1) = (L00 - L10, L01 - L11)
  EXPECT_FLOAT_EQ(q[1], 2 - 4);
  EXPECT_NEAR(ppe_offdiagonal<2>(-0.5, Vec<2>{{real(0.1), real(0.2)}}, q), 0.5 - (-2 * 0.1 - 2 * 0.2), 1e-7);
}

TEST(PpeLaplacian, QuadraticFieldOnTheInterior) {
  // lap(x'^2 + 2 y'^2 + 0.3 x') = 6. On a regular lattice both forms (the same inside) give
  // 5.909 (-1.5%) at every interior particle: the eta^2 = 0.01 h^2 regularisation
  // (r^2/(r^2 + eta^2) = 0.978 at r = dp) and the lattice error of the kernel's second moment.
  // A wrong factor in c_ab (e.g. 4 instead of 8) would give 3 or 12.
  for (const PpeLaplacian form : {PpeLaplacian::Morris, PpeLaplacian::Consistent}) {
    const RowStats s = laplacian_rows(form, 0.0, quadratic);
    std::printf("%s, quadratic: interior %.5f .. %.5f\n", form == PpeLaplacian::Morris ? "morris" : "consistent",
                s.interior_min, s.interior_max);
    EXPECT_NEAR(s.interior_min, 6.0, 0.03 * 6);
    EXPECT_NEAR(s.interior_max, 6.0, 0.03 * 6);
    EXPECT_LT(s.interior_max - s.interior_min, 1e-3 * 6);  // the same row everywhere inside
  }
}

TEST(PpeLaplacian, LinearFieldOnTheInteriorIsZero) {
  for (const PpeLaplacian form : {PpeLaplacian::Morris, PpeLaplacian::Consistent}) {
    const RowStats s = laplacian_rows(form, 0.0, linear);
    std::printf("%s, linear: interior |row| <= %.3g of the terms' %.3g\n", form == PpeLaplacian::Morris ? "morris" : "consistent",
                std::max(std::fabs(s.interior_min), std::fabs(s.interior_max)), s.interior_scale);
    // Cancels by the lattice's symmetry: round-off only (single precision, ~1e-7 per term).
    // Measured |row| <= 2.6e-5 (Morris), 2e-6 (consistent) against terms of 41.
    EXPECT_LT(std::max(std::fabs(s.interior_min), std::fabs(s.interior_max)), 1e-5 * s.interior_scale);
  }
}

TEST(PpeLaplacian, ConsistentFormIsExactForLinearFieldsWhereTheSupportIsCut) {
  for (const double jitter : {0.0, 0.15}) {
    SCOPED_TRACE(jitter);
    const RowStats consistent = laplacian_rows(PpeLaplacian::Consistent, jitter, linear);
    const RowStats morris = laplacian_rows(PpeLaplacian::Morris, jitter, linear);
    std::printf("jitter %.2f, linear near the edge: consistent |row| <= %.3g, morris %.3g (terms %.3g)\n", jitter,
                consistent.edge_max_abs, morris.edge_max_abs, morris.edge_scale);
    // Consistent: zero up to round-off on any particle set (measured |row| <= 6e-6 against
    // terms of 41-45). Morris: G . sum_b c_ab (x_a - x_b), of the size of the terms themselves
    // where a side of the support is missing (measured 18.5 regular, 19 jittered).
    EXPECT_LT(consistent.edge_max_abs, 1e-4 * consistent.edge_scale);
    EXPECT_GT(morris.edge_max_abs, 0.1 * morris.edge_scale);
    if (jitter > 0) {  // on a disordered set the consistent form stays exact inside too
      EXPECT_LT(std::max(std::fabs(consistent.interior_min), std::fabs(consistent.interior_max)),
                1e-4 * consistent.interior_scale);
    }
  }
}

// The missing-volume free surface (PpeSurface::MissingVolume): C_full, the coefficient sum of a full
// lattice, is what a lattice's interior particle sums, so that its air coefficient is zero; on the
// edge row of the lattice (the support cut by a straight surface one half-spacing beyond it)
// about a third of the coefficient is missing, and the air takes it.
TEST(PpeLaplacian, MissingVolumeAirCoefficient) {
  WendlandC2<2> kern(static_cast<real>(kH));
  const real eta2 = real(0.01 * kH * kH), support2 = real(kSupport * kSupport);
  const double full = ppe_full_lattice_sum<2>(kern, kDp, kSupport, 1.0, double(eta2));
  ASSERT_LT(full, 0);
  for (const double jitter : {0.0, 0.1}) {
    SCOPED_TRACE(jitter);
    auto c = make_cloud<2>(kN, kDp, jitter, kSupport, false);
    const auto& ps = c.ps;
    double interior_max = 0, edge_min = 1, edge_max = 0;
    for (int cell = 0; cell < c.cells.cell_count(); ++cell) {
      NeighborRange<2> R[CellList<2>::max_ranges];
      const int nr = c.cells.neighbor_ranges(cell, R);
      for (std::uint32_t a = c.cells.begin(cell); a < c.cells.end(cell); ++a) {
        double sum_c = 0;
        for_each_neighbor<2>(ps.pos[a], R, nr, ps.pos.data(), support2, [&](std::uint32_t b, const Vec<2>& dx, real r2) {
          if (b == a) return;
          sum_c += ppe_laplacian_coefficient(ps.mass[b], ps.rho[a], ps.rho[b], r2 * kern.F(std::sqrt(r2)), r2, eta2);
          (void)dx;
        });
        const double frac = ppe_air_coefficient(sum_c, full) / full;  // >= 0: the share of the support that is air
        EXPECT_GE(frac, 0.0);
        const double x = ps.pos[a][0], y = ps.pos[a][1];
        const double lo = kSupport + kDp, hi = kN * kDp - kSupport - kDp;
        if (x > lo && x < hi && y > lo && y < hi) interior_max = std::max(interior_max, frac);
        if (x < kDp && y > lo && y < hi) edge_min = std::min(edge_min, frac), edge_max = std::max(edge_max, frac);
      }
    }
    std::printf("jitter %.2f: air share, interior <= %.3g; edge row %.3g - %.3g\n", jitter, interior_max, edge_min, edge_max);
    if (jitter == 0) EXPECT_LT(interior_max, 1e-5) << "a full lattice has no missing volume";
    else EXPECT_LT(interior_max, 0.25) << "disorder leaves little room inside";
    // Measured: 0.339 on the lattice's edge row (the half-plane beyond it, less the particles on its
    // own line, which lie on the cut); 0.25 - 0.41 jittered by 0.1 dp.
    EXPECT_GT(edge_min, jitter == 0 ? 0.3 : 0.2);
    EXPECT_LT(edge_max, jitter == 0 ? 0.4 : 0.5);
  }
}
