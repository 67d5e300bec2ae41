#pragma once
// The two loops every pass is made of: over particles, cell by cell (in parallel), and over
// the neighbours of one particle (contiguous ranges after the cell sort). Passes gather into
// particle a only, or (for_each_particle_half) into a and partners of its own tile, so no two
// threads write the same particle and results do not depend on the thread count or the schedule.

#include <algorithm>
#include <cstdint>

#include "seiche/core/execution.hpp"
#include "seiche/neighbors/cell_list.hpp"

namespace seiche {

// g(t0, t1) for every tile of cells [t0, t1) (cell coordinates; the third axis is [0, 1) in 2-D),
// in parallel, one thread per tile (Exec::for_each_task, core/execution.hpp). Tiles are 64 x 16 x 8 cells (64 x 32 in 2-D), so that the
// neighbour data of a tile stays in the processor's cache however large the domain. (In
// place of 64 x 8 x 4, fewer pairs cross a tile's faces, and those the symmetric pair pass
// evaluates from both sides; 1.43-1.47 M particle-steps/s against 1.31-1.36 M at 171k on 2 threads,
// three interleaved runs each, docs/performance.md.)
template <int D>
inline constexpr int tile_cells[3] = {64, D == 2 ? 32 : 16, 8};  // the third unused in 2-D

template <int D, class G>
void for_each_tile(const CellList<D>& cells, G&& g) {
  constexpr const int* tile = tile_cells<D>;
  int ntiles[D], n[D];
  int total = 1;
  for (int d = 0; d < D; ++d) {
    n[d] = cells.cells_along(d);
    ntiles[d] = (n[d] + tile[d] - 1) / tile[d];
    total *= ntiles[d];
  }
  const bool parallel = total > 1 && cells.end(cells.cell_count() - 1) >= parallel_min_pair_particles;
  Exec::for_each_task(total, parallel, [&](int t) {
    int t0[3] = {0, 0, 0}, t1[3] = {1, 1, 1};
    int rest = t;
    for (int d = 0; d < D; ++d) {
      t0[d] = (rest % ntiles[d]) * tile[d];
      t1[d] = std::min(t0[d] + tile[d], n[d]);
      rest /= ntiles[d];
    }
    g(static_cast<const int*>(t0), static_cast<const int*>(t1));
  });
}

// h(c) for every cell c of the tile [t0, t1), in the sorted order.
template <int D, class H>
inline void for_each_cell_of_tile(const CellList<D>& cells, const int* t0, const int* t1, H&& h) {
  const int n0 = cells.cells_along(0), n1 = cells.cells_along(1);
  for (int z = t0[2]; z < t1[2]; ++z)
    for (int y = t0[1]; y < t1[1]; ++y)
      for (int x = t0[0]; x < t1[0]; ++x) h(D == 2 ? x + n0 * y : x + n0 * (y + n1 * z));
}

// f(a, ranges, range_count) for every particle a, grouped by cell, tile by tile.
template <int D, class F>
void for_each_particle(const CellList<D>& cells, F&& f) {
  for_each_tile(cells, [&](const int* t0, const int* t1) {
    NeighborRange<D> ranges[CellList<D>::max_ranges];
    for_each_cell_of_tile(cells, t0, t1, [&](int c) {
      const std::uint32_t a0 = cells.begin(c), a1 = cells.end(c);
      if (a0 == a1) return;
      const int nr = cells.neighbor_ranges(c, ranges);
      for (std::uint32_t a = a0; a < a1; ++a) f(a, static_cast<const NeighborRange<D>*>(ranges), nr);
    });
  });
}

// The loop of a pass that evaluates each pair within a tile once and gives both particles their
// share (Newton's third law): f(a, half, nh, full, nf) for every particle a, where `half` are
// the ranges of the partners whose pair a evaluates for both (half[0]: those after a in its own
// cell), and `full` those whose pair a evaluates for itself alone (cells of other tiles, which
// evaluate the same pair for their own particle). A particle's half-partners are in its own tile,
// which one thread visits in order, so no two threads write one particle and the result does not
// depend on the thread count. With symmetric = false every pair is in `full`, a itself included,
// as with for_each_particle.
template <int D, class F>
void for_each_particle_half(const CellList<D>& cells, bool symmetric, F&& f) {
  for_each_tile(cells, [&](const int* t0, const int* t1) {
    NeighborRange<D> half[CellList<D>::max_ranges + 1], full[CellList<D>::max_ranges];
    const int none[D] = {};
    for_each_cell_of_tile(cells, t0, t1, [&](int c) {
      const std::uint32_t a0 = cells.begin(c), a1 = cells.end(c);
      if (a0 == a1) return;
      auto s = symmetric ? cells.split_neighbor_ranges(c, t0, t1, half + 1, full)
                         : cells.split_neighbor_ranges(c, none, none, half + 1, full);
      half[0].end = symmetric ? a1 : a0;
      half[0].shift = Vec<D>::zero();
      // The cells after c in its row follow its particles in memory: one range with them.
      for (int k = 1; k <= s.half; ++k)
        if (half[k].begin == half[0].end && norm2(half[k].shift) == real(0)) {
          half[0].end = half[k].end;
          half[k] = half[s.half--];
          break;
        }
      for (std::uint32_t a = a0; a < a1; ++a) {
        half[0].begin = symmetric ? a + 1 : a0;
        f(a, static_cast<const NeighborRange<D>*>(half), s.half + 1, static_cast<const NeighborRange<D>*>(full), s.full);
      }
    });
  });
}

// pair(b, x_a - x_b, |x_a - x_b|^2) for every b within the support radius of x_a (a itself
// included, with r = 0).
template <int D, class Pair>
inline void for_each_neighbor(const Vec<D>& xa, const NeighborRange<D>* ranges, int nr,
                              const Vec<D>* pos, real support2, Pair&& pair) {
  for (int k = 0; k < nr; ++k) {
    const NeighborRange<D>& R = ranges[k];
    for (std::uint32_t b = R.begin; b < R.end; ++b) {
      const Vec<D> dx = xa - (pos[b] + R.shift);
      const real r2 = norm2(dx);
      if (r2 < support2) pair(b, dx, r2);
    }
  }
}

// The same around an arbitrary point (probes), serial.
template <int D, class Pair>
inline void for_each_neighbor_of_point(const CellList<D>& cells, const Vec<D>& x,
                                       const Vec<D>* pos, real support2, Pair&& pair) {
  NeighborRange<D> ranges[CellList<D>::max_ranges];
  const int nr = cells.neighbor_ranges(cells.cell_of(x), ranges);
  for_each_neighbor<D>(x, ranges, nr, pos, support2, pair);
}

}  // namespace seiche
