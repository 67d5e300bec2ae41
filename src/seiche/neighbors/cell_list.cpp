#include "seiche/neighbors/cell_list.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace seiche {

template <int D>
void CellList<D>::setup(const Vec<D, double>& lo, const Vec<D, double>& hi, double support,
                        const bool periodic[D], int reach) {
  if (reach < 1 || reach > max_reach) throw std::invalid_argument("cell list: reach must be 1 or 2");
  lo_ = lo;
  hi_ = hi;
  reach_ = reach;
  const double min_cell = support / reach;
  ncells_ = 1;
  for (int d = 0; d < D; ++d) {
    const double extent = hi[d] - lo[d];
    if (!(extent > 0)) throw std::invalid_argument("cell list: empty domain");
    n_[d] = std::max(1, static_cast<int>(std::floor(extent / min_cell)));
    width_[d] = extent / n_[d];
    inv_width_[d] = 1.0 / width_[d];
    periodic_[d] = periodic[d];
    if (periodic_[d] && n_[d] < 2 * reach + 1)
      throw std::invalid_argument("cell list: a periodic axis must be at least " + std::to_string(2 * reach + 1) +
                                  " cells (" + std::to_string(2 * reach + 1) + "/" + std::to_string(reach) +
                                  " kernel supports) long");
    ncells_ *= n_[d];
  }
  start_.assign(static_cast<std::size_t>(ncells_) + 1, 0);
}

template <int D>
int CellList<D>::cell_of(const Vec<D>& x) const {
  int c = 0, stride = 1;
  for (int d = 0; d < D; ++d) {
    int i = static_cast<int>(std::floor((double(x[d]) - lo_[d]) * inv_width_[d]));
    i = std::clamp(i, 0, n_[d] - 1);
    c += i * stride;
    stride *= n_[d];
  }
  return c;
}

template <int D>
void CellList<D>::bin(const std::vector<Vec<D>>& pos, std::vector<std::uint32_t>& perm, const std::vector<std::uint32_t>* key) {
  const std::size_t n = pos.size();
  cell_.resize(n);
  perm.resize(n);
  // Counting sort, stable: equal cells keep their relative order, which makes the result unique
  // and so the same for any thread count. The particles are cut into one chunk per thread, each
  // counted into its own histogram; a chunk's particles of cell c go after those of earlier
  // chunks. The prefix sum over cells is split among the threads as well.
  const bool par = n >= std::size_t(parallel_min_particles);
  const int T = par ? omp_get_max_threads() : 1;
  const std::size_t nc = static_cast<std::size_t>(ncells_);
  const std::size_t len = (n + T - 1) / T;
  count_.resize(static_cast<std::size_t>(T) * nc);
  std::vector<std::uint32_t> part(static_cast<std::size_t>(T) + 1, 0);
#pragma omp parallel num_threads(T) if (par)
  {
    const int k = omp_get_thread_num();
    std::uint32_t* cnt = count_.data() + std::size_t(k) * nc;
    std::fill(cnt, cnt + nc, 0u);
    const std::size_t i0 = std::size_t(k) * len, i1 = std::min(n, i0 + len);
    for (std::size_t i = i0; i < i1; ++i) {
      cell_[i] = static_cast<std::uint32_t>(cell_of(pos[i]));
      ++cnt[cell_[i]];
    }
#pragma omp barrier
    // This thread's share of the cells: their total count...
    const std::size_t c0 = nc * std::size_t(k) / std::size_t(T), c1 = nc * std::size_t(k + 1) / std::size_t(T);
    std::uint32_t total = 0;
    for (std::size_t c = c0; c < c1; ++c)
      for (int j = 0; j < T; ++j) total += count_[std::size_t(j) * nc + c];
    part[std::size_t(k) + 1] = total;
#pragma omp barrier
#pragma omp single
    for (int j = 0; j < T; ++j) part[std::size_t(j) + 1] += part[std::size_t(j)];
    // ...then cell starts and each chunk's insertion cursor in each of these cells.
    std::uint32_t at = part[std::size_t(k)];
    for (std::size_t c = c0; c < c1; ++c) {
      start_[c] = at;
      for (int j = 0; j < T; ++j) {
        const std::uint32_t m = count_[std::size_t(j) * nc + c];
        count_[std::size_t(j) * nc + c] = at;
        at += m;
      }
    }
#pragma omp barrier
    for (std::size_t i = i0; i < i1; ++i) perm[cnt[cell_[i]]++] = static_cast<std::uint32_t>(i);
#pragma omp barrier
    if (key) {  // each cell's few particles by key (insertion sort), this thread's share of the cells
      const std::uint32_t* K = key->data();
      for (std::size_t c = c0; c < c1; ++c) {
        const std::uint32_t b0 = start_[c], b1 = c + 1 < nc ? start_[c + 1] : static_cast<std::uint32_t>(n);
        for (std::uint32_t j = b0 + 1; j < b1; ++j) {
          const std::uint32_t v = perm[j];
          std::uint32_t m = j;
          while (m > b0 && K[perm[m - 1]] > K[v]) {
            perm[m] = perm[m - 1];
            --m;
          }
          perm[m] = v;
        }
      }
    }
  }
  start_[nc] = static_cast<std::uint32_t>(n);
}

template <int D>
int CellList<D>::neighbor_ranges(int c, NeighborRange<D>* out) const {
  const int none[D] = {};
  NeighborRange<D> unused[1];  // an empty block puts every range in `full`
  return split_neighbor_ranges(c, none, none, unused, out).full;
}

template <int D>
typename CellList<D>::Split CellList<D>::split_neighbor_ranges(int c, const int tlo[D], const int thi[D],
                                                               NeighborRange<D>* half, NeighborRange<D>* full) const {
  int idx[D];
  coords(c, idx);
  Split s;
  const int k = reach_, w = 2 * k + 1;
  const int rows = D == 2 ? w : w * w;
  for (int r = 0; r < rows; ++r) {
    int off[D];
    off[0] = 0;
    off[1] = r % w - k;
    if constexpr (D == 3) off[2] = r / w - k;
    Vec<D> shift = Vec<D>::zero();
    int row_base = 0, stride = n_[0];
    bool valid = true, inside = true;
    for (int d = 1; d < D; ++d) {
      int j = idx[d] + off[d];
      if (j < 0 || j >= n_[d]) {
        if (!periodic_[d]) {
          valid = false;
          break;
        }
        const double L = hi_[d] - lo_[d];
        if (j < 0) {
          j += n_[d];
          shift[d] = static_cast<real>(-L);
        } else {
          j -= n_[d];
          shift[d] = static_cast<real>(L);
        }
        inside = false;  // a wrapped pair: both sides evaluate it
      }
      inside = inside && j >= tlo[d] && j < thi[d];
      row_base += j * stride;
      stride *= n_[d];
    }
    if (!valid) continue;
    int dir = 0;  // the row's place in the sorted order: after c's row (1), c's row (0), before (-1)
    for (int d = D - 1; d >= 1 && dir == 0; --d)
      if (off[d] != 0) dir = off[d] > 0 ? 1 : -1;
    auto emit = [&](NeighborRange<D>* out, int& count, int a, int b, real sx) {
      if (a > b || start_[row_base + a] == start_[row_base + b + 1]) return;  // no cell, or no particle
      NeighborRange<D>& nr = out[count++];
      nr.begin = start_[row_base + a];
      nr.end = start_[row_base + b + 1];
      nr.shift = shift;
      nr.shift[0] = sx;
    };
    const int x0 = idx[0] - k, x1 = idx[0] + k;
    const int lo = std::max(x0, 0), hi = std::min(x1, n_[0] - 1);
    inside = inside && thi[0] > tlo[0];
    if (!inside) {
      emit(full, s.full, lo, hi, real(0));
    } else {
      emit(full, s.full, lo, std::min(hi, tlo[0] - 1), real(0));
      emit(full, s.full, std::max(lo, thi[0]), hi, real(0));
      const int in0 = std::max(lo, tlo[0]), in1 = std::min(hi, thi[0] - 1);
      if (dir > 0) emit(half, s.half, in0, in1, real(0));
      else if (dir == 0) emit(half, s.half, std::max(in0, idx[0] + 1), in1, real(0));
    }
    if (periodic_[0]) {
      const double L = hi_[0] - lo_[0];
      if (x0 < 0) emit(full, s.full, n_[0] + x0, n_[0] - 1, static_cast<real>(-L));
      if (x1 >= n_[0]) emit(full, s.full, 0, x1 - n_[0], static_cast<real>(L));
    }
  }
  return s;
}

template class CellList<2>;
template class CellList<3>;

}  // namespace seiche
