// Free-surface detection (boundaries/free_surface.hpp): on a 2-D lattice block with a floor of
// wall particles, the three criteria flag the top row (and the columns of open sides) and nothing
// else: not the interior, not the row next to the wall (walls count as volume), not the row
// under the top one. The indicators take the values quoted in physics/free_surface.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "block_lattice.hpp"
#include "seiche/boundaries/free_surface.hpp"
#include "seiche/kernels/kernel.hpp"
#include "seiche/kernels/wendland.hpp"
#include "seiche/physics/free_surface.hpp"

using namespace seiche;
using seiche::test::make_block;

namespace {

constexpr double kDp = 0.02, kH = 1.5 * kDp, kSupport = 2 * kH;  // Wendland C2, h = 1.5 dp
constexpr int kNx = 16, kNy = 10;

struct Extremes {
  double top_max = -1e30, below_top_min = 1e30, inner_min = 1e30, inner_max = -1e30, bottom_min = 1e30;
};

// The indicator over the rows of interest, in a periodic block (no sides).
Extremes indicator_rows(FreeSurfaceCriterion c) {
  auto b = make_block(kNx, kNy, kDp, kSupport, 3, true);
  std::vector<real> ind;
  free_surface_indicator(b.cells, b.ps, KernelKind::WendlandC2, real(kH), c, ind);
  Extremes e;
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    if (!b.ps.is_fluid(i)) continue;
    const int j = b.row(i);
    const double v = ind[i];
    if (j == kNy - 1) e.top_max = std::max(e.top_max, v);
    if (j == kNy - 2) e.below_top_min = std::min(e.below_top_min, v);
    if (j == 0) e.bottom_min = std::min(e.bottom_min, v);
    if (j >= 0 && j <= kNy - 4) {  // a full support (walls included)
      e.inner_min = std::min(e.inner_min, v);
      e.inner_max = std::max(e.inner_max, v);
    }
  }
  return e;
}

// div r = -sum_b V_b r_ab^2 F(r_ab) of a particle with `above` lattice rows over it and full rows
// below, summed directly over the lattice with the kernel alone: the reference of the top row
// (above = 0) and of the row under it (above = 1).
double half_lattice_div_r(int above) {
  WendlandC2<2> kern(static_cast<real>(kH));
  const int reach = static_cast<int>(kSupport / kDp) + 1;
  double s = 0;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= above; ++j) {
      const double r2 = (i * i + j * j) * kDp * kDp;
      if ((i == 0 && j == 0) || r2 >= kSupport * kSupport) continue;
      s -= kDp * kDp * r2 * double(kern.F(static_cast<real>(std::sqrt(r2))));
    }
  return s;
}

// Flags of a block; returns the number of wrong flags and prints each.
int wrong_flags(bool periodic_x, FreeSurfaceCriterion c) {
  auto b = make_block(kNx, kNy, kDp, kSupport, 3, periodic_x);
  FreeSurfaceSettings s;
  s.criterion = c;
  s.threshold = default_free_surface_threshold(c, 2);
  std::vector<std::uint8_t> flags;
  detect_free_surface(b.cells, b.ps, KernelKind::WendlandC2, real(kH), s, flags);
  EXPECT_EQ(flags.size(), b.ps.size());
  int wrong = 0, flagged = 0;
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    const int col = b.col(i), row = b.row(i);
    bool expected = false;
    if (b.ps.is_fluid(i)) expected = row == kNy - 1 || (!periodic_x && (col == 0 || col == kNx - 1));
    flagged += flags[i];
    if (bool(flags[i]) != expected) {
      ++wrong;
      ADD_FAILURE() << "particle at column " << col << ", row " << row << (b.ps.is_fluid(i) ? " (fluid)" : " (wall)")
                    << ": flagged " << int(flags[i]) << ", expected " << expected;
    }
  }
  EXPECT_EQ(flagged, periodic_x ? kNx : kNx + 2 * (kNy - 1));
  return wrong;
}

}  // namespace

TEST(FreeSurface, DivergenceIndicatorOnALatticeBlock) {
  const Extremes e = indicator_rows(FreeSurfaceCriterion::Divergence);
  std::printf("div r: top %.4f, below top %.4f, bottom %.4f, interior %.4f..%.4f\n", e.top_max, e.below_top_min,
              e.bottom_min, e.inner_min, e.inner_max);
  // Inside (the floor counting as volume) div r = 2 up to the lattice error of the kernel's
  // moment: measured 1.9948 everywhere inside and on the row next to the floor (-0.26%). The top
  // row and the one below against the direct half-lattice sums (1.2419 and 1.8208, the header's
  // 1.24 and 1.82; threshold 1.5), to single-precision round-off of some 30 terms.
  const double top = half_lattice_div_r(0), below = half_lattice_div_r(1), full = half_lattice_div_r(1000);
  std::printf("half-lattice sums: top %.4f, below top %.4f, full %.4f\n", top, below, full);
  EXPECT_NEAR(e.inner_min, full, 1e-4);
  EXPECT_NEAR(e.inner_max, full, 1e-4);
  EXPECT_NEAR(e.inner_min, 2.0, 0.01);
  EXPECT_NEAR(e.bottom_min, 2.0, 0.01);
  EXPECT_NEAR(e.top_max, top, 1e-4);
  EXPECT_NEAR(e.below_top_min, below, 1e-4);
  EXPECT_LT(e.top_max, 1.5);  // flagged (the default threshold)
  EXPECT_GT(e.below_top_min, 1.5);
}

TEST(FreeSurface, EigenvalueIndicatorOnALatticeBlock) {
  const Extremes e = indicator_rows(FreeSurfaceCriterion::Eigenvalue);
  std::printf("lambda_min: top %.4f, below top %.4f, bottom %.4f, interior %.4f..%.4f\n", e.top_max, e.below_top_min,
              e.bottom_min, e.inner_min, e.inner_max);
  // Inside lambda = 1 (the correction matrix of a full support is the identity): measured
  // 0.9974; top row 0.4987, the row below 0.8424 (header: about 0.5 and 0.85; threshold 0.75).
  EXPECT_NEAR(e.inner_min, 1.0, 0.01);
  EXPECT_NEAR(e.inner_max, 1.0, 0.01);
  EXPECT_NEAR(e.bottom_min, 1.0, 0.01);
  EXPECT_NEAR(e.top_max, 0.5, 0.03);
  EXPECT_NEAR(e.below_top_min, 0.85, 0.03);
}

TEST(FreeSurface, DivergenceFlagsTheTopRowOnly) {
  EXPECT_EQ(wrong_flags(true, FreeSurfaceCriterion::Divergence), 0);
}
TEST(FreeSurface, DivergenceFlagsTheTopRowAndOpenSides) {
  EXPECT_EQ(wrong_flags(false, FreeSurfaceCriterion::Divergence), 0);
}
TEST(FreeSurface, EigenvalueFlagsTheTopRowOnly) {
  EXPECT_EQ(wrong_flags(true, FreeSurfaceCriterion::Eigenvalue), 0);
}
TEST(FreeSurface, EigenvalueFlagsTheTopRowAndOpenSides) {
  EXPECT_EQ(wrong_flags(false, FreeSurfaceCriterion::Eigenvalue), 0);
}

TEST(FreeSurface, MarroneFlagsTheTopRowOnly) {
  EXPECT_EQ(wrong_flags(true, FreeSurfaceCriterion::Marrone), 0);
}
TEST(FreeSurface, MarroneFlagsTheTopRowAndOpenSides) {
  EXPECT_EQ(wrong_flags(false, FreeSurfaceCriterion::Marrone), 0);
}

// A sheet one or two particles thick on the floor (the tip of a surge): its top row is at the
// surface although the floor fills much of its support; its lambda (0.50) lies between Marrone's
// bounds, and the scan region, which finds nothing above the sheet, flags every top particle
// and none below.
TEST(FreeSurface, MarroneFlagsASheetOnTheFloor) {
  for (int rows : {1, 2}) {
    auto b = make_block(kNx, rows, kDp, kSupport, 3, true);
    FreeSurfaceSettings s;
    s.criterion = FreeSurfaceCriterion::Marrone;
    s.threshold = default_free_surface_threshold(s.criterion, 2);
    std::vector<std::uint8_t> flags;
    detect_free_surface(b.cells, b.ps, KernelKind::WendlandC2, real(kH), s, flags);
    std::vector<real> lambda;
    free_surface_indicator(b.cells, b.ps, KernelKind::WendlandC2, real(kH), FreeSurfaceCriterion::Eigenvalue, lambda);
    int top = 0, flagged_top = 0, flagged_other = 0;
    double lmin = 1e30, lmax = -1e30;
    for (std::size_t i = 0; i < b.ps.size(); ++i) {
      const bool is_top = b.ps.is_fluid(i) && b.row(i) == rows - 1;
      top += is_top;
      (is_top ? flagged_top : flagged_other) += flags[i];
      if (is_top) {
        lmin = std::min(lmin, double(lambda[i]));
        lmax = std::max(lmax, double(lambda[i]));
      }
    }
    std::printf("sheet of %d row(s): lambda of the top row %.4f..%.4f\n", rows, lmin, lmax);
    EXPECT_EQ(top, kNx);
    EXPECT_EQ(flagged_top, kNx) << rows << " row(s)";
    EXPECT_EQ(flagged_other, 0) << rows << " row(s)";
  }
}

TEST(FreeSurface, MarroneScanRegion) {
  const Vec<2> n{real(0), real(1)};
  const real h = 1;
  const auto in = [&](double x, double y) { return in_marrone_scan_region<2>(Vec<2>{real(x), real(y)}, n, h); };
  EXPECT_TRUE(in(0, 1));       // on the normal, at T
  EXPECT_TRUE(in(0.3, 0.5));   // inside the cone: 0.3 + |0.5 - 1| < 1
  EXPECT_FALSE(in(0.9, 0.5));  // outside it: 0.9 + 0.5 > 1
  EXPECT_FALSE(in(0, -1));     // behind the particle
  EXPECT_FALSE(in(1, 0));      // beside it, along the surface
  EXPECT_TRUE(in(0, 1.8));     // beyond sqrt(2) h: within h of T
  EXPECT_FALSE(in(1.2, 1.2));  // beyond sqrt(2) h: |x - T| = 1.22 h
  // The region turns with the normal.
  const Vec<2> m{real(std::sqrt(0.5)), real(std::sqrt(0.5))};
  EXPECT_TRUE(in_marrone_scan_region<2>(Vec<2>{real(0.7), real(0.7)}, m, h));
  EXPECT_FALSE(in_marrone_scan_region<2>(Vec<2>{real(-0.2), real(1)}, m, h));  // 0.849 + |0.566 - 1| = 1.28
}

TEST(FreeSurface, WallsAreNeverFlaggedAndFluidAloneFlagsEveryEdge) {
  // Without the floor the bottom row is a free surface too (a block in the air).
  auto b = make_block(kNx, kNy, kDp, kSupport, 0, false);
  std::vector<std::uint8_t> flags;
  detect_free_surface(b.cells, b.ps, KernelKind::WendlandC2, real(kH), FreeSurfaceSettings{}, flags);
  int wrong = 0;
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    const int col = b.col(i), row = b.row(i);
    const bool edge = row == 0 || row == kNy - 1 || col == 0 || col == kNx - 1;
    wrong += bool(flags[i]) != edge;
  }
  EXPECT_EQ(wrong, 0);
}

TEST(FreeSurface, SmallestEigenvalueClosedForms) {
  // 2 x 2: eigenvalues of [[2, 1], [1, 2]] are 1 and 3; the symmetric part is used.
  Mat<2> A = Mat<2>::zero();
  A.m[0][0] = 2;
  A.m[1][1] = 2;
  A.m[0][1] = 0.5;
  A.m[1][0] = 1.5;
  EXPECT_NEAR(smallest_eigenvalue<2>(A), 1.0, 1e-6);
  // 3 x 3: [[4, 1, 0], [1, 3, 1], [0, 1, 2]] has eigenvalues 3 and 3 +- sqrt(3).
  Mat<3> B = Mat<3>::zero();
  const real v[3][3] = {{4, 1, 0}, {1, 3, 1}, {0, 1, 2}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) B.m[i][j] = v[i][j];
  EXPECT_NEAR(smallest_eigenvalue<3>(B), 3 - std::sqrt(3.0), 1e-5);
  // Diagonal: the smallest entry.
  Mat<3> C = Mat<3>::zero();
  C.m[0][0] = 0.7f;
  C.m[1][1] = 0.4f;
  C.m[2][2] = 0.9f;
  EXPECT_NEAR(smallest_eigenvalue<3>(C), 0.4, 1e-6);
}
