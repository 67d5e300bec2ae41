#pragma once
// Which rank owns which part of the domain: recursive coordinate bisection (RCB) by Zoltan
// (Debian's Trilinos packages), cuts kept so that any point or box can be assigned to ranks
// afterwards. The particles' weights balance the work (a fluid particle costs more than a wall
// particle). One rank: everything is rank 0's and no library is called.

#include <memory>
#include <vector>

#include "seiche/parallel/comm.hpp"

namespace seiche::parallel {

class Partition {
 public:
  Partition(const Comm& comm, int dim);
  ~Partition();
  Partition(const Partition&) = delete;
  Partition& operator=(const Partition&) = delete;

  // Cuts the domain so that each rank's share of the weights is even. `xyz` holds this rank's
  // points, dim values each; `ids` their global identities; every rank calls it (collective).
  void balance(const std::vector<double>& xyz, const std::vector<unsigned>& ids, const std::vector<float>& weight);
  // The rank whose part holds the point x (dim values).
  int owner(const double* x) const;
  // The ranks whose parts meet the box [lo, hi] (dim values each), appended to `out` (cleared first).
  void ranks_in_box(const double* lo, const double* hi, std::vector<int>& out) const;
  // The bounds of rank r's part (infinite where it reaches the outside of every point).
  void part_box(int r, double* lo, double* hi) const;
  // How many times balance() has cut the domain.
  int balances() const { return balances_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  const Comm& comm_;
  int dim_;
  int balances_ = 0;
};

}  // namespace seiche::parallel
