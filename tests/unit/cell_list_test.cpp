// Cell-linked list: the pairs found through cells are exactly the pairs within the support,
// periodic images included; the sort is stable and keeps every particle.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "seiche/neighbors/neighbor_buffer.hpp"
#include "seiche/neighbors/neighbor_loop.hpp"
#include "test_lattice.hpp"

using namespace seiche;

namespace {

template <int D>
void compare_with_brute_force(int n_side, double box, double support, bool periodic, unsigned seed, int reach = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0, box);
  ParticleSet<D> ps;
  const int n = D == 2 ? n_side * n_side : n_side * n_side * n_side;
  for (int i = 0; i < n; ++i) {
    Vec<D> x;
    for (int d = 0; d < D; ++d) x[d] = static_cast<real>(U(rng));
    ps.push_back(x, Vec<D>::zero(), 1, 0, 1, Kind::Fluid, 0);
  }
  CellList<D> cells;
  Vec<D, double> lo = Vec<D, double>::zero(), hi;
  bool per[D];
  for (int d = 0; d < D; ++d) {
    hi[d] = box;
    per[d] = periodic;
  }
  cells.setup(lo, hi, support, per, reach);
  std::vector<std::uint32_t> perm;
  typename ParticleSet<D>::PermuteScratch scratch;
  cells.bin(ps.pos, perm);
  ps.permute(perm, scratch);
  // Every particle kept once.
  std::vector<std::uint32_t> ids(ps.id);
  std::sort(ids.begin(), ids.end());
  for (int i = 0; i < n; ++i) ASSERT_EQ(ids[i], static_cast<std::uint32_t>(i));
  // Sorted by cell, stable within a cell.
  for (std::size_t i = 1; i < ps.size(); ++i) {
    const int c0 = cells.cell_of(ps.pos[i - 1]), c1 = cells.cell_of(ps.pos[i]);
    ASSERT_LE(c0, c1);
    if (c0 == c1) {
      ASSERT_LT(ps.id[i - 1], ps.id[i]);
    }
  }
  const real s2 = static_cast<real>(support * support);
  std::set<std::pair<std::uint32_t, std::uint32_t>> via_cells, brute;
  for_each_particle(cells, [&](std::uint32_t a, const NeighborRange<D>* R, int nr) {
    for_each_neighbor<D>(ps.pos[a], R, nr, ps.pos.data(), s2, [&](std::uint32_t b, const Vec<D>&, real) {
#pragma omp critical
      via_cells.insert({ps.id[a], ps.id[b]});
    });
  });
  // The vectorised filter of the pair passes (neighbors/neighbor_buffer.hpp; AVX-512, AVX2 or
  // scalar, as compiled) gives the candidates within the support in range order, with their
  // offsets and squared distances.
  std::vector<real> soa[D];
  const real* X[D];
  for (int d = 0; d < D; ++d) {
    for (const auto& x : ps.pos) soa[d].push_back(x[d]);
    X[d] = soa[d].data();
  }
  NeighborBuffer<D> buf;
  std::size_t listed = 0;
  NeighborRange<D> R[CellList<D>::max_ranges];
  for (std::size_t a = 0; a < ps.size(); ++a) {
    const int nr = cells.neighbor_ranges(cells.cell_of(ps.pos[a]), R);
    real xa[D];
    for (int d = 0; d < D; ++d) xa[d] = ps.pos[a][d];
    collect_neighbors<D>(X, xa, R, nr, s2, buf);
    std::uint32_t k = 0;
    for (int r = 0; r < nr; ++r)
      for (std::uint32_t b = R[r].begin; b < R[r].end; ++b) {
        real dx[D], q = 0;
        for (int d = 0; d < D; ++d) {
          dx[d] = xa[d] - R[r].shift[d] - X[d][b];
          q += dx[d] * dx[d];
        }
        if (!(q < s2)) continue;
        ASSERT_LT(k, buf.n) << "particle " << a;
        ASSERT_EQ(buf.idx[k], static_cast<std::int32_t>(b)) << "particle " << a << ", entry " << k;
        EXPECT_NEAR(buf.r2[k], q, 1e-6 * s2);
        for (int d = 0; d < D; ++d) EXPECT_NEAR(buf.dx[d][k], dx[d], 1e-6);
        ++k;
      }
    ASSERT_EQ(k, buf.n) << "particle " << a;
    listed += k;
  }
  EXPECT_EQ(listed, via_cells.size());
  for (std::size_t a = 0; a < ps.size(); ++a)
    for (std::size_t b = 0; b < ps.size(); ++b) {
      Vec<D> dx = ps.pos[a] - ps.pos[b];
      if (periodic)
        for (int d = 0; d < D; ++d) {
          if (dx[d] > box / 2) dx[d] -= static_cast<real>(box);
          if (dx[d] < -box / 2) dx[d] += static_cast<real>(box);
        }
      if (norm2(dx) < s2) brute.insert({ps.id[a], ps.id[b]});
    }
  EXPECT_GT(brute.size(), ps.size());  // there are pairs besides the self pairs
  EXPECT_EQ(via_cells, brute);
}

}  // namespace

TEST(CellList, MatchesBruteForce2D) { compare_with_brute_force<2>(20, 1.0, 0.13, false, 1); }
TEST(CellList, MatchesBruteForce3D) { compare_with_brute_force<3>(9, 1.0, 0.23, false, 2); }
TEST(CellList, MatchesBruteForcePeriodic2D) { compare_with_brute_force<2>(20, 1.0, 0.13, true, 3); }
TEST(CellList, MatchesBruteForcePeriodic3D) { compare_with_brute_force<3>(9, 1.0, 0.23, true, 4); }
TEST(CellList, MatchesBruteForceFewCells) { compare_with_brute_force<2>(10, 1.0, 0.45, false, 5); }
TEST(CellList, MatchesBruteForceThreePeriodicCells) { compare_with_brute_force<2>(12, 1.0, 0.32, true, 6); }

TEST(CellList, HalfSupportCellsMatchBruteForce) {
  compare_with_brute_force<2>(20, 1.0, 0.13, false, 7, 2);
  compare_with_brute_force<3>(9, 1.0, 0.23, false, 8, 2);
  compare_with_brute_force<2>(20, 1.0, 0.13, true, 9, 2);
  compare_with_brute_force<3>(9, 1.0, 0.23, true, 10, 2);
  compare_with_brute_force<2>(14, 1.0, 0.36, true, 11, 2);  // five cells: the stencil wraps on both sides
}

// Above the parallel threshold the counting sort runs in chunks; it must give exactly the
// stable sort by cell.
TEST(CellList, ChunkedSortEqualsStableSort) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Vec<3>> pos(3 * static_cast<std::size_t>(parallel_min_particles));
  for (auto& x : pos) x = Vec<3>{{real(U(rng)), real(U(rng)), real(U(rng))}};
  CellList<3> cells;
  bool per[3] = {false, false, false};
  cells.setup({{0, 0, 0}}, {{1, 1, 1}}, 0.05, per, 2);
  std::vector<std::uint32_t> perm;
  cells.bin(pos, perm);
  std::vector<std::uint32_t> expect(pos.size());
  for (std::size_t i = 0; i < expect.size(); ++i) expect[i] = static_cast<std::uint32_t>(i);
  std::stable_sort(expect.begin(), expect.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return cells.cell_of(pos[a]) < cells.cell_of(pos[b]); });
  EXPECT_EQ(perm, expect);
  for (int c = 0; c < cells.cell_count(); ++c)
    for (std::uint32_t i = cells.begin(c); i < cells.end(c); ++i) ASSERT_EQ(cells.cell_of(pos[perm[i]]), c);
}

TEST(CellList, RejectsTooShortPeriodicAxis) {
  CellList<2> cells;
  bool per[2] = {true, false};
  EXPECT_THROW(cells.setup({{0, 0}}, {{1, 1}}, 0.4, per), std::invalid_argument);
}
