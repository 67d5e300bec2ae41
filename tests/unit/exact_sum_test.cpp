// The long accumulator of the global series (core/exact_sum.hpp): exact until its one rounding,
// so the same in any order and over any split into parts (the ranks of a distributed run).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "seiche/core/exact_sum.hpp"

namespace seiche {
namespace {

std::vector<double> mixed_terms(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> expo(-60, 60);
  std::vector<double> v(n);
  for (double& x : v) x = std::ldexp(mant(rng), expo(rng));
  return v;
}

double exact_of(const std::vector<double>& v) {
  ExactSum s;
  for (double x : v) s.add(x);
  return s.value();
}

TEST(ExactSum, CancellationPlainSumsLose) {
  ExactSum s;
  for (double x : {1e16, 1.0, -1e16, 1e-20, 3.0}) s.add(x);
  EXPECT_EQ(s.value(), 4.0);  // plain left-to-right summation gives 3 (1e16 + 1 rounds to 1e16)
  double plain = 0;
  for (double x : {1e16, 1.0, -1e16, 1e-20, 3.0}) plain += x;
  EXPECT_EQ(plain, 3.0);
  ExactSum t;
  for (int k = 0; k < 1000; ++k) t.add(0.1);
  EXPECT_EQ(t.value(), 100.0);  // 1000 x 0.1000000000000000055...: 100.0000000000000055, rounded once
}

TEST(ExactSum, SameBitsInAnyOrderAndAnySplit) {
  std::vector<double> v = mixed_terms(20000, 7);
  const double ref = exact_of(v);
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(v.begin(), v.end(), rng);
    EXPECT_EQ(exact_of(v), ref);
    // Three parts summed apart and merged, as three ranks would.
    ExactSum a, b, c;
    for (std::size_t i = 0; i < v.size(); ++i) (i % 3 == 0 ? a : i % 3 == 1 ? b : c).add(v[i]);
    a.merge(b);
    a.merge(c);
    EXPECT_EQ(a.value(), ref);
  }
  // The plain sum does depend on the order (which is why the series do not use it).
  double plain1 = 0, plain2 = 0;
  for (double x : v) plain1 += x;
  std::reverse(v.begin(), v.end());
  for (double x : v) plain2 += x;
  EXPECT_NE(plain1, plain2);
  EXPECT_NEAR(ref, plain1, 1e-9 * std::fabs(ref) + 1e-6);
}

TEST(ExactSum, TheWholeRangeOfDoubles) {
  const double big = std::numeric_limits<double>::max() / 4, tiny = std::numeric_limits<double>::denorm_min();
  ExactSum s;
  s.add(big);
  s.add(tiny);
  s.add(-big);
  EXPECT_EQ(s.value(), tiny);
  ExactSum n;
  n.add(-2.5);
  n.add(1.25);
  EXPECT_EQ(n.value(), -1.25);
  ExactSum z;
  EXPECT_EQ(z.value(), 0.0);
  ExactSum bad;
  bad.add(1.0);
  bad.add(std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(std::isnan(bad.value()));
}

}  // namespace
}  // namespace seiche
