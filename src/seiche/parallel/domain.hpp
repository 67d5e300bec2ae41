#pragma once
// Domain decomposition of a run over MPI ranks (parallel/comm.hpp): each rank owns the particles
// of its part of the domain (parallel/partition.hpp, Zoltan's RCB) and holds copies of the
// particles of other ranks within `halo_width` of its part, its halo. The scheme runs on a rank's
// particles as on a whole domain; the halo makes every owned particle see all its neighbours.
//
// The halo is two kernel supports wide (plus a margin for the motion of one step): every quantity
// an owned particle reads is then computed on its rank from particles it holds, through chains of
// at most two neighbour passes (the walls' extrapolated state, the density gradient, the shifting's
// free-surface flags, the velocity gradient). Between the passes that read neighbours, refresh()
// brings the halo's state (position, velocity, density, pressure) up to its owners' values; after
// each step, rebuild() drops the halo, moves each particle to the rank that owns its new position,
// re-balances when the load is uneven and builds the halo afresh.
//
// With one rank no Domain exists and the engine runs as it always did.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <string_view>
#include <vector>

#include "seiche/neighbors/cell_list.hpp"
#include "seiche/parallel/comm.hpp"
#include "seiche/parallel/partition.hpp"
#include "seiche/particles/particle_set.hpp"
#include "seiche/physics/time_step.hpp"

namespace seiche::parallel {

// What a rank's part of the decomposition holds, for `seiche check`, the log and the tests.
struct DecompositionStats {
  std::uint64_t owned_min = 0, owned_max = 0, owned_total = 0;  // particles owned, over the ranks
  std::uint64_t halo_total = 0;  // halo copies, over the ranks
  double imbalance = 1;          // the largest rank's weight over the mean
  int balances = 0;              // how many times the domain was cut
  // The halo's traffic (refreshes, rebuilds, migration; parallel::Comm::exchange) per step and per
  // rank, averaged over the steps so far and the ranks: bytes and messages sent.
  double bytes_per_step = 0, messages_per_step = 0;
  double collectives_per_step = 0;  // reductions, broadcasts, gathers (every rank calls each)
};

template <int D>
class Domain {
 public:
  // `lo`, `hi`: the domain; `periodic`: its periodic axes (a halo reaches across them).
  Domain(const Comm& comm, double halo_width, const Vec<D, double>& lo, const Vec<D, double>& hi, const bool periodic[D]);

  // Every rank holds the whole particle set: cut the domain and keep this rank's part.
  void distribute(ParticleSet<D>& ps);
  // Removes the halo copies (before a step's end removes escaped particles and rebuild()).
  void drop_halos(ParticleSet<D>& ps);
  // Owned particles only (after drop_halos): each to the rank that owns its position, a new cut
  // when the load is uneven, the halo from the neighbouring ranks, then all sorted by cell.
  void rebuild(ParticleSet<D>& ps, CellList<D>& cells, std::vector<std::uint32_t>& perm,
               typename ParticleSet<D>::PermuteScratch& scratch, const std::vector<std::string_view>& skip);
  // The halo's position, velocity, density and pressure (and k-epsilon's k and epsilon) from their owners.
  void refresh(ParticleSet<D>& ps);
  // Refreshes the halo unless nothing has changed since it was built or refreshed.
  void sync(ParticleSet<D>& ps) {
    if (!fresh_) refresh(ps);
    fresh_ = false;
  }
  // Says the local state has changed (a pass wrote particle fields) since the halo was refreshed.
  void touched() { fresh_ = false; }

  // A per-particle array (one value per local particle) made whole: each halo copy takes its
  // owner's value (share), or each owner takes combine(own value, copy's value) of each of its
  // copies on other ranks (send_back). Collective.
  template <class T>
  void share(std::vector<T>& v) const;
  template <class T, class F>
  void send_back(std::vector<T>& v, F&& combine) const;

  bool owned(std::size_t i) const { return halo_[i] == 0; }
  const std::vector<std::uint8_t>& halo_flags() const { return halo_; }  // per local particle: 1 for a halo copy
  std::size_t owned_count() const { return owned_; }
  std::uint64_t global_count() const { return global_; }
  const Comm& comm() const { return comm_; }
  double halo_width() const { return width_; }

  // The time-step limits of the whole run from a rank's evaluation: the acceleration over owned
  // fluid particles only (a halo particle near the halo's outer edge lacks neighbours), the other
  // limits as the pass found them (each pair it saw is a pair of the whole set); the maximum over
  // the ranks.
  TimeStepLimits reduce(const TimeStepLimits& lim, const ParticleSet<D>& ps) const;
  // Every rank's owned particles (those `pick` marks, when given) on the root, in rank order (an
  // empty set elsewhere): sort them by cell and identity before reading them.
  ParticleSet<D> gather(ParticleSet<D>& ps, const std::vector<std::uint8_t>* pick = nullptr) const;
  // This rank's owned particles as a set of their own, in their order here (local).
  ParticleSet<D> owned_copy(ParticleSet<D>& ps) const;
  // Totals over the ranks (collective).
  DecompositionStats stats() const;

 private:
  void migrate(ParticleSet<D>& ps);
  void balance(const ParticleSet<D>& ps, std::size_t first, std::size_t stride);
  void build_halo(ParticleSet<D>& ps);

  const Comm& comm_;
  Partition part_;
  double width_;
  Vec<D, double> lo_, hi_;
  bool periodic_[D];
  std::vector<char> enabled_;  // per field of ParticleSet::for_each_field: allocated in this run
  std::vector<char> state_;    // the fields refresh() sends
  std::vector<std::uint8_t> halo_;                   // per local particle: 1 for a halo copy
  std::vector<std::vector<std::uint32_t>> send_;     // per rank: the owned particles it holds copies of
  std::vector<std::vector<std::uint32_t>> slots_;    // per rank: where its particles' copies lie here
  std::size_t owned_ = 0;
  std::uint64_t global_ = 0;
  bool fresh_ = false;
  std::uint64_t rebuilds_ = 0;
  std::uint64_t next_check_ = 20, check_every_ = 20;  // the next look at the load (rebuild())
  double imbalance_ = 1;
};

// The values of `from[k]`'s particles go to rank k; `to[k]` lists where rank k's values land.
// (share: from = send_, to = slots_; send_back: the reverse.)
template <class T>
void exchange_values(const Comm& comm, std::vector<T>& v, const std::vector<std::vector<std::uint32_t>>& from,
                     const std::vector<std::vector<std::uint32_t>>& to, std::vector<std::vector<T>>& got) {
  static_assert(std::is_trivially_copyable_v<T>);
  const std::size_t ranks = static_cast<std::size_t>(comm.size());
  std::vector<std::vector<char>> out(ranks), in;
  for (std::size_t k = 0; k < ranks; ++k) {
    out[k].resize(from[k].size() * sizeof(T));
    for (std::size_t j = 0; j < from[k].size(); ++j) std::memcpy(out[k].data() + j * sizeof(T), &v[from[k][j]], sizeof(T));
  }
  comm.exchange(out, in);
  got.assign(ranks, {});
  for (std::size_t k = 0; k < ranks; ++k) {
    if (k == static_cast<std::size_t>(comm.rank())) continue;
    got[k].resize(std::min(to[k].size(), in[k].size() / sizeof(T)));
    std::memcpy(static_cast<void*>(got[k].data()), in[k].data(), got[k].size() * sizeof(T));
  }
}

template <int D>
template <class T>
void Domain<D>::share(std::vector<T>& v) const {
  std::vector<std::vector<T>> got;
  exchange_values(comm_, v, send_, slots_, got);
  for (std::size_t k = 0; k < got.size(); ++k)
    for (std::size_t j = 0; j < got[k].size(); ++j) v[slots_[k][j]] = got[k][j];
}

template <int D>
template <class T, class F>
void Domain<D>::send_back(std::vector<T>& v, F&& combine) const {
  std::vector<std::vector<T>> got;
  exchange_values(comm_, v, slots_, send_, got);
  for (std::size_t k = 0; k < got.size(); ++k)
    for (std::size_t j = 0; j < got[k].size(); ++j) v[send_[k][j]] = combine(v[send_[k][j]], got[k][j]);
}

}  // namespace seiche::parallel
