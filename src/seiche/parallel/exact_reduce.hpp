#pragma once
// Exact sums (core/exact_sum.hpp) added over the ranks of a distributed run: every rank's limbs
// summed as integers, so the result is the sum of every rank's terms in any order and split.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "seiche/core/exact_sum.hpp"
#include "seiche/parallel/comm.hpp"

namespace seiche::parallel {

// Collective: each accumulator of `sums` becomes the sum over the ranks of theirs.
inline void reduce_exact(const Comm& comm, std::vector<ExactSum>& sums) {
  if (!comm.distributed() || sums.empty()) return;
  std::vector<std::int64_t> limbs;
  std::vector<double> special;
  for (ExactSum& a : sums) {
    a.normalize();
    limbs.insert(limbs.end(), a.limbs().begin(), a.limbs().end());
    special.push_back(a.special());
  }
  comm.sum(limbs.data(), static_cast<int>(limbs.size()));
  comm.sum(special.data(), static_cast<int>(special.size()));
  for (std::size_t k = 0; k < sums.size(); ++k) {
    std::copy_n(limbs.begin() + static_cast<std::ptrdiff_t>(k * ExactSum::kLimbs), ExactSum::kLimbs, sums[k].limbs().begin());
    sums[k].special() = special[k];
  }
}

}  // namespace seiche::parallel
