#pragma once
// What the pair passes read, staged once per evaluation as one contiguous array per component
// (structure of arrays), in the sorted particle order. A neighbour range is then a run of
// contiguous floats the inner loop reads with vector loads.

#include <cmath>
#include <cstdint>
#include <vector>

#include "seiche/particles/particle_set.hpp"

namespace seiche {

template <int D>
struct PairStage {
  std::vector<real> x[D];     // position
  std::vector<real> u[D];     // velocity
  std::vector<real> uv[D];    // velocity seen by the viscous term (walls of the Adami condition: ghost velocity)
  std::vector<real> g[D];     // renormalised density gradient (Antuono et al. 2012)
  std::vector<real> rho, pr2, mass;
  std::vector<real> fluid;    // 1 for a fluid particle, 0 for any other kind (from ParticleSet::kind): multiplies fluid-only terms
  std::vector<real> p;        // pressure (read by the Adami wall update)
  std::vector<std::int32_t> material;  // ParticleSet::material, with more than one material only

  std::size_t bytes_per_particle() const {
    std::size_t b = ((rho.empty() ? 0 : 4) + (p.empty() ? 0 : 1)) * sizeof(real) +
                    (material.empty() ? 0 : sizeof(std::int32_t));
    for (int d = 0; d < D; ++d) b += (x[d].empty() ? 0 : 1) * sizeof(real) + (u[d].empty() ? 0 : 1) * sizeof(real) +
                                     (uv[d].empty() ? 0 : 1) * sizeof(real) + (g[d].empty() ? 0 : 1) * sizeof(real);
    return b;
  }
};

// One thread's largest advection speed and its pair counts in a rates pass, on a cache line of
// its own (against false sharing): candidates tested against the support, neighbours within it
// (pairs a-b seen from a, a itself included), pair evaluations (fewer than the neighbours where a
// pass evaluates a pair once for both particles) and particles. The counts are integers: a
// floating-point sum per particle would be a chain of dependent additions in the pair loop.
struct alignas(64) PassTally {
  real v = 0;
  std::uint64_t candidates = 0, neighbors = 0, evaluations = 0, particles = 0;
  void count(std::uint32_t tested, std::uint32_t within, std::uint32_t evaluated, std::uint32_t particle = 1) {
    candidates += tested;
    neighbors += within;
    evaluations += evaluated;
    particles += particle;
  }
};

// Adds the threads' counts to `counts` (a struct with double candidates, neighbors, evaluations,
// particles) and returns the largest speed.
template <class Counts>
real reduce_tallies(const std::vector<PassTally>& tallies, Counts& counts) {
  real out = 0;
  for (const auto& t : tallies) {
    out = out > t.v ? out : t.v;
    counts.candidates += static_cast<double>(t.candidates);
    counts.neighbors += static_cast<double>(t.neighbors);
    counts.evaluations += static_cast<double>(t.evaluations);
    counts.particles += static_cast<double>(t.particles);
  }
  return out;
}

}  // namespace seiche
