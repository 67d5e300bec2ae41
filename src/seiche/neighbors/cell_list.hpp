#pragma once
// Cell-linked list with a counting sort of particles by cell (Monaghan & Lattanzio 1985;
// the layout of DualSPHysics and GPUSPH). Cells are 1/k of the support radius wide (k = 1 or 2)
// and a query covers the 2k+1 cells on each side. After sorting, the particles of a cell, and of
// a row of neighbouring cells along x, are contiguous: a neighbour query is a handful of index
// ranges, each with the periodic shift to add to the neighbours' positions. Half-support cells
// (k = 2) test 1.7 times fewer candidate pairs in 3-D than support-wide ones.

#include <cstdint>
#include <vector>

#include "seiche/core/vec.hpp"

namespace seiche {

template <int D>
struct NeighborRange {
  std::uint32_t begin, end;
  Vec<D> shift;  // add to x_b: the periodic image of b nearest to the queried cell
};

template <int D>
class CellList {
 public:
  static constexpr int max_reach = 2;
  // Rows of cells along x, each split in up to three pieces where it wraps periodically.
  static constexpr int max_ranges = 3 * (D == 2 ? 2 * max_reach + 1 : (2 * max_reach + 1) * (2 * max_reach + 1));

  // The grid covers [lo, hi); its cells are at least support/reach wide on every axis.
  void setup(const Vec<D, double>& lo, const Vec<D, double>& hi, double support, const bool periodic[D],
             int reach = 1);

  // Computes each particle's cell and the stable permutation that sorts particles by cell.
  // Call ps.permute(perm) next; cell ranges then refer to the sorted order. With `key` (the
  // particles' identities), particles of one cell are ordered by key: the order, and so every sum
  // over neighbours, is then a function of the particles alone, not of the order they came in
  // (a distributed run's ranks hold them in another order than one process).
  void bin(const std::vector<Vec<D>>& pos, std::vector<std::uint32_t>& perm,
           const std::vector<std::uint32_t>* key = nullptr);

  int cell_of(const Vec<D>& x) const;
  std::uint32_t begin(int c) const { return start_[c]; }
  std::uint32_t end(int c) const { return start_[c + 1]; }
  int cell_count() const { return ncells_; }
  int cells_along(int axis) const { return n_[axis]; }
  double cell_width(int axis) const { return width_[axis]; }
  const Vec<D, double>& lo() const { return lo_; }
  const Vec<D, double>& hi() const { return hi_; }
  bool periodic(int axis) const { return periodic_[axis]; }
  int reach() const { return reach_; }
  double period(int axis) const { return hi_[axis] - lo_[axis]; }

  // The index ranges of the particles in cell c and its 3^D - 1 neighbours. Returns the count.
  int neighbor_ranges(int c, NeighborRange<D>* out) const;

  // The same ranges split for a pass that evaluates each pair of a block of cells once (Newton's
  // third law), for cell c inside the block of cells [lo, hi) (cell coordinates per axis):
  // `half` gets the cells of the block that follow c in the sorted order (a positive offset,
  // last axis first), `full` the cells outside the block or reached through a periodic wrap.
  // Cells of the block that precede c are in neither (their particles take the pair), nor is c
  // itself: a particle's partners in its own cell are those after it (half) and before it
  // (taken by them). Each pair of particles is then in exactly one `half` list or in the `full`
  // lists of both. An empty block (lo = hi) puts every cell, c included, in `full`.
  struct Split {
    int half = 0, full = 0;
  };
  Split split_neighbor_ranges(int c, const int lo[D], const int hi[D], NeighborRange<D>* half,
                              NeighborRange<D>* full) const;
  // Cell coordinates of cell index c.
  void coords(int c, int idx[D]) const {
    for (int d = 0; d < D; ++d) {
      idx[d] = c % n_[d];
      c /= n_[d];
    }
  }

 private:
  Vec<D, double> lo_{}, hi_{};
  double width_[D]{}, inv_width_[D]{};
  int n_[D]{};
  bool periodic_[D]{};
  int ncells_ = 0;
  int reach_ = 1;
  std::vector<std::uint32_t> start_;  // ncells + 1 prefix sums
  std::vector<std::uint32_t> cell_;   // cell of each particle (before sorting)
  std::vector<std::uint32_t> count_;
};

}  // namespace seiche
