#pragma once
// The neighbours of one particle within the support, gathered from its cell ranges into a
// compact list: index, x_a - x_b (periodic shift applied) and |x_a - x_b|^2. In 3-D only about
// one candidate in six from the 27 cells lies within the support; filtering first lets the pair
// arithmetic run over a dense list, every vector lane useful. The filter is vectorised where the
// compiler targets AVX-512 (16 lanes, compress instructions) or AVX2 (8 lanes, a permutation
// looked up from the mask), and scalar otherwise; all three give the same list in the same order.

#include <array>
#include <cstdint>
#include <vector>

#if (defined(__AVX512F__) || defined(__AVX2__)) && !defined(__CUDACC__)
#include <immintrin.h>
#endif

#include "seiche/neighbors/cell_list.hpp"

namespace seiche {

namespace detail {
// For each 8-bit mask, the positions of its set bits in order, 4 bits each: the permutation that
// moves an AVX2 vector's selected lanes to its front.
constexpr std::array<std::uint32_t, 256> make_compress8_table() {
  std::array<std::uint32_t, 256> t{};
  for (unsigned m = 0; m < 256; ++m) {
    std::uint32_t v = 0;
    unsigned j = 0;
    for (unsigned i = 0; i < 8; ++i)
      if (m >> i & 1u) v |= i << (4 * j++);
    t[m] = v;
  }
  return t;
}
inline constexpr std::array<std::uint32_t, 256> compress8_table = make_compress8_table();
}  // namespace detail

template <int D>
struct alignas(128) NeighborBuffer {  // one per thread, on cache lines of its own
  std::vector<std::int32_t> idx;  // signed: lets gathers use 32-bit indices (16 lanes, not 8)
  std::vector<real> dx[D];
  std::vector<real> r2;
  std::vector<real> share[D + 1];  // a pair-symmetric pass's results for each b, before they are added to b
  std::uint32_t n = 0;
  std::uint32_t candidates = 0;  // particles of the ranges, each tested against the support

  void reserve(std::size_t m) {
    if (idx.size() >= m) return;
    const std::size_t cap = m + 64;
    idx.resize(cap);
    r2.resize(cap);
    for (int d = 0; d < D; ++d) dx[d].resize(cap);
    for (auto& v : share) v.resize(cap);
  }
};

// Fills `out` with the particles b of the ranges whose distance to x_a is below sqrt(support2).
// X[d] are the positions in structure-of-arrays form.
template <int D>
inline void collect_neighbors(const real* const X[D], const real xa[D], const NeighborRange<D>* R, int nr,
                              real support2, NeighborBuffer<D>& out) {
  std::size_t candidates = 0;
  for (int r = 0; r < nr; ++r) candidates += R[r].end - R[r].begin;
  out.reserve(candidates + 16);
  std::uint32_t n = 0;
  for (int r = 0; r < nr; ++r) {
    real xs[D];
    for (int d = 0; d < D; ++d) xs[d] = xa[d] - R[r].shift[d];
    std::uint32_t b = R[r].begin;
    const std::uint32_t end = R[r].end;
#if defined(__AVX512F__) && !defined(__CUDACC__) && !defined(SEICHE_DOUBLE)
    const __m512 s2 = _mm512_set1_ps(support2);
    const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    for (; b < end; b += 16) {
      const __mmask16 valid = static_cast<__mmask16>(end - b >= 16 ? 0xFFFF : (1u << (end - b)) - 1);
      __m512 d[D];
      __m512 q = _mm512_setzero_ps();
      for (int k = 0; k < D; ++k) {
        d[k] = _mm512_sub_ps(_mm512_set1_ps(xs[k]), _mm512_maskz_loadu_ps(valid, X[k] + b));
        q = _mm512_fmadd_ps(d[k], d[k], q);
      }
      const __mmask16 in = _mm512_mask_cmp_ps_mask(valid, q, s2, _CMP_LT_OQ);
      const __m512i ib = _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(b)), lane);
      // Compress in registers, then store whole vectors (the buffer has 16 entries of slack):
      // compress-stores straight to memory are microcoded and slow on some processors.
      _mm512_storeu_si512(out.idx.data() + n, _mm512_maskz_compress_epi32(in, ib));
      _mm512_storeu_ps(out.r2.data() + n, _mm512_maskz_compress_ps(in, q));
      for (int k = 0; k < D; ++k) _mm512_storeu_ps(out.dx[k].data() + n, _mm512_maskz_compress_ps(in, d[k]));
      n += static_cast<std::uint32_t>(__builtin_popcount(in));
    }
#elif defined(__AVX2__) && !defined(__CUDACC__) && !defined(SEICHE_DOUBLE)
    const __m256 s2 = _mm256_set1_ps(support2);
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    const __m256i nibble = _mm256_setr_epi32(0, 4, 8, 12, 16, 20, 24, 28);
    const __m256i seven = _mm256_set1_epi32(7);
    for (; b < end; b += 8) {
      const __m256i valid = _mm256_cmpgt_epi32(_mm256_set1_epi32(static_cast<int>(end - b)), lane);
      __m256 d[D];
      __m256 q = _mm256_setzero_ps();
      for (int k = 0; k < D; ++k) {
        d[k] = _mm256_sub_ps(_mm256_set1_ps(xs[k]), _mm256_maskload_ps(X[k] + b, valid));
        q = _mm256_fmadd_ps(d[k], d[k], q);
      }
      // Lanes past the range read 0 and may pass the test: the valid mask removes them.
      const __m256 kept = _mm256_and_ps(_mm256_cmp_ps(q, s2, _CMP_LT_OQ), _mm256_castsi256_ps(valid));
      const auto in = static_cast<unsigned>(_mm256_movemask_ps(kept));
      const __m256i perm = _mm256_and_si256(
          _mm256_srlv_epi32(_mm256_set1_epi32(static_cast<int>(detail::compress8_table[in])), nibble), seven);
      const __m256i ib = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(b)), lane);
      // Whole vectors stored (the buffer has 16 entries of slack); lanes past the kept ones are
      // overwritten by the next block or lie past n.
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out.idx.data() + n), _mm256_permutevar8x32_epi32(ib, perm));
      _mm256_storeu_ps(out.r2.data() + n, _mm256_permutevar8x32_ps(q, perm));
      for (int k = 0; k < D; ++k) _mm256_storeu_ps(out.dx[k].data() + n, _mm256_permutevar8x32_ps(d[k], perm));
      n += static_cast<std::uint32_t>(__builtin_popcount(in));
    }
#else
    for (; b < end; ++b) {
      real q = 0;
      real dk[D];
      for (int k = 0; k < D; ++k) {
        dk[k] = xs[k] - X[k][b];
        q += dk[k] * dk[k];
      }
      out.idx[n] = static_cast<std::int32_t>(b);
      out.r2[n] = q;
      for (int k = 0; k < D; ++k) out.dx[k][n] = dk[k];
      n += q < support2 ? 1u : 0u;  // branch-free compaction: overwritten unless kept
    }
#endif
  }
  out.n = n;
  out.candidates = static_cast<std::uint32_t>(candidates);
}

}  // namespace seiche
