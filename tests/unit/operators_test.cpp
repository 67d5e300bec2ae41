// SPH operators: exactness on linear fields (interior of a regular lattice; corrected
// gradient on any distribution) and skew-adjointness of gradient and divergence [seed eq. 8].
#include <gtest/gtest.h>

#include <random>

#include "seiche/kernels/kernel.hpp"
#include "seiche/neighbors/neighbor_loop.hpp"
#include "seiche/physics/operators.hpp"
#include "test_lattice.hpp"

using namespace seiche;
using seiche::test::make_cloud;

namespace {

struct Result {
  double max_err_plain = 0;      // uncorrected difference gradient vs exact
  double max_err_corrected = 0;  // corrected gradient vs exact
  double max_err_div = 0;        // corrected divergence of a linear vector field vs trace
};

// Gradient of f = 3 + G.x and divergence of u = A x at particles at least one support away
// from the edges of a non-periodic cloud.
template <int D>
Result linear_field_errors(double jitter, KernelKind kind, double h_over_dp) {
  const double dp = 0.1, h = h_over_dp * dp;
  const double support = kernel_support_factor(kind) * h;
  const int n = D == 2 ? 30 : 16;
  auto c = make_cloud<D>(n, dp, jitter, support, false);
  Vec<D> G, Arow[D];
  for (int d = 0; d < D; ++d) {
    G[d] = real(0.5 + d);
    for (int e = 0; e < D; ++e) Arow[d][e] = real(d == e ? 1.0 + d : 0.25 * (d - e));
  }
  double trace = 0;
  for (int d = 0; d < D; ++d) trace += Arow[d][d];
  auto f = [&](const Vec<D>& x) { return real(3) + dot(G, x); };
  auto u = [&](const Vec<D>& x) {
    Vec<D> r;
    for (int d = 0; d < D; ++d) r[d] = dot(Arow[d], x);
    return r;
  };
  Result res;
  const auto& ps = c.ps;
  with_kernel<D>(kind, static_cast<real>(h), [&](const auto& kern) {
    for (int cell = 0; cell < c.cells.cell_count(); ++cell) {
      NeighborRange<D> R[CellList<D>::max_ranges];
      const int nr = c.cells.neighbor_ranges(cell, R);
      for (std::uint32_t a = c.cells.begin(cell); a < c.cells.end(cell); ++a) {
        bool interior = true;
        for (int d = 0; d < D; ++d)
          interior = interior && ps.pos[a][d] > support + dp && ps.pos[a][d] < n * dp - support - dp;
        if (!interior) continue;
        Vec<D> grad = Vec<D>::zero(), gdiv[D];
        for (int d = 0; d < D; ++d) gdiv[d] = Vec<D>::zero();
        Mat<D> M = Mat<D>::zero();
        for_each_neighbor<D>(ps.pos[a], R, nr, ps.pos.data(), real(support * support),
                             [&](std::uint32_t b, const Vec<D>& dx, real r2) {
                               const Vec<D> gW = dx * kern.F(std::sqrt(r2));
                               const real V = ps.mass[b] / ps.rho[b];
                               grad += gradient_difference_term<D>(V, f(ps.pos[b]) - f(ps.pos[a]), gW);
                               for (int d = 0; d < D; ++d)
                                 gdiv[d] += gradient_difference_term<D>(V, u(ps.pos[b])[d] - u(ps.pos[a])[d], gW);
                               correction_matrix_add<D>(M, dx, gW, V);
                             });
        const Mat<D> L = correction_matrix_inverse<D>(M);
        const Vec<D> gc = L * grad;
        double div = 0;
        for (int d = 0; d < D; ++d) div += (L * gdiv[d])[d];
        for (int d = 0; d < D; ++d) {
          res.max_err_plain = std::max(res.max_err_plain, std::fabs(double(grad[d] - G[d])) / norm(G));
          res.max_err_corrected = std::max(res.max_err_corrected, std::fabs(double(gc[d] - G[d])) / norm(G));
        }
        res.max_err_div = std::max(res.max_err_div, std::fabs(div - trace) / trace);
      }
    }
  });
  return res;
}

// Round-off of the arithmetic: relative 1e-5 in single precision, 1e-12 in double.
constexpr double roundoff = sizeof(real) == 4 ? 2e-5 : 1e-11;

}  // namespace

TEST(Operators, LinearGradientOnRegularLatticeInterior) {
  for (auto kind : all_kernels) {
    SCOPED_TRACE(std::string(kernel_name(kind)));
    const Result r2 = linear_field_errors<2>(0.0, kind, 1.5);
    const Result r3 = linear_field_errors<3>(0.0, kind, 1.5);
    const Result f2 = linear_field_errors<2>(0.0, kind, 3.0);
    std::printf("%s: plain gradient error %.2e (2-D), %.2e (3-D) at h = 1.5 dp; %.2e (2-D) at h = 3 dp\n",
                std::string(kernel_name(kind)).c_str(), r2.max_err_plain, r3.max_err_plain, f2.max_err_plain);
    // Uncorrected: exact up to the lattice error of the kernel, which falls with h/dp.
    EXPECT_LT(r2.max_err_plain, 1.5e-2);
    EXPECT_LT(r3.max_err_plain, 1.5e-2);
    EXPECT_LT(f2.max_err_plain, 0.2 * r2.max_err_plain + 1e-5);
    // Corrected: exact to round-off.
    EXPECT_LT(r2.max_err_corrected, roundoff);
    EXPECT_LT(r3.max_err_corrected, roundoff);
    EXPECT_LT(r2.max_err_div, roundoff);
    EXPECT_LT(r3.max_err_div, roundoff);
  }
}

TEST(Operators, CorrectedGradientExactOnDisorderedParticles) {
  const Result r2 = linear_field_errors<2>(0.3, KernelKind::WendlandC2, 1.5);
  const Result r3 = linear_field_errors<3>(0.3, KernelKind::WendlandC2, 1.5);
  EXPECT_GT(r2.max_err_plain, 1e-2);  // disorder ruins the plain gradient...
  EXPECT_LT(r2.max_err_corrected, 10 * roundoff);  // ...not the corrected one
  EXPECT_LT(r3.max_err_corrected, 10 * roundoff);
}

// sum_a V_a f_a <div u>_a + sum_a V_a u_a . <grad f>_a = 0 with the difference divergence and
// the symmetric gradient, for any particles and any fields (periodic box, disordered).
template <int D>
void skew_adjoint_check() {
  const double dp = 0.1, h = 1.5 * dp, support = 2 * h;
  auto c = make_cloud<D>(D == 2 ? 16 : 10, dp, 0.3, support, true, 11);
  auto& ps = c.ps;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  const std::size_t n = ps.size();
  std::vector<real> f(n);
  std::vector<Vec<D>> u(n);
  for (std::size_t i = 0; i < n; ++i) {
    f[i] = static_cast<real>(U(rng));
    for (int d = 0; d < D; ++d) u[i][d] = static_cast<real>(U(rng));
    ps.mass[i] = static_cast<real>(std::pow(dp, D) * (1 + 0.2 * U(rng)));  // unequal volumes
  }
  std::vector<double> div(n, 0);
  std::vector<Vec<D, double>> grad(n, Vec<D, double>::zero());
  WendlandC2<D> kern(static_cast<real>(h));
  for_each_particle(c.cells, [&](std::uint32_t a, const NeighborRange<D>* R, int nr) {
    for_each_neighbor<D>(ps.pos[a], R, nr, ps.pos.data(), real(support * support),
                         [&](std::uint32_t b, const Vec<D>& dx, real r2) {
                           const Vec<D> gW = dx * kern.F(std::sqrt(r2));
                           const real V = ps.mass[b] / ps.rho[b];
                           div[a] += divergence_difference_term<D>(V, u[b] - u[a], gW);
                           grad[a] += gradient_symmetric_term<D>(V, f[a], f[b], gW).template cast<double>();
                         });
  });
  double sum = 0, scale = 0;
  for (std::size_t a = 0; a < n; ++a) {
    const double Va = ps.mass[a] / ps.rho[a];
    const double t1 = Va * f[a] * div[a];
    const double t2 = Va * dot(u[a].template cast<double>(), grad[a]);
    sum += t1 + t2;
    scale += std::fabs(t1) + std::fabs(t2);
  }
  EXPECT_GT(scale, 1.0);  // the operators are far from zero...
  EXPECT_LT(std::fabs(sum) / scale, roundoff);  // ...but their pairing cancels to round-off
}

TEST(Operators, GradientAndDivergenceSkewAdjoint2D) { skew_adjoint_check<2>(); }
TEST(Operators, GradientAndDivergenceSkewAdjoint3D) { skew_adjoint_check<3>(); }

namespace {

// The renormalisation matrix of a particle at the origin whose neighbours are the nodes of a
// 2-D lattice (spacing dp, h = 1.5 dp, Wendland C2) for which keep(i, j) holds.
template <class Keep>
Mat<2> lattice_matrix(Keep keep) {
  const double dp = 0.1, h = 1.5 * dp, support = kernel_support_factor(KernelKind::WendlandC2) * h;
  const WendlandC2<2> kern(static_cast<real>(h));
  Mat<2> M = Mat<2>::zero();
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) {
      const Vec<2> dx{static_cast<real>(-i * dp), static_cast<real>(-j * dp)};  // x_a - x_b
      const double r = std::sqrt(double(norm2(dx)));
      if ((i == 0 && j == 0) || r >= support || !keep(i, j)) continue;
      correction_matrix_add<2>(M, dx, dx * kern.F(static_cast<real>(r)), static_cast<real>(dp * dp));
    }
  return M;
}

bool same(const Mat<2>& A, const Mat<2>& B) {
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      if (A.m[i][j] != B.m[i][j]) return false;
  return true;
}

}  // namespace

TEST(Operators, RenormalisationOnlyWhereTheSupportIsFilled) {
  const Mat<2> full = lattice_matrix([](int, int) { return true; });
  const Mat<2> top = lattice_matrix([](int, int j) { return j <= 0; });  // a straight surface's top layer
  const Mat<2> jet = lattice_matrix([](int i, int j) { return j == 0 || (i == 0 && j == -1); });  // a jet one particle thick, one particle under it
  EXPECT_NEAR(smallest_eigenvalue<2>(full), 1.0, 0.02);
  EXPECT_GT(smallest_eigenvalue<2>(top), 0.4);
  EXPECT_LT(smallest_eigenvalue<2>(top), 0.65);
  EXPECT_LT(smallest_eigenvalue<2>(jet), 0.2);  // 0.163
  // Where the eigenvalue is at least the threshold, the matrix is renormalised as before ...
  for (const Mat<2>* M : {&full, &top}) {
    EXPECT_TRUE(same(correction_matrix_inverse_where_filled<2>(*M, real(0.25)), correction_matrix_inverse<2>(*M)));
  }
  // ... the jet keeps its gradient as it stands, where M^-1 would multiply it across the jet.
  EXPECT_TRUE(same(correction_matrix_inverse_where_filled<2>(jet, real(0.25)), Mat<2>::identity()));
  const Mat<2> Ljet = correction_matrix_inverse<2>(jet);
  EXPECT_GT(std::fabs(Ljet.m[1][1]), 5.0) << "the renormalisation across a jet (6.1 here): what the threshold avoids";
  // A threshold of 0 renormalises everywhere.
  EXPECT_TRUE(same(correction_matrix_inverse_where_filled<2>(jet, real(0)), Ljet));
}
