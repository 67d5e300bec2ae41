// Lind particle shifting (physics/shifting.hpp, schemes/shifting.cpp): no shift on a uniform
// periodic lattice; on a perturbed lattice repeated shifts reduce the disorder; at a surface
// particle the shift along the normal n = -grad C/|grad C| is removed; D = A h |u| dt.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "block_lattice.hpp"
#include "seiche/kernels/kernel.hpp"
#include "seiche/neighbors/neighbor_loop.hpp"
#include "seiche/physics/shifting.hpp"
#include "seiche/schemes/shifting.hpp"
#include "test_lattice.hpp"

using namespace seiche;
using seiche::test::make_block;
using seiche::test::make_cloud;

namespace {

constexpr double kDp = 0.1, kH = 1.5 * kDp, kSupport = 2 * kH;

ShiftingSettings lind(double A = 2) {
  ShiftingSettings s;
  s.model = ShiftingModel::Lind;
  s.kernel = KernelKind::WendlandC2;
  s.h = real(kH);
  s.dp = real(kDp);
  s.coefficient = real(A);
  return s;
}

// Disorder of a periodic cloud: the spread (standard deviation) of the nearest-neighbour
// distance over the particles, in units of dp, and the mean |grad C| (times dp).
struct Disorder {
  double nn_spread = 0, grad_c = 0;
};

template <class Cloud>
Disorder disorder(const Cloud& c) {
  const auto& ps = c.ps;
  std::vector<double> nn(ps.size(), 1e30);
  std::vector<double> gc(ps.size(), 0);
  WendlandC2<2> kern(static_cast<real>(kH));
  const real inv_W_dp = real(1) / kern.W(real(kDp));
  for (int cell = 0; cell < c.cells.cell_count(); ++cell) {
    NeighborRange<2> R[CellList<2>::max_ranges];
    const int nr = c.cells.neighbor_ranges(cell, R);
    for (std::uint32_t a = c.cells.begin(cell); a < c.cells.end(cell); ++a) {
      Vec<2> g = Vec<2>::zero();
      for_each_neighbor<2>(ps.pos[a], R, nr, ps.pos.data(), real(kSupport * kSupport),
                           [&](std::uint32_t b, const Vec<2>& dx, real r2) {
                             if (b == a) return;
                             nn[a] = std::min(nn[a], std::sqrt(double(r2)));
                             const real r = std::sqrt(r2);
                             g += concentration_gradient_term<2>(ps.mass[b] / ps.rho[b], kern.W(r), inv_W_dp, dx * kern.F(r));
                           });
      gc[a] = norm(g);
    }
  }
  double mean = 0, var = 0, g = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    mean += nn[i];
    g += gc[i];
  }
  mean /= double(ps.size());
  for (double v : nn) var += (v - mean) * (v - mean);
  return {std::sqrt(var / double(ps.size())) / kDp, g / double(ps.size()) * kDp};
}

}  // namespace

TEST(Shifting, DiffusivityAndConcentrationTermByHand) {
  // D = A h |u| dt = 2 * 0.15 * 0.8 * 1e-3.
  EXPECT_NEAR(shifting_diffusivity(2, real(0.15), real(0.8), real(1e-3)), 2.4e-4, 1e-10);
  EXPECT_EQ(shifting_diffusivity(2, real(0.15), 0, real(1e-3)), real(0));
  // grad C term: V_b (1 + 0.2 (W/W(dp))^4) gradW; at W = W(dp): 1.2 V_b gradW.
  const Vec<2> gW{{real(-3), real(4)}};
  const Vec<2> t = concentration_gradient_term<2>(real(0.01), real(2), real(0.5), gW);
  EXPECT_NEAR(t[0], -0.036, 1e-7);
  EXPECT_NEAR(t[1], 0.048, 1e-7);
  // At W = 2 W(dp): 1 + 0.2 * 16 = 4.2.
  const Vec<2> t2 = concentration_gradient_term<2>(real(0.01), real(4), real(0.5), gW);
  EXPECT_NEAR(t2[1], 0.04 * 4.2, 1e-6);
}

TEST(Shifting, LindShiftRemovesTheNormalComponentAtTheSurface) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 20; ++k) {
    const Vec<2> g{{real(5 * u(rng)), real(5 * u(rng))}};
    const real D = real(1e-3 * (1.5 + u(rng)));
    const Vec<2> inside = lind_shift<2>(D, g, Vec<2>::zero());
    EXPECT_NEAR(inside[0], -D * g[0], 1e-7);
    EXPECT_NEAR(inside[1], -D * g[1], 1e-7);
    // A unit normal of another direction: the shift keeps only its tangential part.
    const double th = 3.14159265 * u(rng);
    const Vec<2> n{{real(std::cos(th)), real(std::sin(th))}};
    const Vec<2> surf = lind_shift<2>(D, g, n);
    EXPECT_NEAR(dot(surf, n), 0, 1e-8);  // round-off of |dr| ~ 1e-2
    const Vec<2> tang{{-n[1], n[0]}};
    EXPECT_NEAR(dot(surf, tang), dot(inside, tang), 1e-8);
  }
  // 3-D: the tangential part is kept, the normal part removed.
  const Vec<3> g{{real(1), real(0.3), real(-2)}};
  const Vec<3> n{{real(0), real(0), real(1)}};
  const Vec<3> dr = lind_shift<3>(real(0.5), g, n);
  EXPECT_NEAR(dr[0], -0.5, 1e-6);
  EXPECT_NEAR(dr[1], -0.15, 1e-6);
  EXPECT_NEAR(dr[2], 0, 1e-6);
  // The Marrone normal: L = I and sum V grad W pointing into the fluid (down) give n = up.
  Mat<2> I = Mat<2>::zero();
  I.m[0][0] = I.m[1][1] = 1;
  const Vec<2> nu = surface_normal<2>(I, Vec<2>{{real(0), real(-3)}});
  EXPECT_NEAR(nu[0], 0, 1e-7);
  EXPECT_NEAR(nu[1], 1, 1e-7);
  EXPECT_EQ(norm(surface_normal<2>(I, Vec<2>::zero())), real(0));  // a full support: no normal
}

TEST(Shifting, NoShiftOnAUniformPeriodicLattice) {
  auto c = make_cloud<2>(20, kDp, 0.0, kSupport, true);
  for (std::size_t i = 0; i < c.ps.size(); ++i) c.ps.vel[i] = Vec<2>{{real(1), real(0.5)}};
  const auto before = c.ps.pos;
  const double dt = 0.02;  // D = 2 * 0.15 * 1.118 * 0.02 = 0.0067 m^2 = 0.3 h^2
  const ShiftStats st = shift_particles(c.cells, c.ps, lind(), dt);
  // grad C cancels by symmetry: round-off of sums of ~30 terms (single precision) times
  // D = A h |u| dt = 0.0067 m^2. Measured: largest shift 6.4e-8 m = 6.4e-7 dp; the first shift
  // of the perturbed lattice below is 0.08 dp.
  std::printf("uniform periodic lattice: largest shift %.3g m (%.3g dp), %zu surface particles\n", st.max_shift,
              st.max_shift / kDp, st.surface);
  EXPECT_LT(st.max_shift, 1e-6 * kDp);
  EXPECT_EQ(st.surface, 0u);
  double moved = 0;  // the positions themselves, not only the figure the pass reports
  for (std::size_t i = 0; i < c.ps.size(); ++i) {
    moved = std::max(moved, double(norm(c.ps.pos[i] - before[i])));
    EXPECT_NEAR(c.ps.vel[i][0], 1, 1e-6);  // a uniform velocity is not changed by the Taylor correction
    EXPECT_NEAR(c.ps.vel[i][1], 0.5, 1e-6);
  }
  EXPECT_LT(moved, 1e-6 * kDp);
}

TEST(Shifting, ReducesTheDisorderOfAPerturbedLattice) {
  auto c = make_cloud<2>(20, kDp, 0.15, kSupport, true, 21);
  for (std::size_t i = 0; i < c.ps.size(); ++i) c.ps.vel[i] = Vec<2>{{real(1), real(0)}};
  const Disorder d0 = disorder(c);
  const double dt = 0.01;  // D = 2 * 0.15 * 1 * 0.01 = 0.003 m^2 = 0.13 h^2
  std::vector<std::uint32_t> perm;
  ParticleSet<2>::PermuteScratch scratch;
  double first_max = 0;
  for (int k = 0; k < 10; ++k) {
    const ShiftStats st = shift_particles(c.cells, c.ps, lind(), dt);
    if (k == 0) first_max = st.max_shift;
    for (auto& x : c.ps.pos)  // back into the period
      for (int d = 0; d < 2; ++d) x[d] = real(std::fmod(double(x[d]) + 20 * kDp, 20 * kDp));
    c.cells.bin(c.ps.pos, perm);
    c.ps.permute(perm, scratch);
  }
  const Disorder d1 = disorder(c);
  std::printf("perturbed lattice: nn-distance spread %.4f -> %.4f dp, mean |grad C| dp %.4f -> %.4f; first shift %.3g dp\n",
              d0.nn_spread, d1.nn_spread, d0.grad_c, d1.grad_c, first_max / kDp);
  EXPECT_GT(first_max, 1e-3 * kDp);  // it did move
  EXPECT_LT(first_max, 0.2 * kDp);   // and by less than the perturbation
  // Measured after 10 shifts: mean |grad C| dp 0.108 -> 0.0070 (x 0.065), spread of the
  // nearest-neighbour distance 0.074 -> 0.0155 dp (x 0.21); a shift of the wrong sign grows both.
  EXPECT_LT(d1.grad_c, 0.25 * d0.grad_c);
  EXPECT_LT(d1.nn_spread, 0.5 * d0.nn_spread);
}

TEST(Shifting, SurfaceParticlesMoveAlongTheSurfaceOnly) {
  // A lattice block on a floor, periodic in x: grad C is vertical on each row by symmetry. The
  // top row is at the free surface: its shift, all along the normal, is removed and it does
  // not move. The row below is not at the surface (div r = 1.82 > 1.5) and moves up.
  auto b = make_block(12, 8, kDp, kSupport, 3, true, 1000);
  for (std::size_t i = 0; i < b.ps.size(); ++i)
    if (b.ps.is_fluid(i)) b.ps.vel[i] = Vec<2>{{real(1), real(0)}};
  const auto before = b.ps.pos;
  const ShiftStats st = shift_particles(b.cells, b.ps, lind(), 0.01);
  EXPECT_EQ(st.surface, 12u);
  double top_dy = 0, below_dy = 1e30, top_dx = 0, bottom_dy = 0;
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    if (!b.ps.is_fluid(i)) {
      EXPECT_EQ(b.ps.pos[i][1], before[i][1]);  // walls do not shift
      continue;
    }
    const int row = static_cast<int>(std::floor(before[i][1] / kDp));
    const double dy = double(b.ps.pos[i][1]) - before[i][1], dx = double(b.ps.pos[i][0]) - before[i][0];
    if (row == 7) {
      EXPECT_EQ(b.ps.free_surface[i], 1);
      top_dy = std::max(top_dy, std::fabs(dy));
      top_dx = std::max(top_dx, std::fabs(dx));
    } else {
      EXPECT_EQ(b.ps.free_surface[i], 0);
    }
    if (row == 6) below_dy = std::min(below_dy, dy);
    if (row == 0) bottom_dy = std::max(bottom_dy, std::fabs(dy));
  }
  // Measured: top row 0 m exactly, the row below moves up by >= 2.3e-3 m = 0.023 dp, the
  // bottom row by <= 4e-9 m.
  std::printf("block: top row |dy| <= %.3g, |dx| <= %.3g; row below moves up >= %.3g; bottom row |dy| <= %.3g (m)\n",
              top_dy, top_dx, below_dy, bottom_dy);
  EXPECT_LT(top_dy, 1e-6 * kDp);
  EXPECT_LT(top_dx, 1e-6 * kDp);
  EXPECT_GT(below_dy, 1e-3 * kDp);
  EXPECT_LT(bottom_dy, 1e-5 * kDp);  // the floor counts as volume: no shift off the wall
}

TEST(Shifting, SurfaceParticlesKeepTheirTangentialShift) {
  // The normal was once -grad C/|grad C|, parallel to the shift itself, so that nothing was left
  // of it at the surface (the displaced particle below moved by 0 m); it is now the Marrone et
  // al. (2010) normal from the renormalised kernel gradient (physics/shifting.hpp).
  // The top row of a block on a floor, periodic in x; one top-row particle displaced along the
  // surface by 0.2 dp. Lind's shift moves it back toward its site, along the surface.
  auto b = make_block(12, 8, kDp, kSupport, 3, true, 1000);
  std::size_t moved = b.ps.size();
  for (std::size_t i = 0; i < b.ps.size(); ++i) {
    if (!b.ps.is_fluid(i)) continue;
    b.ps.vel[i] = Vec<2>{{real(1), real(0)}};
    if (b.row(i) == 7 && b.col(i) == 5) moved = i;
  }
  ASSERT_LT(moved, b.ps.size());
  b.ps.pos[moved][0] += real(0.2 * kDp);
  seiche::test::rebin(b);
  for (std::size_t i = 0; i < b.ps.size(); ++i)
    if (b.ps.is_fluid(i) && std::fabs(double(b.ps.pos[i][0]) - 5.7 * kDp) < 1e-6 && b.row(i) == 7) moved = i;
  const double x0 = b.ps.pos[moved][0];
  shift_particles(b.cells, b.ps, lind(), 0.01);
  ASSERT_EQ(b.ps.free_surface[moved], 1);
  const double dx = double(b.ps.pos[moved][0]) - x0;
  std::printf("displaced surface particle: dx = %.3g m\n", dx);
  EXPECT_LT(dx, -1e-3 * kDp);  // back toward x = 5.5 dp
}
