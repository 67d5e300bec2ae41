#pragma once
// A sum of doubles that is exact until its final rounding, and so the same whatever the order of
// its terms: a fixed-point accumulator over the whole range of doubles (Kulisch's long
// accumulator), in limbs of 32 bits held in 64-bit integers. The global series of a run (energy,
// mass, momentum) are taken this way, so that one process and any number of MPI ranks, each
// summing its own particles, write the same bytes (the ranks' accumulators add exactly).

#include <array>
#include <cmath>
#include <cstdint>

namespace seiche {

class ExactSum {
 public:
  // Limb k holds the bits of weight 2^(32 k - kBias): every double (subnormals included) and any
  // sum of up to 2^31 of them fits.
  static constexpr int kLimbs = 70;
  static constexpr int kBias = 1152;

  void add(double x) {
    if (x == 0) return;
    if (!std::isfinite(x)) {
      special_ += x;
      return;
    }
    int e = 0;
    const double f = std::frexp(x, &e);  // x = f 2^e, 0.5 <= |f| < 1
    const auto m = static_cast<std::int64_t>(std::ldexp(f, 53));  // exact: |m| < 2^53
    const int at = e - 53 + kBias;        // the weight of m's lowest bit, from the accumulator's bottom
    const int k = at / 32, s = at % 32;
    const bool neg = m < 0;
    // |m| shifted by s (up to 85 bits) in three 32-bit parts.
    const auto u = static_cast<std::uint64_t>(neg ? -m : m);
    const std::uint64_t lo = (u & 0xffffffffu) << s;     // < 2^64
    const std::uint64_t hi = ((u >> 32) << s) + (lo >> 32);  // < 2^54
    const std::uint64_t part[3] = {lo & 0xffffffffu, hi & 0xffffffffu, hi >> 32};
    for (int j = 0; j < 3; ++j) {
      const auto v = static_cast<std::int64_t>(part[j]);
      limb_[static_cast<std::size_t>(k + j)] += neg ? -v : v;
    }
    if (++pending_ == (1u << 30)) normalize();  // far from the limbs' overflow
  }

  // Carries each limb's excess into the next: limbs 0 .. kLimbs-2 in [0, 2^32), the top one signed.
  void normalize() {
    for (std::size_t k = 0; k + 1 < limb_.size(); ++k) {
      const std::int64_t carry = limb_[k] >> 32;  // floor division by 2^32
      limb_[k] -= carry * (std::int64_t(1) << 32);
      limb_[k + 1] += carry;
    }
    pending_ = 0;
  }

  // Adds another accumulator's exact sum (what a reduction over ranks does with the limbs).
  void merge(const ExactSum& o) {
    for (std::size_t k = 0; k < limb_.size(); ++k) limb_[k] += o.limb_[k];
    special_ += o.special_;
    normalize();
  }

  // The sum, rounded once (from the top limb down; a function of the exact sum alone).
  double value() {
    normalize();
    if (special_ != 0 || std::isnan(special_)) return special_;
    // A negative sum (the top limb's sign) is read as minus its magnitude, in the same canonical form.
    ExactSum mag = *this;
    const bool negative = limb_.back() < 0;
    if (negative) {
      for (auto& l : mag.limb_) l = -l;
      mag.normalize();
    }
    double out = 0;
    for (int k = kLimbs - 1; k >= 0; --k)
      if (mag.limb_[static_cast<std::size_t>(k)] != 0)
        out += std::ldexp(static_cast<double>(mag.limb_[static_cast<std::size_t>(k)]), 32 * k - kBias);
    return negative ? -out : out;
  }

  std::array<std::int64_t, kLimbs>& limbs() { return limb_; }
  double& special() { return special_; }

 private:
  std::array<std::int64_t, kLimbs> limb_{};
  double special_ = 0;  // the infinite and NaN terms, summed plainly
  std::uint32_t pending_ = 0;
};

}  // namespace seiche
